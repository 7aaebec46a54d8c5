// Normals Lab in the browser: the window, the GL context, the app and its main loop.

#define GLFW_INCLUDE_ES3
#include <GLFW/glfw3.h>

#include "app.h"
#include "browser.h"
#include "imgui.h"
#include "imgui_impl_glfw.h"
#include "imgui_impl_opengl3.h"
#include "input.h"
#include "js_api.h"

namespace {
App app(browser::passThreads(), browser::fineClock());
}  // namespace

int main() {
  if (!glfwInit()) return 1;
  glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_ES_API), glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3),
      glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 0);
  app.window = glfwCreateWindow(1280, 800, "Normals Lab", nullptr, nullptr);
  if (!app.window) return 1;
  glfwMakeContextCurrent(app.window);
  installInputCallbacks(app);  // before ImGui's, which chain to them
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;                     // state lives in the URL, not in local storage
  ImGui::GetIO().ConfigWindowsMoveFromTitleBarOnly = true;  // dragging the panel's background scrolls it
  ImGui_ImplGlfw_InitForOpenGL(app.window, true);
  installWheel(app);
  ImGui_ImplOpenGL3_Init("#version 300 es");
  if (!app.renderer.init()) return 1;
  bindJsApi(app);
  app.hint = !browser::hintSeenBefore();
  app.applyLink(browser::locationHash());
  browser::runMainLoop([] { app.runFrame(); });
  return 0;
}
