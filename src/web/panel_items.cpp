#include "panel_items.h"

#include <array>
#include <cstring>

#include <imgui_internal.h>

namespace {

// Fixed room, so that a frame's hooks never allocate (the out-of-memory test fails allocations
// anywhere in a frame); labels are cut at 63 bytes, items past 512 not kept.
struct Item {
  std::array<char, 64> label;
  ItemRect rect;
};
struct Frame {
  std::array<Item, 512> items;
  std::size_t count = 0;
};
Frame frames[2];
int current = 0;

}  // namespace

void beginItemFrame() {
  current ^= 1;
  frames[current].count = 0;
  ImGui::GetCurrentContext()->TestEngineHookItems = true;
}

std::optional<ItemRect> itemRect(std::string_view label, int nth) {
  const Frame& last = frames[current ^ 1];
  for (std::size_t i = 0; i < last.count; ++i) {
    const ItemRect& r = last.items[i].rect;
    const bool shown = r.max.x > r.min.x && r.max.y > r.min.y;  // not scrolled out of its window
    if (shown && label == last.items[i].label.data() && nth-- == 0) return r;
  }
  return std::nullopt;
}

// The hooks ImGui calls with IMGUI_ENABLE_TEST_ENGINE: an item's label once it is laid out, unclipped.
void ImGuiTestEngineHook_ItemAdd(ImGuiContext*, const ImRect&, ImGuiID) {}
void ImGuiTestEngineHook_ItemInfo(ImGuiContext* ctx, ImGuiID, const char* label, ImGuiItemStatusFlags flags) {
  Frame& f = frames[current];
  if (!label || f.count == f.items.size()) return;
  Item& item = f.items[f.count++];
  const char* end = std::strstr(label, "##");
  const std::size_t n = std::min<std::size_t>(end ? std::size_t(end - label) : std::strlen(label), 63);
  std::memcpy(item.label.data(), label, n);
  item.label[n] = '\0';
  const ImRect r = ctx->LastItemData.NavRect;  // a slider's frame, without its label
  const ImRect clip = ctx->CurrentWindow ? ctx->CurrentWindow->ClipRect : r;
  const bool whole =
      r.Min.y >= clip.Min.y && r.Max.y <= clip.Max.y;  // not scrolled out (a long label may pass the edge)
  item.rect = {ImMax(r.Min, clip.Min), ImMin(r.Max, clip.Max), whole, (flags & ImGuiItemStatusFlags_Opened) != 0};
}
void noteItem(const char* label) {
  ImGuiContext* ctx = ImGui::GetCurrentContext();
  ImGuiTestEngineHook_ItemInfo(ctx, ctx->LastItemData.ID, label, ctx->LastItemData.StatusFlags);
}

void ImGuiTestEngineHook_Log(ImGuiContext*, const char*, ...) {}
const char* ImGuiTestEngine_FindItemDebugLabel(ImGuiContext*, ImGuiID) { return nullptr; }
