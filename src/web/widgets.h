#pragma once
//! The panel's and the canvas's drawn pieces: the hover table, the colour bar, the study's table
//! and plot, Exercise 2.4's weights.

#include <string>

#include "heatmap.h"
#include "imgui.h"
#include "normals.h"
#include "palette.h"
#include "study.h"

struct App;

ImVec4 imColor(lab::Rgb c);
inline ImVec4 schemeColor(std::size_t s) { return imColor(lab::kSchemeColors[s]); }
//! The scheme's name, for the panel.
std::string schemeName(std::size_t s);
//! A scheme's name in a word or two (the narrow panel's, the hover table's): "equal", "mean curv.".
const char* schemeShortName(std::size_t s);

//! The hovered vertex's normals and the angles between them, in the view's corner farthest from the
//! pointer and the vertex.
void hoverTooltip(App& app);
//! Three labels on one line: at the left end, the middle and the right end of `w` pixels.
void endLabels(float w, const char* left, const char* mid, const char* right);
//! A heatmap target's name, for the panel and the canvas.
std::string heatTargetName(lab::HeatTarget t);
//! The heatmap's colour bar with its range's ends and middle (or, of one value, that value).
void colorBar(const lab::Heatmap& heat);
//! The study's table (each scheme's error at the coarsest and the finest level, and its order) and
//! its log–log plot of every scheme's error against h.
void studyTable(const ddg::Study& study, float uiPixels);
//! Exercise 2.4's cotan weights at the midpoints of the dragged vertex's edges.
void cotanLabels(App& app);
