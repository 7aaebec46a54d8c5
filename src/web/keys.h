#pragma once
//! The app's keys in one table: the input code runs a press through it, and the help overlay lists
//! it (with the pointer's actions, which the input code handles itself).

#include <span>

struct App;

//! Which modifiers a key needs: none (Shift ignored), Shift, or Ctrl (Cmd on a Mac), with or without Shift.
enum KeyMods : int { kAnyShift = 0, kShift = 1, kCommand = 2, kCommandShift = 3 };

struct KeyBinding {
  int key;  //!< a GLFW key code
  KeyMods mods;
  const char* keys;  //!< as the help writes them
  const char* what;
  void (*run)(App&);
};
std::span<const KeyBinding> keyBindings();
//! Runs the binding of a key pressed with GLFW modifiers `mods`; false where none is bound.
bool runKey(App& app, int key, int mods);

struct PointerAction {
  const char* how;
  const char* what;
};
std::span<const PointerAction> pointerActions();
