#include "screen.h"

#include <glm/vec4.hpp>

namespace lab {

std::optional<Index> nearestVertexOnScreen(const ddg::SurfaceMesh& mesh, const Vec3& origin,
                                           const glm::mat4& viewProjection, const ScreenRect& rect, double x, double y,
                                           double radius) {
  std::optional<Index> nearest;
  double best = radius * radius;
  for (Index v = 0; v < mesh.nVertices(); ++v) {
    const glm::vec4 clip = viewProjection * glm::vec4(glm::vec3(mesh.position(v) - origin), 1.0f);
    if (!(clip.w > 0.0f)) continue;  // behind the camera
    const double px = rect.x0 + (clip.x / clip.w + 1.0) * 0.5 * rect.width;
    const double py = (1.0 - clip.y / clip.w) * 0.5 * rect.height;
    const double d2 = (px - x) * (px - x) + (py - y) * (py - y);
    if (d2 <= best) best = d2, nearest = v;
  }
  return nearest;
}

}  // namespace lab
