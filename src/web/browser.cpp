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

bool fineClock() { return EM_ASM_INT({ return self.crossOriginIsolated ? 1 : 0; }) != 0; }

double nowMs() { return emscripten_get_now(); }

std::string locationHash() {
  const char* hash = emscripten_run_script_string("location.hash");
  return hash ? hash : "";
}

void replaceHash(const std::string& hash) { EM_ASM({ history.replaceState(null, "", UTF8ToString($0)); }, hash.c_str()); }

void copyLinkToClipboard() { EM_ASM(navigator.clipboard && navigator.clipboard.writeText(location.href);); }

void openFilePicker() { EM_ASM(window.normalsLab && window.normalsLab.openFilePicker();); }

void loadShipped(const std::string& name, const std::string& edits) {
  EM_ASM(
      {
        const edits = UTF8ToString($1);
        window.normalsLab && window.normalsLab.loadShipped(UTF8ToString($0)).then((error) => {
          if (error === null && edits) Module.ccall('nl_replay_edits', 'number', ['string'], [edits]);
        });
      },
      name.c_str(), edits.c_str());
}

void reportReady() { EM_ASM(window.normalsLab && window.normalsLab._resolveReady();); }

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
