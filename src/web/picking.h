#pragma once
//! From the canvas to the mesh and back: the 3-D view's viewport, view rays, the vertex or face
//! under a pixel (through the document's hierarchy: WebGL cannot read depth back), projections.

#include <optional>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>

#include "camera.h"
#include "document.h"

//! The part of the canvas the 3-D view uses: right of the panel where the canvas is wide enough for
//! both, so that the mesh is not hidden behind it; the whole canvas otherwise.
struct Viewport {
  float x0, width, height;
  float aspect() const { return width / height; }
};
Viewport viewportOf(int canvasWidth, int canvasHeight, float panelRight);
//! A side of the split view in viewport vp: 0 its left half, 1 its right half.
Viewport halfOf(const Viewport& vp, int side);

struct Ray {
  ddg::Vec3 origin, direction;  //!< in the mesh's coordinates
};
struct Hit {
  double t = INFINITY;
  int vertex = -1, face = -1;  //!< the nearest corner of the triangle hit, and its face
};

//! The camera and viewport a frame draws with, and what can be asked of them.
struct Picker {
  const lab::Document& doc;
  const OrbitCamera& camera;
  Viewport viewport;

  glm::mat4 viewProjection() const;
  Ray rayThrough(double x, double y) const;
  Hit cast(const Ray& ray) const;
  int vertexAt(double x, double y) const { return cast(rayThrough(x, y)).vertex; }
  //! The vertex under a press: the ray's, or where it misses the surface, a visible vertex within
  //! `radius` canvas pixels (a corner pressed exactly, whose ray can pass just outside its faces).
  int vertexPressed(double x, double y, double radius) const;
  //! Canvas pixel of point x (mesh coordinates); none behind the camera.
  std::optional<glm::vec2> project(const ddg::Vec3& x) const;
  //! Canvas pixel of vertex v; none where it is behind the camera, off the view or hidden.
  std::optional<glm::vec2> vertexOnScreen(ddg::Index v) const;
  //! A visible vertex whose projection is within `radius` canvas pixels of (x, y); -1 where none is.
  int vertexNear(double x, double y, double radius) const;
  //! Where the ray through a pixel meets the plane through `point` across `normal`, in front of the camera.
  std::optional<ddg::Vec3> onPlane(double x, double y, const ddg::Vec3& point, const ddg::Vec3& normal) const;
  //! The same in the plane z = 0 (Exercise 2.1's q).
  std::optional<glm::vec2> onPlaneZ0(double x, double y) const;
};
