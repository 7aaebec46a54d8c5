#pragma once
//! Where the panel's labelled items were laid out, by label, as Dear ImGui's test-engine hooks report
//! them (IMGUI_ENABLE_TEST_ENGINE): the browser test presses a button where a person would, and
//! checks that nothing moves under a resting cursor.

#include <optional>
#include <string_view>

#include <imgui.h>

struct ItemRect {
  ImVec2 min, max;  //!< canvas pixels
};

//! Starts the frame's list; the last frame's stays readable until the next frame begins.
void beginItemFrame();
//! The `nth` (from 0) item of the last frame so labelled (its text before any "##"), laid out where
//! its window shows it; none where there is no such item.
std::optional<ItemRect> itemRect(std::string_view label, int nth = 0);
