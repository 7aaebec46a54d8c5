#pragma once
//! Where the panel's labelled items were laid out, by label, as Dear ImGui's test-engine hooks report
//! them (IMGUI_ENABLE_TEST_ENGINE): the browser test presses a button where a person would, and
//! checks that nothing moves under a resting cursor.

#include <optional>
#include <string_view>

#include <imgui.h>

struct ItemRect {
  ImVec2 min, max;     //!< canvas pixels, of the part its window shows
  bool whole = false;  //!< none of it scrolled out of view (up or down)
  bool open = false;   //!< a section's header (or a tree node) that is open
};

//! Starts the frame's list; the last frame's stays readable until the next frame begins.
void beginItemFrame();
//! Records the last item laid out under `label`, for the items ImGui 1.86 reports no label of (a combo).
void noteItem(const char* label);
//! The `nth` (from 0) item of the last frame so labelled (its text before any "##") that its window
//! shows (the part shown); none where no such item is in view.
std::optional<ItemRect> itemRect(std::string_view label, int nth = 0);
