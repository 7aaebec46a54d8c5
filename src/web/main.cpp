// Normals Lab in the browser: the window, the GL context, the app and its main loop.

#include <emscripten/emscripten.h>
#include <emscripten/html5.h>
#define GLFW_INCLUDE_ES3
#include <GLFW/glfw3.h>

#include "app.h"
#include "browser.h"
#include "imgui.h"
#include "imgui_impl_glfw.h"
#include "imgui_impl_opengl3.h"
#include "js_api.h"

namespace {

App app(browser::passThreads(), browser::fineClock());

// Installed before ImGui's, which chain to them: a double-click within one slow frame still counts.
void onMouseButton(GLFWwindow* window, int button, int action, int) {
  if (button != GLFW_MOUSE_BUTTON_LEFT || action != GLFW_PRESS) return;
  double x = 0, y = 0;
  glfwGetCursorPos(window, &x, &y);
  PointerQueue& p = app.pointer;
  const double now = browser::nowMs();
  if (now - p.lastClickTime < 400.0 && std::abs(x - p.lastClickX) < 6 && std::abs(y - p.lastClickY) < 6) p.doubleClicked = true;
  p.lastClickTime = now, p.lastClickX = x, p.lastClickY = y;
}

// Emscripten's GLFW hands on the browser's raw wheel delta (100 a notch in pixels, 3 in lines, down
// positive): read here instead, in notches, up positive. The page does not scroll or zoom.
EM_BOOL onWheel(int, const EmscriptenWheelEvent* e, void*) {
  const double perNotch = e->deltaMode == DOM_DELTA_PIXEL ? 100.0 : e->deltaMode == DOM_DELTA_LINE ? 3.0 : 1.0;
  ImGui::GetIO().MouseWheel -= float(e->deltaY / perNotch), ImGui::GetIO().MouseWheelH -= float(e->deltaX / perNotch);
  return EM_TRUE;
}

}  // namespace

int main() {
  if (!glfwInit()) return 1;
  glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_ES_API), glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3), glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 0);
  app.window = glfwCreateWindow(1280, 800, "Normals Lab", nullptr, nullptr);
  if (!app.window) return 1;
  glfwMakeContextCurrent(app.window);
  glfwSetMouseButtonCallback(app.window, onMouseButton);
  glfwSetKeyCallback(app.window, [](GLFWwindow*, int key, int, int action, int mods) { if (action == GLFW_PRESS) app.pointer.keyPresses.emplace_back(key, mods); });
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;                     // state lives in the URL, not in local storage
  ImGui::GetIO().ConfigWindowsMoveFromTitleBarOnly = true;  // dragging the panel's background scrolls it
  ImGui_ImplGlfw_InitForOpenGL(app.window, true);
  glfwSetScrollCallback(app.window, nullptr);  // the wheel: onWheel
  emscripten_set_wheel_callback("#canvas", nullptr, true, onWheel);
  ImGui_ImplOpenGL3_Init("#version 300 es");
  if (!app.renderer.init()) return 1;
  bindJsApi(app);
  app.applyLink(browser::locationHash());
  emscripten_set_main_loop([] { app.runFrame(); }, 0, true);
  return 0;
}
