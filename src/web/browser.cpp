#include "browser.h"

#include <emscripten.h>
#include <emscripten/html5.h>

#include <algorithm>
#include <thread>

namespace browser {

unsigned passThreads() {
#if defined(__EMSCRIPTEN_PTHREADS__)
  return std::clamp(std::thread::hardware_concurrency(), 1u, unsigned(NL_WASM_THREADS));
#else
  return 1;
#endif
}

bool fineClock() {
  return EM_ASM_INT({ return self.crossOriginIsolated ? 1 : 0; }) != 0;
}

std::string locationHash() {
  const char* hash = emscripten_run_script_string("location.hash");
  return hash ? hash : "";
}

void replaceHash(const std::string& hash) {
  EM_ASM({ history.replaceState(null, "", UTF8ToString($0)); }, hash.c_str());
}

void copyLinkToClipboard() { EM_ASM(navigator.clipboard && navigator.clipboard.writeText(location.href);); }

void openFilePicker() { EM_ASM(window.normalsLab && window.normalsLab.openFilePicker();); }

void loadShipped(const std::string& name, const std::string& edits) {
  // JavaScript, not C++:
  // clang-format off
  EM_ASM({
    const edits = UTF8ToString($1);
    window.normalsLab && window.normalsLab.loadShipped(UTF8ToString($0)).then((error) => {
      if (error === null && edits) Module.ccall('nl_replay_edits', 'number', ['string'], [edits]);
    });
  }, name.c_str(), edits.c_str());
  // clang-format on
}

namespace {
using Notches = void (*)(double, double);
// The callback is handed over as the event's user data (a function pointer as a pointer: WebAssembly's
// are table indices), so that no state sits at namespace scope.
EM_BOOL onWheel(int, const EmscriptenWheelEvent* e, void* notches) {
  const double perNotch = e->deltaMode == DOM_DELTA_PIXEL ? 100.0 : e->deltaMode == DOM_DELTA_LINE ? 3.0 : 1.0;
  reinterpret_cast<Notches>(notches)(-e->deltaX / perNotch, -e->deltaY / perNotch);
  return EM_TRUE;
}
}  // namespace

void onWheelNotches(void (*notches)(double x, double y)) {
  emscripten_set_wheel_callback("#canvas", reinterpret_cast<void*>(notches), true, onWheel);
}

void runMainLoop(void (*frame)()) { emscripten_set_main_loop(frame, 0, true); }

void download(const std::string& name, const std::string& bytes, const char* type) {
  // JavaScript, not C++:
  // clang-format off
  EM_ASM({
    const blob = new Blob([HEAPU8.slice($1, $1 + $2)], { type: UTF8ToString($3) });
    const a = document.createElement('a');
    a.href = URL.createObjectURL(blob);
    a.download = UTF8ToString($0);
    a.click();
    setTimeout(() => URL.revokeObjectURL(a.href), 10000);
  }, name.c_str(), bytes.data(), bytes.size(), type);
  // clang-format on
}

void keepPicture(const std::string& name, bool download) {
  // JavaScript, not C++:
  // clang-format off
  EM_ASM({
    window.normalsLab && window.normalsLab._pictureTaken(Module['canvas'].toDataURL('image/png'), UTF8ToString($0), $1);
  }, name.c_str(), download ? 1 : 0);
  // clang-format on
}

void reportReady() { EM_ASM(window.normalsLab && window.normalsLab._resolveReady();); }

// JavaScript, not C++:
// clang-format off
void reportLoaded(const char* error) {
  EM_ASM({ window.normalsLab && window.normalsLab._loaded($0 ? UTF8ToString($0) : null); }, error);
}
// clang-format on

// localStorage can be missing or refuse (a private window): then the hint shows on every visit.
// JavaScript, not C++:
// clang-format off
bool hintSeenBefore() {
  return EM_ASM_INT({
    try { return localStorage.getItem('normalsLab.hintSeen') === '1' ? 1 : 0; } catch (e) { return 0; }
  }) != 0;
}
void rememberHintSeen() {
  EM_ASM({ try { localStorage.setItem('normalsLab.hintSeen', '1'); } catch (e) {} });
}
// clang-format on

// Device pixels (crisp on high-DPI screens); not glfwSetWindowSize, as Emscripten's GLFW asks for
// fullscreen when the size equals the screen's.
CanvasSize fitCanvas(const CanvasSize& last) {
  double cssW = 0, cssH = 0;
  emscripten_get_element_css_size("#canvas", &cssW, &cssH);
  const float ratio = float(emscripten_get_device_pixel_ratio());
  const CanvasSize now{std::max(1, int(cssW * ratio)), std::max(1, int(cssH * ratio)), ratio};
  if (now.width != last.width || now.height != last.height || now.pixelRatio != last.pixelRatio)
    emscripten_set_canvas_element_size("#canvas", now.width, now.height);
  return now;
}

}  // namespace browser
