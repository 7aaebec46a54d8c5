#include "input.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <glm/geometric.hpp>

#include "app.h"
#include "browser.h"
#include "clock.h"
#include "imgui.h"
#include "keys.h"
#include "picking.h"

using ddg::Index;
using ddg::Vec3;

namespace {

Picker pickerOf(const App& app) {
  return {app.doc(), app.view.camera, app.viewport(ImGui::GetIO().MousePos.x)};  // the half under the pointer
}

// ImGui 1.86 samples key state once a frame, so a quick tap can fall between two frames: the app's
// own keys come from the GLFW key callback's queue instead.
void handleKeys(App& app) {
  for (const auto& [key, mods] : app.pointer.keyPresses)
    if (runKey(app, key, mods)) app.hintSeen();
}

// The edge tool: flips the polygon edge nearest to where the mouse ray meets the surface.
void flipEdgeAt(App& app, double mx, double my) {
  const Picker picker = pickerOf(app);
  const Ray ray = picker.rayThrough(mx, my);
  const Hit hit = picker.cast(ray);
  if (hit.face < 0) return;
  const auto& m = app.doc().mesh();
  const Index h = ddg::nearestEdgeOfFace(m, Index(hit.face), ray.origin + hit.t * ray.direction);
  app.apply(app.editor.flipEdge(m.tailVertex(h), m.tipVertex(h)));
}

void retriangulateRegionAt(App& app, double mx, double my) {
  const Hit hit = pickerOf(app).cast(pickerOf(app).rayThrough(mx, my));
  if (hit.face < 0) return;
  ddg::RegionReport report;
  const auto how = app.regionMode == 0 ? ddg::RegionTriangulation::Delaunay : ddg::RegionTriangulation::Random;
  app.apply(
      app.editor.retriangulateRegion(Index(hit.face), app.regionRings, how, std::uint64_t(app.flipSeed++), report));
}

// The drag's step: in the view plane at the vertex's depth, or along its normal (the scheme shown,
// else angle weighted) with Shift or the toggle, up the screen outward.
void dragStep(App& app, const ImVec2& d, bool shift) {
  const Index v = Index(app.drag.vertex);
  const Vec3 p = app.doc().mesh().position(v);
  const double depth = glm::length(p - app.doc().origin() - Vec3(app.view.camera.eye()));
  const double perPixel = 2.0 * depth * std::tan(glm::radians(22.5)) / app.height;
  const glm::mat4 view = app.view.camera.view();
  const Vec3 right(view[0][0], view[1][0], view[2][0]), up(view[0][1], view[1][1], view[2][1]);
  Vec3 step = perPixel * (double(d.x) * right - double(d.y) * up);
  if (shift || app.drag.alongNormal) {
    auto n = app.doc().normals(app.view.scheme).at(v);
    if (!n) n = app.doc().normals(ddg::Scheme::AngleWeighted).at(v);
    if (n) step = -perPixel * double(d.y) * *n;
  }
  app.apply(app.editor.dragTo(v, p + step));
}

// Exercise 2.6's q under the mouse: on a visible vertex within 10 CSS pixels (exactly), else in the
// plane through where it was grabbed, facing the camera (kept within the scene's box).
Vec3 tetrahedraQ(const App& app, const Picker& picker, const ImVec2& mouse) {
  if (const int v = picker.vertexNear(mouse.x, mouse.y, 10.0 * app.pixelRatio); v >= 0)
    return app.doc().mesh().position(Index(v));
  const Vec3 eye = Vec3(app.view.camera.eye()) + app.doc().origin();
  const auto at = picker.onPlane(mouse.x, mouse.y, app.drag.qGrabbed, glm::normalize(app.drag.qGrabbed - eye));
  return at ? glm::clamp(*at, Vec3(-3.0), Vec3(3.0)) : app.drag.q;
}

// Exercises 2.1 and 2.6: a press near q grabs it (24 CSS pixels); then q follows the mouse, in the
// plane z = 0 (2.1) or as tetrahedraQ says (2.6).
bool handleSceneQ(App& app, const ImGuiIO& io) {
  const lab::Scene* scene = app.editor.scene();
  if (!scene || !lab::hasQ(*scene)) {
    app.drag.draggingQ = false;
    return false;
  }
  const Picker picker = pickerOf(app);
  if (app.tool != Tool::Drag && ImGui::IsMouseClicked(0))
    if (const auto at = picker.project(app.drag.q)) {
      app.drag.draggingQ = glm::length(*at - glm::vec2(io.MousePos.x, io.MousePos.y)) < 24.0f * app.pixelRatio;
      app.drag.qGrabbed = app.drag.q;
    }
  if (!app.drag.draggingQ) return false;
  if (scene->kind == lab::SceneKind::Tetrahedra) app.drag.q = tetrahedraQ(app, picker, io.MousePos);
  else if (const auto q = picker.onPlaneZ0(io.MousePos.x, io.MousePos.y))
    app.drag.q = Vec3(std::clamp(q->x, -3.0f, 5.0f), std::clamp(q->y, -3.0f, 5.0f), 0.0);
  return true;
}

// Orbit with the left button (or the right one in a tool), pan with the right or Shift.
void handleCamera(App& app, const ImGuiIO& io, const ImVec2& d, bool doubleClicked) {
  const bool tool = app.tool != Tool::Orbit;
  const bool orbit = tool ? ImGui::IsMouseDown(1) || ImGui::IsMouseDown(0) : ImGui::IsMouseDown(0) && !io.KeyShift;
  const bool pan = !tool && (ImGui::IsMouseDown(1) || (ImGui::IsMouseDown(0) && io.KeyShift));
  if (!app.drag.dragging && pan) app.view.camera.pan(d.x, d.y, float(app.height));
  else if (!app.drag.dragging && orbit)
    app.view.camera.orbit(d.x, d.y);
  if (io.MouseWheel != 0.0f) app.view.camera.zoom(io.MouseWheel);
  if (app.tool != Tool::Drag && doubleClicked) {
    const int v = pickerOf(app).vertexAt(app.pointer.lastClickX, app.pointer.lastClickY);
    if (v >= 0) app.view.camera.target = glm::vec3(app.doc().mesh().position(Index(v)) - app.doc().origin());
  }
}

// A double-click within one slow frame still counts.
void onMouseButton(GLFWwindow* window, int button, int action, int) {
  if (button != GLFW_MOUSE_BUTTON_LEFT || action != GLFW_PRESS) return;
  double x = 0, y = 0;
  glfwGetCursorPos(window, &x, &y);
  PointerQueue& p = static_cast<App*>(glfwGetWindowUserPointer(window))->pointer;
  const double now = lab::nowMs();
  if (now - p.lastClickTime < 400.0 && std::abs(x - p.lastClickX) < 6 && std::abs(y - p.lastClickY) < 6)
    p.doubleClicked = true;
  p.lastClickTime = now, p.lastClickX = x, p.lastClickY = y;
}

void onKey(GLFWwindow* window, int key, int, int action, int mods) {
  if (action == GLFW_PRESS)
    static_cast<App*>(glfwGetWindowUserPointer(window))->pointer.keyPresses.emplace_back(key, mods);
}

// The wheel in notches, up positive, as GLFW gives it natively.
void onWheel(double x, double y) { ImGui::GetIO().MouseWheelH += float(x), ImGui::GetIO().MouseWheel += float(y); }

}  // namespace

