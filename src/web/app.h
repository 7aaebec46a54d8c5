#pragma once
//! The app: one object holding the model (lab::Editor), the view of it and the drawing, and the
//! frame that runs input → panel → GPU sync → draw → link.

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "demonstrations.h"
#include "edits.h"
#include "exercises.h"
#include "gpu_sync.h"
#include "link.h"
#include "picking.h"
#include "ranking.h"
#include "renderer.h"
#include "study.h"
#include "view.h"

struct GLFWwindow;

//! What the mouse and fingers do on the mesh.
enum class Tool { Orbit, Drag, Edge, Region };
const char* toolId(Tool t);

//! The panel's shape controls (the catalogue of surfaces.h): what Generate makes.
struct ShapeControls {
  int kind = 1, resolution = 3, tessellation = 0, seed = 1;
  bool quads = false;
  lab::ProceduralBase base() const;
  void show(const lab::ProceduralBase& base);  //!< the controls set to a shape shown
};

//! Clicks and keys as the GLFW callbacks saw them, for the next frame (a tap within one slow frame
//! still counts, and so do two clicks as a double-click).
struct PointerQueue {
  std::vector<std::pair<int, int>> keyPresses;  //!< (key, mods)
  bool doubleClicked = false;
  double lastClickTime = -1e9, lastClickX = 0, lastClickY = 0;
  double lastMouseX = -1, lastMouseY = -1;
};

//! The drag demo (Exercises 2.3–2.6 live) and Exercise 2.1's point q.
struct DragState {
  bool dragging = false, alongNormal = false;
  int vertex = -1;
  lab::DragGradients gradients;
  bool draggingQ = false;
  ddg::Vec3 q{0.3, 0.4, 0.0};          //!< Exercise 2.1's q (z = 0) or 2.6's, from lab::startingQ when a scene opens
  ddg::Vec3 qGrabbed{0.0};             //!< where q was grabbed: 2.6's q moves in the plane through it facing the camera
  const lab::Scene* qScene = nullptr;  //!< the scene q was placed for
};

//! A figure of the document, computed again only once its revision moved on (mutable: read through
//! const accessors, every frame).
template <class T>
struct DocumentCache {
  template <class Compute>
  const T& of(const lab::Document& doc, Compute compute) const {
    if (revision != doc.revision()) value = compute(), revision = doc.revision();
    return value;
  }
  mutable T value{};
  mutable std::uint64_t revision = ~std::uint64_t(0);
};

//! What the JS API hands back through pointers: kept here, not in statics.
struct ApiBuffers {
  std::string text;
  double numbers[7] = {0, 0, 0, 0, 0, 0, 0};
};

struct App {
  explicit App(unsigned threads, bool fineClock);

  GLFWwindow* window = nullptr;
  lab::Editor editor;
  Renderer renderer;
  GpuSync gpu;
  lab::View view;
  Tool tool = Tool::Orbit;
  ShapeControls shape;
  //! The ranking of the schemes against the exact normal, for the document's revision it was made for.
  //! Caches of the document's figures the state and the panel read every frame.
  DocumentCache<std::vector<lab::SchemeError>> ranking;
  DocumentCache<lab::LaplacianErrors> laplacian;
  const std::vector<lab::SchemeError>& rankingNow() const;
  const lab::LaplacianErrors& laplacianNow() const;  //!< of the cotan-Laplacian scene shown
  DragState drag;
  PointerQueue pointer;
  ApiBuffers api;
  const unsigned passThreads;
  const bool fineClock;

  std::vector<std::string> shipped;  //!< file names under meshes/, handed over by the page
  int shippedChoice = 0;
  std::optional<ddg::Study> study;  //!< the last convergence study the panel ran
  bool studyJustRun = false;        //!< the panel then opens its section and scrolls to it
  int regionRings = 2, regionMode = 0, flipSeed = 1;
  int qVertexPick = 1;                                  //!< Exercise 2.6: the vertex (1-based) the panel puts q on
  lab::FlipMode flipMode = lab::FlipMode::KeepSurface;  //!< the random flips' buttons
  int hoverVertex = -1;
  float hoverWidth = 0.0f;          //!< the vertex's table, in canvas pixels (0: none shown)
  std::array<float, 4> hoverBox{};  //!< and where it is: left, top, right, bottom (canvas pixels)

