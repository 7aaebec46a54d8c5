#include "js_api.h"

#include <emscripten.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>

#include "allocation_failure.h"
#include "app.h"
#include "imgui.h"
#include "input.h"
#include "panel_items.h"
#include "picking.h"
#include "state_json.h"
#include "text.h"

using ddg::Index;

namespace {

App* app = nullptr;

bool isVertex(int i) { return !app->doc().empty() && i >= 0 && Index(i) < app->doc().mesh().nVertices(); }
bool isFace(int f) { return !app->doc().empty() && f >= 0 && Index(f) < app->doc().mesh().nFaces(); }
Picker picker() { return {app->doc(), app->view.camera, app->viewport()}; }  // split: the left half

// The text handed back to the page, kept until the next call that returns text.
const char* text(std::string s) {
  app->api.text = std::move(s);
  return app->api.text.c_str();
}
const double* numbers(double a, double b, double c = 0.0, double d = 0.0) {
  double* out = app->api.numbers;
  out[0] = a, out[1] = b, out[2] = c, out[3] = d;
  return out;
}

}  // namespace

void bindJsApi(App& a) { app = &a; }

extern "C" {

//! Loads OBJ bytes, which it takes (allocated by malloc) and frees once read; returns null on
//! success, else the located error (the previous mesh stays).
EMSCRIPTEN_KEEPALIVE const char* nl_load_obj(char* bytes, int length, const char* name, int shipped) {
  std::unique_ptr<char, void (*)(void*)> owned(bytes, std::free);
  lab::Change change;
  const bool loaded = app->editor.loadObj(
      std::string_view(bytes, std::size_t(length)), name, shipped != 0, [&] { owned.reset(); }, change);
  app->apply(change);
  return loaded ? nullptr : text(app->messages().error);
}

//! Begins a load of OBJ bytes (taken, freed once read) stepped frame by frame with its progress drawn;
//! normalsLab._loaded(error) is called at its end. Returns null, or why it cannot begin. A load begun
//! before is dropped.
EMSCRIPTEN_KEEPALIVE const char* nl_begin_load(char* bytes, int length, const char* name, int shipped) {
  app->reading.reset();
  app->loading.reset();
  app->loading = app->editor.beginLoad(std::string_view(bytes, std::size_t(length)), name, shipped != 0,
                                       [bytes] { std::free(bytes); });
  return app->loading ? nullptr : text(app->messages().error);
}

//! The page reading file `name` (a FileReader's progress): the part read, 0 to 1; below 0, stopped.
EMSCRIPTEN_KEEPALIVE void nl_reading_progress(const char* name, double fraction) {
  try {
    if (fraction >= 0.0 && std::isfinite(fraction)) app->reading.emplace(name, std::min(fraction, 1.0));
    else
      app->reading.reset();
  } catch (const std::bad_alloc&) {
    app->reading.reset();  // no memory for its name: no bar
  }
}

//! Times the normals of the mesh shown, as `normals-lab bench` does, on one thread or up to the
//! pass's: its JSON object, or null with no mesh or out of memory (said in the panel).
EMSCRIPTEN_KEEPALIVE const char* nl_bench(int repeat, int threads) {
  lab::Document& doc = app->editor.document();
  if (doc.empty()) return nullptr;
  try {
    return text(
        doc.bench(std::clamp(unsigned(std::max(threads, 1)), 1u, app->passThreads), std::clamp(repeat, 1, 1000)));
  } catch (const std::bad_alloc&) {
    app->messages().error = "bench: not enough memory to time this mesh";
  }
  return nullptr;
}

//! A pinch over the view: closer by the ratio of the fingers' spread to the last.
EMSCRIPTEN_KEEPALIVE void nl_pinch(double spread) {
  if (spread > 0.0 && std::isfinite(spread) && !ImGui::GetIO().WantCaptureMouse) app->view.camera.dolly(float(spread));
}

//! Makes the n-th C++ allocation from now on (0: the next) throw std::bad_alloc, once; -1: none.
EMSCRIPTEN_KEEPALIVE void nl_fail_allocation(int n) { ddg::failAllocations(n, 1); }

//! Sets the glyphs' length, in mean edge lengths (clamped to the slider's range).
EMSCRIPTEN_KEEPALIVE void nl_set_glyph_length(double edges) {
  app->view.glyphLength = lab::kGlyphLength.clamped(edges, app->view.glyphLength);
}

//! Selects a scheme by CLI id; returns 0 for an unknown id.
EMSCRIPTEN_KEEPALIVE int nl_set_scheme(const char* id) {
  const auto s = ddg::schemeFromId(id);
  if (s) app->selectScheme(*s);
  return s ? 1 : 0;
}

//! Shows an error the page found (a file too large, a failed fetch) where the core's errors show.
EMSCRIPTEN_KEEPALIVE void nl_report_error(const char* message) {
  try {
    app->messages().error = message;
  } catch (const std::bad_alloc&) {
    app->messages().error.clear();  // no memory for the words: at least no stale message
  }
}

//! The names of the shipped meshes, one per line.
EMSCRIPTEN_KEEPALIVE void nl_set_shipped(const char* names) {
  app->messages().unlessOutOfMemory("to list the teaching set", [&] { app->shipped = lab::split(names, '\n'); });
}

//! Loads a procedural shape or scene by id (e.g. "cube:2:random-flips:1"); 0 where there is none.
EMSCRIPTEN_KEEPALIVE int nl_load_shape(const char* id) {
  bool loaded = false;
  app->messages().unlessOutOfMemory("to open the shape", [&] { loaded = app->openMeshId(id); });
  return loaded ? 1 : 0;
}

//! Applies a link's state (location.hash): the page calls it when the hash changes. The next frame
//! writes the hash of what is shown, even where that is the state before (a link that did not apply).
EMSCRIPTEN_KEEPALIVE void nl_apply_hash(const char* hash) {
  app->messages().unlessOutOfMemory("to open the link", [&] { app->applyLink(hash); });
  app->lastHash.clear();
}

//! Replays the edits of a link ("+flips:3:20+flip:5-9…") on the mesh shown: 1 when all applied.
EMSCRIPTEN_KEEPALIVE int nl_replay_edits(const char* edits) {
  bool replayed = false;
  app->messages().unlessOutOfMemory("to replay the link's edits", [&] {
    if (app->doc().empty() || !*edits) return;
    const lab::ParsedMeshId parsed = lab::parseEdits(edits);
    lab::Change change;
    replayed = app->editor.replay(parsed.id.edits, parsed.editTexts, parsed.badEdit, change);
    app->apply(change);
  });
  return replayed ? 1 : 0;
}

//! Canvas position (device pixels) of vertex i and whether it is visible: [x, y, visible].
EMSCRIPTEN_KEEPALIVE const double* nl_vertex_screen(int i) {
  const auto p = isVertex(i) ? picker().vertexOnScreen(Index(i)) : std::nullopt;
  return p ? numbers(p->x, p->y, 1.0) : numbers(0.0, 0.0, 0.0);
}

//! Position of vertex i and whether there is such a vertex: [x, y, z, exists].
EMSCRIPTEN_KEEPALIVE const double* nl_vertex_position(int i) {
  const ddg::Vec3 p = isVertex(i) ? app->doc().mesh().position(Index(i)) : ddg::Vec3(0.0);
  return numbers(p.x, p.y, p.z, isVertex(i) ? 1.0 : 0.0);
}

//! The vertices of face f (nl_face_degree(f) of them), or none for a face that does not exist.
EMSCRIPTEN_KEEPALIVE const Index* nl_face_vertices(int f) {
  return isFace(f) ? app->doc().mesh().faceVertices().data() + app->doc().mesh().faceStart()[Index(f)] : nullptr;
}
EMSCRIPTEN_KEEPALIVE int nl_face_degree(int f) { return isFace(f) ? int(app->doc().mesh().faceDegree(Index(f))) : 0; }

//! Normal of vertex i under the scheme with CLI id `scheme`: [x, y, z, defined].
EMSCRIPTEN_KEEPALIVE const double* nl_vertex_normal(int i, const char* scheme) {
  const auto s = ddg::schemeFromId(scheme);
  const auto n = s && isVertex(i) ? app->doc().normals(*s).at(Index(i)) : std::nullopt;
  return n ? numbers(n->x, n->y, n->z, 1.0) : numbers(0.0, 0.0, 0.0, 0.0);
}

//! Moves vertex i to (x, y, z) as a step of a drag does, undoable (Ctrl+Z); 1 when it moved, 0 when
//! not (no such vertex, a coordinate not finite, out of memory: said in the panel).
EMSCRIPTEN_KEEPALIVE int nl_move_vertex(int i, double x, double y, double z) {
  if (!isVertex(i)) return 0;
  const lab::Change change = app->editor.move(Index(i), ddg::Vec3(x, y, z));
  app->apply(change);
  if (change.any()) app->gpu.statisticsDirty = true;  // over the whole mesh, as when a drag ends
  return change.any() ? 1 : 0;
}

//! The last edit of any kind undone (1), or none to undo (0).
EMSCRIPTEN_KEEPALIVE int nl_undo() { return undo(*app) ? 1 : 0; }
//! The last edit undone made again (1), or none to redo (0).
EMSCRIPTEN_KEEPALIVE int nl_redo() { return redo(*app) ? 1 : 0; }

//! Flips up to `count` random edges (seeded), no vertex moving: only those whose flip keeps the surface
//! (mode 0) or any (mode 1); returns how many were flipped.
EMSCRIPTEN_KEEPALIVE int nl_flip_edges(int seed, int count, int mode) {
  std::size_t flipped = 0;
  const auto how = mode == 1 ? lab::FlipMode::AnyEdge : lab::FlipMode::KeepSurface;
  app->apply(
      app->editor.flipRandomEdges(std::uint64_t(std::max(seed, 0)), std::size_t(std::max(count, 0)), flipped, how));
  return int(flipped);
}

//! Retriangulates the faces within `rings` rings of face `face` (0-based), Delaunay (mode 0) or by
//! random flips (mode 1); returns [polygons split, edges flipped], or [-1, -1] for a bad face.
EMSCRIPTEN_KEEPALIVE const double* nl_retriangulate_region(int face, int rings, int mode) {
  if (!isFace(face)) return numbers(-1.0, -1.0);
  double split = 0.0, flips = 0.0;  // and so out of memory (said in the panel)
  app->messages().unlessOutOfMemory("to retriangulate", [&] {
    const auto how = mode == 0 ? ddg::RegionTriangulation::Delaunay : ddg::RegionTriangulation::Random;
    ddg::RegionReport report;
    app->apply(app->editor.retriangulateRegion(Index(face), std::clamp(rings, 0, lab::kMaxRegionRings), how,
                                               std::uint64_t(app->flipSeed++), report));
    split = double(report.polygonsSplit), flips = double(report.flips);
  });
  return numbers(split, flips);
}

//! Canvas position (device pixels) of Exercise 2.1's or 2.6's q: [x, y, visible].
EMSCRIPTEN_KEEPALIVE const double* nl_scene_q_screen() {
  const lab::Scene* scene = app->editor.scene();
  const auto p = scene && lab::hasQ(*scene) ? picker().project(app->drag.q) : std::nullopt;
  return p ? numbers(p->x, p->y, 1.0) : numbers(0.0, 0.0, 0.0);
}

//! Runs the convergence study of the panel's shape and tessellation (as its button does): the
//! study as JSON, or null out of memory.
EMSCRIPTEN_KEEPALIVE const char* nl_study() {
  const char* out = nullptr;
  if (app->runStudy())
    app->messages().unlessOutOfMemory("for the convergence study", [&] { out = text(studyJson(*app->study)); });
  return out;
}

//! Where the last frame laid out the `nth` panel item labelled `label` (its text before any "##"):
//! [left, top, right, bottom, found, whole, open] in canvas pixels; found 0 where there is none, whole
//! 0 where part of it is scrolled out of view, open 1 for a section's header that is open.
EMSCRIPTEN_KEEPALIVE const double* nl_panel_item(const char* label, int nth) {
  const auto r = itemRect(label ? label : "", nth);
  double* out = app->api.numbers;
  if (r) out[0] = r->min.x, out[1] = r->min.y, out[2] = r->max.x, out[3] = r->max.y;
  out[4] = r ? 1.0 : 0.0, out[5] = r && r->whole ? 1.0 : 0.0, out[6] = r && r->open ? 1.0 : 0.0;
  return out;
}

//! The mesh shown with a scheme's normals as `normals-lab export` writes it (`kind` 0), or the
//! normals as `normals-lab normals` prints them (1); null for a scheme of no such id, or out of memory.
EMSCRIPTEN_KEEPALIVE const char* nl_export(const char* id, int kind) {
  const auto s = ddg::schemeFromId(id ? id : "");
  const char* out = nullptr;
  if (s) app->messages().unlessOutOfMemory("to export", [&] { out = text(app->exportText(*s, kind == 1)); });
  return out;
}

//! The next frame draws the view to keep as a picture (a file offered to the person where `download`).
EMSCRIPTEN_KEEPALIVE void nl_keep_picture(int download) { app->keepPicture(download != 0); }

//! Everything back to the page as first opened (the panel's "reset everything").
EMSCRIPTEN_KEEPALIVE void nl_reset() {
  app->messages().unlessOutOfMemory("to reset", [] { app->resetAll(); });
}

//! The state that matters, as JSON.
EMSCRIPTEN_KEEPALIVE const char* nl_state() { return text(stateJson(*app)); }

}  // extern "C"
