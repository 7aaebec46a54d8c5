#pragma once
//! The lab's colours: Okabe–Ito, distinguishable with every common colour-vision deficiency.

#include <cstddef>

#include "normals.h"

namespace lab {

struct Rgb {
  float r, g, b;
  bool operator==(const Rgb&) const = default;
};

inline constexpr Rgb kOrange{0.902f, 0.624f, 0.0f}, kSkyBlue{0.337f, 0.706f, 0.914f},
    kBluishGreen{0.0f, 0.620f, 0.451f}, kVermillion{0.835f, 0.369f, 0.0f}, kReddishPurple{0.800f, 0.475f, 0.655f},
    kBlue{0.0f, 0.447f, 0.698f};

//! Each scheme's colour, in kSchemes' order (glyphs, swatches, plots).
inline constexpr Rgb kSchemeColors[ddg::kSchemeCount] = {kOrange,     kSkyBlue,       kBluishGreen,
                                                         kVermillion, kReddishPurple, kBlue};
inline Rgb schemeColor(ddg::Scheme s) { return kSchemeColors[std::size_t(s)]; }

//! Viridis at t in [0, 1]: the polynomial the mesh shader colours heatmaps with (mesh.frag).
Rgb viridis(float t);

}  // namespace lab
