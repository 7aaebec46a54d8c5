#pragma once
//! The page around the app: every call into JavaScript and Emscripten's browser API.

#include <string>

namespace browser {

//! The threads the whole-mesh pass takes: with pthreads (app-threads.js, a cross-origin isolated
//! page) the workers started with the module and the page's thread, as the cores allow; else one.
unsigned passThreads();
//! Whether the page's clock resolves microseconds (cross-origin isolated); else tenths of a ms.
bool fineClock();

std::string locationHash();
void replaceHash(const std::string& hash);  //!< without a history entry or a hashchange event
void copyLinkToClipboard();
void openFilePicker();
//! Fetches meshes/NAME into the app; then replays `edits` ("+…", may be empty) on it.
void loadShipped(const std::string& name, const std::string& edits);
//! Offers `bytes` to the person as a file called `name` (a download), of MIME type `type`.
void download(const std::string& name, const std::string& bytes, const char* type);
//! The canvas as drawn this frame, as a PNG: handed to screenshot()'s waiters, and offered as the
//! file `name` where `download`.
void keepPicture(const std::string& name, bool download);
void reportReady();  //!< resolves normalsLab.ready, once the first frame is drawn
//! Resolves the promise of the file load begun last (normalsLab's loadFile): null, shown; else why not.
void reportLoaded(const char* error);
//! Whether this browser has been shown the help's one-line hint (kept in localStorage), and keeping so.
bool hintSeenBefore();
void rememberHintSeen();

//! Calls `notches(x, y)` for each wheel event over the canvas, in notches, up and right positive
//! (100 pixels or 3 lines a notch); the page does not scroll or zoom.
void onWheelNotches(void (*notches)(double x, double y));
//! Runs `frame` once per animation frame, for good (main returns into the browser).
void runMainLoop(void (*frame)());

struct CanvasSize {
  int width, height;  //!< device pixels
  float pixelRatio;
};
//! The canvas's CSS size in device pixels; the drawing buffer set to it where it changed.
CanvasSize fitCanvas(const CanvasSize& last);

}  // namespace browser
