#pragma once
// WebGL2 drawing of one mesh: shaded triangles, wireframe edges and normal glyphs. Thin: it owns GL
// objects and uploads what the app hands it; it knows nothing of schemes or UI.

#include <GLES3/gl3.h>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <vector>

#include "mesh.h"
#include "tessellation.h"

struct DrawSettings {
  bool flat = false, wireframe = true, heatmap = false, glyphs = false;
  glm::vec2 heatRange{0.0f, 1.0f};
  float glyphLength = 1.0f;  // in the mesh's units
};

//! Floats per glyph: x y z of the vertex and of its unit normal (zero: no glyph), for each of its two ends.
constexpr std::size_t kGlyphFloats = 12;

class Renderer {
public:
  bool init();  // false if a shader does not compile (logged)
  //! New mesh: positions relative to `origin` (float precision near the mesh), draw triangles (fans
  //! of each polygon) and polygon edges for the wireframe.
  void setMesh(const ddg::SurfaceMesh& mesh, const ddg::Vec3& origin);
  //! After edge flips (a triangle mesh, as many faces, the same positions): the triangles of the
  //! changed faces, and the wireframe's lines where its edges changed; out of memory, nothing has changed.
  void setTriangles(const ddg::SurfaceMesh& before, const ddg::SurfaceMesh& mesh, const ddg::TriangleChange& change);
  //! Per-vertex shading attributes of a side (0; 1, the split view's right half): normal, heatmap
  //! value, defined (1) or not (0).
  void setVertexAttributes(const std::vector<ddg::Vec3>& normals, const std::vector<float>& values,
                           const std::vector<std::uint8_t>& defined, int side = 0);
  //! A side's glyphs, kGlyphFloats each, in runs of one colour (a scheme's), drawn DrawSettings::glyphLength long.
  void setGlyphs(const std::vector<float>& glyphs, const std::vector<glm::vec3>& runColors, int side = 0);
  //! One glyph (as above) rewritten in place.
  void updateGlyph(std::size_t glyph, const float (&data)[kGlyphFloats], int side = 0);
  //! Segments drawn over everything (the drag demo's gradient arrows): x y z r g b per end.
  void setOverlay(const std::vector<glm::vec3>& points, const std::vector<glm::vec3>& colors);
  //! Triangles filled over the surface, see-through (Exercise 2.1's signed triangles): x y z per
  //! corner, r g b per triangle.
  void setFills(const std::vector<glm::vec3>& points, const std::vector<glm::vec3>& colors);
  //! A moved vertex: its position, and its shading attributes, changed in place (no full upload).
  void updateVertex(ddg::Index v, const glm::vec3& position);
  void updateVertexAttributes(ddg::Index v, const ddg::Vec3& normal, float value, std::uint8_t defined, int side = 0);
  //! The mesh shaded with a side's attributes and glyphs, into the viewport set.
  void draw(const glm::mat4& view, const glm::mat4& projection, const DrawSettings& s, int side = 0) const;
  //! How many times the wireframe's edges have been uploaded whole (state(): an edit of few triangles writes its
  //! changed lines alone).
  int edgeListUploads() const { return edgeListUploads_; }
  //! Counts the changes of what draw() draws: a frame whose scene and panel are as the last one's
  //! draws nothing (the canvas keeps its picture, and an idle page costs no drawing).
  std::uint64_t generation() const { return generation_; }

private:
  void setEdges(const std::vector<GLuint>& edges);  // the wireframe's
  GLuint meshProgram_ = 0, lineProgram_ = 0, glyphProgram_ = 0;
  GLuint positionVbo_ = 0, triangleIbo_ = 0;
  GLuint wireVao_ = 0, wireIbo_ = 0, wireColorVbo_ = 0;
  struct Lines {
    GLuint vao = 0, vbo = 0;
    GLsizei count = 0;
  };
  void initLines(Lines& l);
  //! Points and their colours (one per `pointsPerColour` points: 2 for segments, 3 for triangles).
  void setLines(Lines& l, const std::vector<glm::vec3>& points, const std::vector<glm::vec3>& colors,
                std::size_t pointsPerColour = 2);
  // What a side shades with: its vertex array (the shared positions and triangles, its own
  // attributes) and its glyphs (their count counts glyphs; a run of count / colours glyphs a colour).
  struct Side {
    GLuint vao = 0, attributes = 0;
    Lines glyphs;
    std::vector<glm::vec3> glyphColors;
  };
  void initSide(Side& side);
  Side sides_[2];
  Lines overlay_, fills_;  // overlay_.count counts line ends, fills_ corners
  std::optional<ddg::EdgeSlots>
      edgeSlots_;  // where the wireframe's index buffer holds each edge, once a mesh has been edited
  GLsizei triangleIndexCount_ = 0, edgeIndexCount_ = 0;
  int edgeListUploads_ = 0;
  std::uint64_t generation_ = 0;
  std::vector<glm::vec3> overlayPoints_, overlayColors_;  // the overlay uploaded: the same again uploads nothing
  std::vector<glm::vec3> fillPoints_, fillColors_;
  std::size_t vertexCount_ = 0;
};
