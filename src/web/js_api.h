#pragma once
//! window.normalsLab's calls into the app (web/normals-lab.js): thin extern "C" wrappers.

struct App;

//! The app the calls act on (the one App, made by main).
void bindJsApi(App& app);
