#pragma once
//! The panel: one window, a function per section.

struct App;
struct ImGuiWindow;

void drawPanel(App& app);
//! The panel's window as ImGui last drew it (null before the first frame).
ImGuiWindow* panelWindow();
