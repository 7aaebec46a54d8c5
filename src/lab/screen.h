#pragma once
//! Vertices on the screen, for picking what a ray through a pixel misses (a press exactly on a
//! corner, whose ray can pass just outside its faces).

#include <optional>

#include <glm/mat4x4.hpp>

#include "mesh.h"

namespace lab {

using ddg::Index;
using ddg::Vec3;

//! A part of the canvas, in pixels: x from x0 to x0 + width, y from 0 down to height.
struct ScreenRect {
  float x0 = 0.0f, width = 1.0f, height = 1.0f;
};

//! The vertex whose projection (positions less `origin`, through `viewProjection` onto `rect`) is
//! nearest to pixel (x, y), within `radius` pixels and in front of the camera; none where none is.
std::optional<Index> nearestVertexOnScreen(const ddg::SurfaceMesh& mesh, const Vec3& origin,
                                           const glm::mat4& viewProjection, const ScreenRect& rect, double x, double y,
                                           double radius);

}  // namespace lab
