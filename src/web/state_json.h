#pragma once
//! The app's state and the last study as JSON, for normalsLab.state() and normalsLab.study().

#include <string>

#include "study.h"

struct App;

std::string stateJson(const App& app);
//! {shape, tessellation, levels: [{resolution, vertices, faces, h, rms: {scheme: degrees or null}}],
//! order: {scheme: fitted order or null}}.
std::string studyJson(const ddg::Study& study);