  int width = 0, height = 0;
  float pixelRatio = 1.0f;
  float panelRight = 0.0f;            //!< where the panel ends, in canvas pixels: the 3-D view starts there
  float collapsedPanelBottom = 0.0f;  //!< collapsed, where its title bar ends (canvas pixels); open, 0
  float panelLaidOutFor = 0.0f, atlasScale = 0.0f;
  bool firstPanelFrame = true, readyReported = false;
  bool help = false;                    //!< the overlay of every key and pointer action (? or F1)
  int themeApplied = -1;                //!< the theme the style has (frame.cpp)
  bool hint = true;                     //!< the one-line hint to it, until a key is used (once per browser)
  std::optional<float> uiScalePending;  //!< the UI-scale slider's value while it is dragged
  //! The demonstration being stepped through (a built-in one, or ownDemo), and its step.
  const lab::Demonstration* demo = nullptr;
  std::size_t demoStep = 0;
  std::optional<lab::Demonstration> ownDemo;
  std::array<char, 4096> ownDemoText{};  //!< the panel's box of links and sentences
  bool keepRequested = false;            //!< the next frame draws the picture to keep (P, the panel, screenshot())
  bool keepDownload = false;             //!< and offers it as a file
  long frame = 0;
  std::uint64_t lastDrawn = 0;  // the fingerprint of what the canvas shows (frame.cpp)
  long framesDrawn = 0;         // the frames that drew (the others were as the canvas showed)
  std::string lastHash;
  //! A file being loaded, a few steps each frame (stepLoading) with its progress drawn over the view;
  //! before it, the page reading the file (its name, the part read).
  std::unique_ptr<lab::FileLoad> loading;
  double frameWorkMs = 0.0;  //!< the last frame's own work (its drawing above all), a load's steps left out
  std::optional<std::pair<std::string, double>> reading;

  const lab::Document& doc() const { return editor.document(); }
  lab::Messages& messages() { return editor.messages; }
  //! Whether there is a message to show over the canvas (an error, a warning, a file awaited, a report).
  bool hasMessages() const {
    const lab::Messages& m = editor.messages;
    return !m.error.empty() || !m.warning.empty() || editor.awaited || !editor.moved.text.empty();
  }
  //! Canvas pixels per CSS pixel of the UI (twice as many in presentation mode).
  float uiPixels() const { return view.uiScale * pixelRatio * (view.presentation ? 2.0f : 1.0f); }
  //! The 3-D view's part of the canvas; split side by side, the half over canvas x (the left one for x < 0).
  Viewport viewport(double x = -1.0) const;
  //! Side by side with scheme s on the right (none: the single view).
  void setSplit(std::optional<ddg::Scheme> s);
  bool wireframeShown() const { return view.wireframeShown(doc().meanEdge(), float(height), pixelRatio); }

  //! After the model changed: the view, the drawing and the heatmap follow.
  void apply(const lab::Change& change);
  void selectScheme(ddg::Scheme s);
  //! The link's state applied (a link opened or pasted).
  void applyLink(const std::string& hash);
  //! Procedural shapes and scenes by id (then edits), as links and the console name them.
  bool openMeshId(const std::string& id);
  bool runStudy();
  //! A frame's part of the file being loaded: steps for twice the frame's own work (12 ms at least,
  //! 250 at most: a large mesh drawn in software takes its time, and the load keeps most of it), or to
  //! the end of a stage (the page then draws its progress); at the load's end the mesh shown and the
  //! page told.
  void stepLoading();
  //! Where the load is, or none: the stage (0 reading the file, 1 its lines, 2 its faces, 3 the
  //! mesh, 4 the set-up and the normals) and how much of it is done.
  struct LoadProgress {
    std::string file;
    int stage = 0;
    double fraction = 0.0;
  };
  std::optional<LoadProgress> loadProgress() const;
  //! Back to the page as first opened: the default mesh, view, tool and panel (the help hint stays seen).
  void resetAll();
  //! The mesh shown with scheme s's normals as `normals-lab export` writes it, or (csv) the normals
  //! as `normals-lab normals` prints them.
  std::string exportText(ddg::Scheme s, bool csv) const;
  //! A picture of the view (no panel) to keep: as a file offered to the person, or for the page alone.
  void keepPicture(bool download) { keepRequested = true, keepDownload = keepDownload || download; }
  //! The file name of a picture or export of what is shown: the mesh's base, the scheme, `extension`.
  std::string pictureName(const char* extension = "png") const;
  //! Opens step `step` of demonstration `d` (its link), or none past its ends; true where it did.
  bool showDemoStep(const lab::Demonstration& d, std::size_t step);
  //! The hint has done its work: hidden, and not shown again in this browser.
  void hintSeen();
  void runFrame();
};
