#include "picking.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_inverse.hpp>

#include "screen.h"

using ddg::Vec3;

Viewport viewportOf(int canvasWidth, int canvasHeight, float panelRight) {
  const float w = float(canvasWidth), h = float(std::max(canvasHeight, 1));
  if (panelRight > 0.0f && w > 2.2f * panelRight) return {panelRight, w - panelRight, h};
  return {0.0f, std::max(w, 1.0f), h};
}

Viewport halfOf(const Viewport& vp, int side) {
  const float w = std::floor(0.5f * vp.width);
  return {vp.x0 + float(side) * w, w, vp.height};
}

glm::mat4 Picker::viewProjection() const { return camera.projection(viewport.aspect()) * camera.view(); }

Ray Picker::rayThrough(double mx, double my) const {
  const glm::mat4 inv = glm::inverse(viewProjection());
  const float x = float(2.0 * (mx - viewport.x0) / viewport.width - 1.0), y = float(1.0 - 2.0 * my / viewport.height);
  const glm::vec4 a = inv * glm::vec4(x, y, -1, 1), b = inv * glm::vec4(x, y, 1, 1);
  const Vec3 o = Vec3(glm::vec3(a) / a.w) + doc.origin();
  return {o, glm::normalize(Vec3(glm::vec3(b) / b.w) + doc.origin() - o)};
}

Hit Picker::cast(const Ray& ray) const {
  Hit hit;
  if (doc.empty()) return hit;
  const ddg::RayHit r = doc.bvh().cast(doc.mesh(), ray.origin, ray.direction);
  if (r.face == ddg::kNone) return hit;
  hit.t = r.t, hit.face = int(r.face);
  const Vec3 at = ray.origin + r.t * ray.direction;
  double nearest = INFINITY;
  for (ddg::Index c : r.triangle)
    if (const double dist = glm::length(doc.mesh().position(c) - at); dist < nearest)
      nearest = dist, hit.vertex = int(c);
  return hit;
}

int Picker::vertexPressed(double x, double y, double radius) const {
  if (const int v = vertexAt(x, y); v >= 0 || doc.empty()) return v;
  return vertexNear(x, y, radius);
}

int Picker::vertexNear(double x, double y, double radius) const {
  if (doc.empty()) return -1;
  const auto near = lab::nearestVertexOnScreen(doc.mesh(), doc.origin(), viewProjection(),
                                               {viewport.x0, viewport.width, viewport.height}, x, y, radius);
  return near && vertexOnScreen(*near) ? int(*near) : -1;
}

std::optional<glm::vec2> Picker::project(const Vec3& x) const {
  const glm::vec4 clip = viewProjection() * glm::vec4(glm::vec3(x - doc.origin()), 1.0f);
  if (clip.w <= 0.0f) return std::nullopt;
  return glm::vec2(viewport.x0 + (clip.x / clip.w + 1.0f) * 0.5f * viewport.width,
                   (1.0f - clip.y / clip.w) * 0.5f * viewport.height);
}

std::optional<glm::vec2> Picker::vertexOnScreen(ddg::Index v) const {
  const auto px = project(doc.mesh().position(v));
  if (!px || px->x < viewport.x0 || px->x > viewport.x0 + viewport.width || px->y < 0.0f || px->y > viewport.height)
    return std::nullopt;
  const Ray ray = rayThrough(px->x, px->y);
  const double distance = glm::length(doc.mesh().position(v) - ray.origin);
  if (cast(ray).t < distance - 1e-3 * camera.sceneRadius) return std::nullopt;  // something is in front
  return px;
}

std::optional<Vec3> Picker::onPlane(double mx, double my, const Vec3& point, const Vec3& normal) const {
  const Ray ray = rayThrough(mx, my);
  const double across = glm::dot(ray.direction, normal);
  if (std::abs(across) < 1e-9) return std::nullopt;
  const double t = glm::dot(point - ray.origin, normal) / across;
  if (t <= 0.0) return std::nullopt;
  return ray.origin + t * ray.direction;
}

std::optional<glm::vec2> Picker::onPlaneZ0(double mx, double my) const {
  const auto at = onPlane(mx, my, Vec3(0.0), Vec3(0, 0, 1));
  return at ? std::optional(glm::vec2(float(at->x), float(at->y))) : std::nullopt;
}