void installInputCallbacks(App& app) {
  glfwSetWindowUserPointer(app.window, &app);
  glfwSetMouseButtonCallback(app.window, onMouseButton);
  glfwSetKeyCallback(app.window, onKey);
}

void installWheel(App& app) {
  glfwSetScrollCallback(app.window, nullptr);  // Emscripten's hands on the browser's raw delta
  browser::onWheelNotches(onWheel);
}

bool undo(App& app) {
  lab::Change change;
  if (!app.editor.undo(change)) return false;
  app.apply(change);
  app.gpu.statisticsDirty = true;  // over the whole mesh
  return true;
}

bool redo(App& app) {
  lab::Change change;
  if (!app.editor.redo(change)) return false;
  app.apply(change);
  app.gpu.statisticsDirty = true;
  return true;
}

void handleInput(App& app) {
  ImGuiIO& io = ImGui::GetIO();
  const bool doubleClicked = std::exchange(app.pointer.doubleClicked, false);
  if (!io.WantCaptureKeyboard) handleKeys(app);
  app.pointer.keyPresses.clear();
  if (app.drag.dragging && !ImGui::IsMouseDown(0)) {
    app.drag.dragging = false;
    app.gpu.statisticsDirty = true;  // over the whole mesh, once the drag ends
    app.editor.endDrag();
  }
  if (app.drag.draggingQ && !ImGui::IsMouseDown(0)) app.drag.draggingQ = false;
  if (io.WantCaptureMouse && !app.drag.dragging && !app.drag.draggingQ) return;
  // A touch lands where the pointer was not: the frame of a press moves nothing.
  const ImVec2 d = ImGui::IsMouseClicked(0) || ImGui::IsMouseClicked(1) ? ImVec2(0.0f, 0.0f) : io.MouseDelta;
  if (app.tool == Tool::Edge && ImGui::IsMouseClicked(0))
    app.messages().unlessOutOfMemory("to flip the edge", [&] { flipEdgeAt(app, io.MousePos.x, io.MousePos.y); });
  if (app.tool == Tool::Region && ImGui::IsMouseClicked(0))
    app.messages().unlessOutOfMemory("to retriangulate",
                                     [&] { retriangulateRegionAt(app, io.MousePos.x, io.MousePos.y); });
  if (handleSceneQ(app, io)) return;
  if (app.tool == Tool::Drag && ImGui::IsMouseClicked(0)) {
    const int v = pickerOf(app).vertexPressed(io.MousePos.x, io.MousePos.y, 8.0 * app.pixelRatio);
    if (v >= 0 && app.editor.beginDrag(Index(v))) app.drag.vertex = v, app.drag.dragging = true;
  }
  if (app.drag.dragging && (d.x != 0.0f || d.y != 0.0f)) dragStep(app, d, io.KeyShift);
  handleCamera(app, io, d, doubleClicked);
  if (!ImGui::IsMouseDown(0) && !ImGui::IsMouseDown(1) &&
      (io.MousePos.x != app.pointer.lastMouseX || io.MousePos.y != app.pointer.lastMouseY)) {
    app.pointer.lastMouseX = io.MousePos.x, app.pointer.lastMouseY = io.MousePos.y;
    app.hoverVertex = io.MousePos.x >= 0 ? pickerOf(app).vertexAt(io.MousePos.x, io.MousePos.y) : -1;
  }
}
