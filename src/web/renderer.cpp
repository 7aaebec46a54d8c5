#include "renderer.h"

#include <cstdio>

#include <glm/gtc/type_ptr.hpp>

#include "shaders.h"

namespace {

GLuint compile(GLenum type, const char* source) {
  const GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    std::fprintf(stderr, "shader: %s\n", log);
    return 0;
  }
  return s;
}

GLuint link(const char* vertex, const char* fragment) {
  const GLuint vs = compile(GL_VERTEX_SHADER, vertex), fs = compile(GL_FRAGMENT_SHADER, fragment);
  if (!vs || !fs) return 0;
  const GLuint p = glCreateProgram();
  glAttachShader(p, vs);
  glAttachShader(p, fs);
  glLinkProgram(p);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  return ok ? p : 0;
}

void setCamera(GLuint program, const glm::mat4& view, const glm::mat4& projection) {
  glUseProgram(program);
  glUniformMatrix4fv(glGetUniformLocation(program, "uView"), 1, GL_FALSE, glm::value_ptr(view));
  glUniformMatrix4fv(glGetUniformLocation(program, "uProjection"), 1, GL_FALSE, glm::value_ptr(projection));
  glUniform1f(glGetUniformLocation(program, "uAlpha"), 1.0f);  // opaque, unless a draw says otherwise
}

}  // namespace

bool Renderer::init() {
  meshProgram_ = link(kShader_mesh_vert, kShader_mesh_frag);
  lineProgram_ = link(kShader_lines_vert, kShader_lines_frag);
  glyphProgram_ = link(kShader_glyphs_vert, kShader_lines_frag);
  if (!meshProgram_ || !lineProgram_ || !glyphProgram_) return false;
  glGenVertexArrays(1, &wireVao_);
  GLuint buffers[4];
  glGenBuffers(4, buffers);
  positionVbo_ = buffers[0], triangleIbo_ = buffers[1], wireIbo_ = buffers[2], wireColorVbo_ = buffers[3];
  initLines(overlay_);
  initLines(fills_);
  for (Side& side : sides_) initSide(side);

  // The wireframe shares the mesh's positions, with its own edge indices and a constant colour.
  glBindVertexArray(wireVao_);
  glBindBuffer(GL_ARRAY_BUFFER, positionVbo_);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  glDisableVertexAttribArray(1);  // its colour is the generic attribute value set in draw()
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, wireIbo_);

  glBindVertexArray(0);
  return true;
}

// A side's vertex array: the shared positions and triangles, its own attributes, its glyphs.
void Renderer::initSide(Side& side) {
  glGenVertexArrays(1, &side.vao);
  glGenBuffers(1, &side.attributes);
  initLines(side.glyphs);  // its attribute 1 is the direction, not a colour
  glBindVertexArray(side.vao);
  glBindBuffer(GL_ARRAY_BUFFER, positionVbo_);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  glBindBuffer(GL_ARRAY_BUFFER, side.attributes);  // normal (3), value, defined
  for (GLuint a = 1; a <= 3; ++a) glEnableVertexAttribArray(a);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 5 * sizeof(float), nullptr);
  glVertexAttribPointer(2, 1, GL_FLOAT, GL_FALSE, 5 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
  glVertexAttribPointer(3, 1, GL_FLOAT, GL_FALSE, 5 * sizeof(float), reinterpret_cast<void*>(4 * sizeof(float)));
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, triangleIbo_);
  glBindVertexArray(0);
}

void Renderer::initLines(Lines& l) {
  glGenVertexArrays(1, &l.vao);
  glGenBuffers(1, &l.vbo);
  glBindVertexArray(l.vao);
  glBindBuffer(GL_ARRAY_BUFFER, l.vbo);  // interleaved position, colour
  glEnableVertexAttribArray(0);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
  glBindVertexArray(0);
}

void Renderer::setLines(Lines& l, const std::vector<glm::vec3>& points, const std::vector<glm::vec3>& colors,
                        std::size_t pointsPerColour) {
  std::vector<float> data;
  data.reserve(6 * points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const glm::vec3& c = colors[i / pointsPerColour];
    data.insert(data.end(), {points[i].x, points[i].y, points[i].z, c.x, c.y, c.z});
  }
  glBindBuffer(GL_ARRAY_BUFFER, l.vbo);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(data.size() * sizeof(float)), data.data(), GL_DYNAMIC_DRAW);
  l.count = GLsizei(points.size());
}

void Renderer::setGlyphs(const std::vector<float>& glyphs, const std::vector<glm::vec3>& runColors, int side) {
  ++generation_;
  Side& s = sides_[side];
  glBindBuffer(GL_ARRAY_BUFFER, s.glyphs.vbo);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(glyphs.size() * sizeof(float)), glyphs.data(), GL_DYNAMIC_DRAW);
  s.glyphs.count = GLsizei(glyphs.size() / kGlyphFloats);
  s.glyphColors = runColors;
}
void Renderer::updateGlyph(std::size_t glyph, const float (&data)[kGlyphFloats], int side) {
  ++generation_;
  glBindBuffer(GL_ARRAY_BUFFER, sides_[side].glyphs.vbo);
  glBufferSubData(GL_ARRAY_BUFFER, GLintptr(glyph * sizeof data), sizeof data, data);
}
void Renderer::setOverlay(const std::vector<glm::vec3>& points, const std::vector<glm::vec3>& colors) {
  if (points == overlayPoints_ && colors == overlayColors_) return;  // set every frame, mostly the same
  setLines(overlay_, points, colors);
  overlayPoints_ = points, overlayColors_ = colors;
  ++generation_;
}

