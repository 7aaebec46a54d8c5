#pragma once
//! Keys, mouse and touch (as ImGui and the GLFW callbacks hand them over) into camera moves and the
//! tools' actions on the model.

struct App;

//! One frame's input, where the panel does not take it.
void handleInput(App& app);
//! The last edit of any kind taken back (Ctrl+Z, the panel's undo); false where there was none.
bool undo(App& app);
//! The last edit undone made again (Ctrl+Shift+Z or Ctrl+Y); false where there was none.
bool redo(App& app);
//! The GLFW callbacks that queue clicks and keys for the next frame (installed before ImGui's).
void installInputCallbacks(App& app);
//! The wheel read from the browser in notches (after ImGui's GLFW callbacks are installed).
void installWheel(App& app);
