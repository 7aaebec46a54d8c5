#include "palette.h"

#include <algorithm>

namespace lab {

Rgb viridis(float t) {
  const float c[7][3] = {{0.2777273f, 0.0054073f, 0.3340998f},   {0.1050930f, 1.4046135f, 1.3845902f},
                         {-0.3308618f, 0.2148476f, 0.0950952f},  {-4.6342305f, -5.7991010f, -19.3324410f},
                         {6.2282699f, 14.1799334f, 56.6905526f}, {4.7763850f, -13.7451454f, -65.3530326f},
                         {-5.4354559f, 4.6458526f, 26.3124352f}};
  t = std::clamp(t, 0.0f, 1.0f);
  float out[3];
  for (int i = 0; i < 3; ++i)
    out[i] = c[0][i] + t * (c[1][i] + t * (c[2][i] + t * (c[3][i] + t * (c[4][i] + t * (c[5][i] + t * c[6][i])))));
  return {out[0], out[1], out[2]};
}

}  // namespace lab