void Renderer::setFills(const std::vector<glm::vec3>& points, const std::vector<glm::vec3>& colors) {
  if (points == fillPoints_ && colors == fillColors_) return;
  setLines(fills_, points, colors, 3);  // a colour per triangle
  fillPoints_ = points, fillColors_ = colors;
  ++generation_;
}

void Renderer::updateVertex(ddg::Index v, const glm::vec3& position) {
  ++generation_;
  glBindBuffer(GL_ARRAY_BUFFER, positionVbo_);
  glBufferSubData(GL_ARRAY_BUFFER, GLintptr(v) * 3 * GLintptr(sizeof(float)), 3 * sizeof(float), &position.x);
}

void Renderer::updateVertexAttributes(ddg::Index v, const ddg::Vec3& normal, float value, std::uint8_t defined,
                                      int side) {
  ++generation_;
  const float data[5] = {float(normal.x), float(normal.y), float(normal.z), value, float(defined)};
  glBindBuffer(GL_ARRAY_BUFFER, sides_[side].attributes);
  glBufferSubData(GL_ARRAY_BUFFER, GLintptr(v) * 5 * GLintptr(sizeof(float)), sizeof data, data);
}

namespace {
// The triangles drawn, a fan per polygon (drawing only).
std::vector<GLuint> triangleIndices(const ddg::SurfaceMesh& mesh) {
  std::vector<GLuint> triangles;
  triangles.reserve(3 * (mesh.nHalfedges() - 2 * mesh.nFaces()));
  for (ddg::Index f = 0; f < mesh.nFaces(); ++f) {
    const ddg::Index h0 = mesh.faceHalfedge(f);
    for (ddg::Index k = 1; k + 1 < mesh.faceDegree(f); ++k)
      triangles.insert(triangles.end(), {mesh.tailVertex(h0), mesh.tailVertex(h0 + k), mesh.tailVertex(h0 + k + 1)});
  }
  return triangles;
}
}  // namespace

void Renderer::setMesh(const ddg::SurfaceMesh& mesh, const ddg::Vec3& origin) {
  ++generation_;
  vertexCount_ = mesh.nVertices();
  std::vector<float> positions;
  positions.reserve(3 * vertexCount_);
  for (const ddg::Vec3& p : mesh.positions())
    for (int k = 0; k < 3; ++k) positions.push_back(float(p[k] - origin[k]));
  static_assert(sizeof(ddg::Index) == sizeof(GLuint));  // the core's vertex indices are handed to GL as they are
  const std::vector<GLuint> triangles = triangleIndices(mesh), edges = ddg::edgeEnds(mesh);
  glBindBuffer(GL_ARRAY_BUFFER, positionVbo_);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(positions.size() * sizeof(float)), positions.data(), GL_STATIC_DRAW);
  glBindVertexArray(sides_[0].vao);  // the triangles' buffer, which both sides' arrays hold
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(triangles.size() * sizeof(GLuint)), triangles.data(),
               GL_STATIC_DRAW);
  setEdges(edges);
  edgeSlots_.reset();  // listed at the first edit, from the edges as uploaded here
  triangleIndexCount_ = GLsizei(triangles.size());
  sides_[0].glyphs.count = sides_[1].glyphs.count = overlay_.count = fills_.count = 0;
  overlayPoints_.clear(), overlayColors_.clear(), fillPoints_.clear(), fillColors_.clear();  // set anew
}

void Renderer::setEdges(const std::vector<GLuint>& edges) {
  ++generation_;
  glBindVertexArray(wireVao_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(edges.size() * sizeof(GLuint)), edges.data(), GL_STATIC_DRAW);
  glBindVertexArray(0);
  edgeIndexCount_ = GLsizei(edges.size());
  ++edgeListUploads_;
}

