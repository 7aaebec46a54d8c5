#include "keys.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "app.h"
#include "input.h"

namespace {

void toggleTool(App& app, Tool t) { app.tool = app.tool == t ? Tool::Orbit : t; }
template <std::size_t S>
void scheme(App& app) {
  app.selectScheme(ddg::kSchemes[S]);
}

const KeyBinding kBindings[] = {
    {GLFW_KEY_1, kAnyShift, "1", "equally weighted normals", scheme<0>},
    {GLFW_KEY_2, kAnyShift, "2", "area weighted", scheme<1>},
    {GLFW_KEY_3, kAnyShift, "3", "angle weighted", scheme<2>},
    {GLFW_KEY_4, kAnyShift, "4", "mean curvature", scheme<3>},
    {GLFW_KEY_5, kAnyShift, "5", "sphere inscribed", scheme<4>},
    {GLFW_KEY_6, kAnyShift, "6", "Gauss curvature", scheme<5>},
    {GLFW_KEY_W, kAnyShift, "W", "wireframe on or off", [](App& a) { a.view.wireframe = !a.view.wireframe; }},
    {GLFW_KEY_F, kAnyShift, "F", "flat shading on or off", [](App& a) { a.view.flat = !a.view.flat; }},
    {GLFW_KEY_G, kAnyShift, "G", "normal glyphs on or off",
     [](App& a) { a.view.glyphs = !a.view.glyphs, a.gpu.glyphsDirty = true; }},
    {GLFW_KEY_H, kAnyShift, "H", "heatmap on or off",
     [](App& a) { a.view.heatmap = !a.view.heatmap, a.gpu.attributesDirty = true; }},
    {GLFW_KEY_R, kAnyShift, "R", "reset the camera", [](App& a) { a.view.camera.reset(a.view.camera.sceneRadius); }},
    {GLFW_KEY_D, kAnyShift, "D", "drag tool: grab a vertex", [](App& a) { toggleTool(a, Tool::Drag); }},
    {GLFW_KEY_N, kAnyShift, "N", "drag along the normal, or in the view plane",
     [](App& a) { a.drag.alongNormal = !a.drag.alongNormal; }},
    {GLFW_KEY_E, kAnyShift, "E", "edge tool: click an edge to flip it", [](App& a) { toggleTool(a, Tool::Edge); }},
    {GLFW_KEY_T, kAnyShift, "T", "region tool: click a face to retriangulate around it",
     [](App& a) { toggleTool(a, Tool::Region); }},
    {GLFW_KEY_Z, kCommand, "Ctrl+Z", "undo the last edit", [](App& a) { undo(a); }},
    {GLFW_KEY_Z, kCommandShift, "Ctrl+Shift+Z", "redo", [](App& a) { redo(a); }},
    {GLFW_KEY_Y, kCommand, "Ctrl+Y", "redo", [](App& a) { redo(a); }},
    {GLFW_KEY_P, kAnyShift, "P", "save a picture of the view, without the panel", [](App& a) { a.keepPicture(true); }},
    {GLFW_KEY_RIGHT, kAnyShift, "→", "the demonstration's next step",
     [](App& a) { a.demo&& a.showDemoStep(*a.demo, a.demoStep + 1); }},
    {GLFW_KEY_LEFT, kAnyShift, "←", "its step before",
     [](App& a) { a.demo&& a.demoStep > 0 && a.showDemoStep(*a.demo, a.demoStep - 1); }},
    {GLFW_KEY_SLASH, kShift, "?", "this help, open or closed", [](App& a) { a.help = !a.help; }},
    {GLFW_KEY_F1, kAnyShift, "F1", "this help, open or closed", [](App& a) { a.help = !a.help; }},
    {GLFW_KEY_ESCAPE, kAnyShift, "Esc", "close the help", [](App& a) { a.help = false; }},
};

const PointerAction kPointer[] = {
    {"left-drag", "orbit (with the drag tool: move the vertex grabbed; the right button orbits)"},
    {"right-drag, Shift+drag", "pan"},
    {"wheel", "zoom"},
    {"double-click", "orbit about the point clicked"},
    {"hover", "a vertex's five normals and the angles between them"},
    {"one finger", "orbit; a tap inspects a vertex"},
    {"two fingers", "pan, and pinch to zoom"},
    {"tap on the panel's title", "open or close the panel"},
};

}  // namespace

std::span<const KeyBinding> keyBindings() { return kBindings; }
std::span<const PointerAction> pointerActions() { return kPointer; }

bool runKey(App& app, int key, int mods) {
  const bool command = mods & (GLFW_MOD_CONTROL | GLFW_MOD_SUPER), shift = mods & GLFW_MOD_SHIFT;
  for (const KeyBinding& b : kBindings) {
    const bool match =
        b.mods == kAnyShift ? !command : command == bool(b.mods & kCommand) && shift == bool(b.mods & kShift);
    if (b.key == key && match) {
      b.run(app);
      return true;
    }
  }
  return false;
}