void Renderer::setTriangles(const ddg::SurfaceMesh& before, const ddg::SurfaceMesh& mesh,
                            const ddg::TriangleChange& change) {
  ++generation_;
  // First what can run short, the slots moved last of it (update changes nothing unless it succeeds):
  // out of memory, nothing has changed.
  const bool many = change.faces.size() > mesh.nFaces() / 64;  // one upload, not a call a face
  const std::vector<GLuint> triangles = many ? triangleIndices(mesh) : std::vector<GLuint>{};
  std::optional<std::vector<ddg::Index>> written;
  // The slots of `before`'s edges, in the order setMesh uploaded them, where not listed yet: even the
  // first edit's lines are written alone (a whole upload of a large mesh's lines is slow under
  // software GL: docs/speed.md), and a mesh never edited lists none.
  if (!many) {
    if (!edgeSlots_) edgeSlots_.emplace(before);
    written = edgeSlots_->update(before, mesh, change);
  }
  const std::vector<GLuint> edges = written ? std::vector<GLuint>{} : ddg::edgeEnds(mesh);
  glBindVertexArray(sides_[0].vao);  // the triangles' buffer, shared by both sides
  if (many) {
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(triangles.size() * sizeof(GLuint)), triangles.data(),
                 GL_STATIC_DRAW);
  } else {
    for (ddg::Index f : change.faces) {
      const GLuint* t = mesh.faceVertices().data() + 3 * std::size_t(f);  // a triangle mesh: face f is triangle f
      glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, GLintptr(3 * sizeof(GLuint) * f), 3 * sizeof(GLuint), t);
    }
  }
  if (!written) {
    // An edit of many faces, or one that changes the number of edges: every edge, whose slots the
    // next edit lists from this upload, as after setMesh.
    setEdges(edges);
    edgeSlots_.reset();
    return;
  }
  glBindVertexArray(wireVao_);
  for (ddg::Index h : *written) {
    const GLuint ends[2] = {mesh.tailVertex(h), mesh.tipVertex(h)};
    glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, GLintptr(2 * sizeof(GLuint) * edgeSlots_->slot(h)), sizeof ends, ends);
  }
  glBindVertexArray(0);
}

void Renderer::setVertexAttributes(const std::vector<ddg::Vec3>& normals, const std::vector<float>& values,
                                   const std::vector<std::uint8_t>& defined, int side) {
  ++generation_;
  std::vector<float> data;
  data.reserve(5 * vertexCount_);
  for (std::size_t v = 0; v < vertexCount_; ++v)
    data.insert(data.end(),
                {float(normals[v].x), float(normals[v].y), float(normals[v].z), values[v], float(defined[v])});
  glBindBuffer(GL_ARRAY_BUFFER, sides_[side].attributes);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(data.size() * sizeof(float)), data.data(), GL_DYNAMIC_DRAW);
}

void Renderer::draw(const glm::mat4& view, const glm::mat4& projection, const DrawSettings& s, int sideIndex) const {
  const Side& side = sides_[sideIndex];
  glEnable(GL_DEPTH_TEST);
  // Push the surface back a little so that edges drawn on it win the depth test at any zoom.
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1.0f, 1.0f);
  setCamera(meshProgram_, view, projection);
  glUniform1i(glGetUniformLocation(meshProgram_, "uFlat"), s.flat ? 1 : 0);
  glUniform1i(glGetUniformLocation(meshProgram_, "uHeatmap"), s.heatmap ? 1 : 0);
  glUniform2f(glGetUniformLocation(meshProgram_, "uRange"), s.heatRange.x, s.heatRange.y);
  glBindVertexArray(side.vao);
  glDrawElements(GL_TRIANGLES, triangleIndexCount_, GL_UNSIGNED_INT, nullptr);
  glDisable(GL_POLYGON_OFFSET_FILL);
  setCamera(lineProgram_, view, projection);
  if (s.wireframe) {
    glBindVertexArray(wireVao_);
    // Dark over the shaded grey, light over the heatmap's dark blues (context state: set each time).
    if (s.heatmap) glVertexAttrib3f(1, 0.93f, 0.93f, 0.95f);
    else
      glVertexAttrib3f(1, 0.12f, 0.12f, 0.14f);
    glDrawElements(GL_LINES, edgeIndexCount_, GL_UNSIGNED_INT, nullptr);
  }
  if (fills_.count > 0) {  // see-through over the surface, where they overlap the deeper
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    glUniform1f(glGetUniformLocation(lineProgram_, "uAlpha"), 0.35f);
    glBindVertexArray(fills_.vao);
    glDrawArrays(GL_TRIANGLES, 0, fills_.count);
    glUniform1f(glGetUniformLocation(lineProgram_, "uAlpha"), 1.0f);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
  }
  if (s.glyphs && side.glyphs.count > 0 && !side.glyphColors.empty()) {
    setCamera(glyphProgram_, view, projection);
    glUniform1f(glGetUniformLocation(glyphProgram_, "uLength"), s.glyphLength);
    glBindVertexArray(side.glyphs.vao);
    const GLsizei run = side.glyphs.count / GLsizei(side.glyphColors.size());
    for (std::size_t k = 0; k < side.glyphColors.size(); ++k) {
      const glm::vec3& c = side.glyphColors[k];
      glUniform3f(glGetUniformLocation(glyphProgram_, "uColor"), c.x, c.y, c.z);
      glDrawArrays(GL_LINES, 2 * GLint(k) * run, 2 * run);
    }
    glUseProgram(lineProgram_);  // the overlay below
  }
  if (overlay_.count > 0) {  // over everything: the arrows must show through the surface
    glDisable(GL_DEPTH_TEST);
    glBindVertexArray(overlay_.vao);
    glDrawArrays(GL_LINES, 0, overlay_.count);
    glEnable(GL_DEPTH_TEST);
  }
  glBindVertexArray(0);
}
