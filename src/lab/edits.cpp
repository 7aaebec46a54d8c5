#include "edits.h"

#include <algorithm>
#include <cstdio>
#include <type_traits>
#include <utility>

#include "analysis.h"
#include "clock.h"
#include "obj_io.h"
#include "surfaces.h"
#include "text.h"

namespace lab {

std::string knownMeshes() {
  std::string why;
  parseMeshId("", &why);
  return why;
}

static_assert(std::is_nothrow_move_assignable_v<HistoryStep> && std::is_nothrow_move_constructible_v<HistoryStep>,
              "steps are remembered into room made before the edit");

// What every mesh shown anew resets: the scene, the history, a file waited for; and, where the view
// is not kept, the last report of how far the normals moved.
Change Editor::shown(Change change, bool keepView) {
  scene_ = nullptr;
  undo_.clear(), redo_.clear(), move_.reset();
  awaited.reset();
  ++meshesShown;
  if (!keepView) moved = {};
  return change;
}

bool Editor::open(std::string_view idText, Change& change) {
  std::string why;
  const auto parsed = parseMeshId(idText, &why);
  const bool shapeOrScene = parsed && (std::holds_alternative<ProceduralBase>(parsed->id.base) ||
                                       std::holds_alternative<SceneBase>(parsed->id.base));
  if (!shapeOrScene) {
    messages.error = "no mesh is called '" + std::string(idText) + "': " + (parsed ? knownMeshes() : why);
    return false;
  }
  if (const auto* scene = std::get_if<SceneBase>(&parsed->id.base))
    change.merge(openScene(*findScene(scene->id), scene->level));
  else
    change.merge(openProcedural(std::get<ProceduralBase>(parsed->id.base)));
  if (!change.shown()) return false;
  replay(parsed->id.edits, parsed->editTexts, parsed->badEdit, change);
  return true;
}

Change Editor::openScene(const Scene& scene, std::optional<int> level) {
  const int at = scene.maxLevel > 0 ? std::clamp(level.value_or(scene.defaultLevel), 0, scene.maxLevel) : 0;
  const bool again = scene_ == &scene;
  Change change = shown(
      doc_.show(ddg::SurfaceMesh{scene.build(at)}, MeshId{SceneBase{scene.id, at}, {}}, std::nullopt, again), again);
  scene_ = &scene;
  return change;
}

// The exact normals come along, for the heatmap. The same vertices under another tessellation keep
// the view, and the report says how far each scheme moved.
Change Editor::openProcedural(const ProceduralBase& base) {
  try {
    ddg::ShapeMesh shape = ddg::makeShape(base.shape, {base.resolution, base.tessellation, base.seed, base.quads});
    ddg::SurfaceMesh m{shape.soup};
    const bool sameVertices = !doc_.empty() && doc_.mesh().positions() == m.positions();
    const Normals before = sameVertices ? doc_.normals() : Normals{};
    Change change =
        shown(doc_.show(std::move(m), MeshId{base, {}}, std::move(shape.exact), sameVertices), sameVertices);
    const std::string what = "tessellation now " + std::string(ddg::tessellationId(base.tessellation));
    if (sameVertices && !messages.unlessOutOfMemory("to report how far the normals moved",
                                                    [&] { report(before, what, nullptr, false); }))
      moved = {};
    return change;
  } catch (const std::bad_alloc&) {
    messages.error = "not enough memory to make " + formatBase(base);
  } catch (const std::exception& e) {
    messages.error = e.what();
  }
  return {};
}

namespace {

// Why a load failed, in the panel's words: where the file is not a mesh, its located error.
std::string loadFailure(const std::string& name) {
  try {
    throw;
  } catch (const ddg::InputError& e) {
    return e.what();
  } catch (const std::bad_alloc&) {
    return name + ": not enough memory to load this mesh";
  } catch (const std::exception& e) {
    return name + ": " + e.what();
  }
}

}  // namespace

std::unique_ptr<FileLoad> Editor::beginLoad(std::string_view bytes, const std::string& name, bool shipped,
                                            std::function<void()> release) {
  try {
    return std::make_unique<FileLoad>(bytes, name, shipped, std::move(release));
  } catch (...) {
    messages.error = loadFailure(name);
  }
  if (release) release();  // not taken by a load
  return nullptr;
}

LoadStep Editor::stepLoad(FileLoad& load, Change& change) {
  try {
    if (!load.mesh) {
      const double t0 = nowMs();
      const bool more = load.reader.step();
      if (load.reader.stage() != ddg::ObjReader::Stage::Lines && load.release)
        std::exchange(load.release, nullptr)();  // read: the bytes go, before the set-up's arrays need room
      if (!more) load.mesh.emplace(load.reader.take());
      load.parseMs += nowMs() - t0;
      return LoadStep::More;
    }
    parseMs = load.parseMs;
    const std::optional<AwaitedFile> waited = awaited;
    change.merge(shown(doc_.show(std::move(*load.mesh), std::move(load.id), std::nullopt), false));
    load.mesh.reset();
    messages.error.clear(), messages.warning.clear();
    for (const auto& w : load.report.warnings) messages.warning += "warning: " + w + "\n";
    if (waited && !load.shipped) replayAwaited(*waited, load.name, change);
    return LoadStep::Shown;
  } catch (...) {
    messages.error = loadFailure(load.name);
  }
  return LoadStep::Failed;
}

// A link's file opened from disk, now shown: the link's edits replayed where it is the same file.
void Editor::replayAwaited(const AwaitedFile& waited, const std::string& name, Change& change) {
  const auto& file = std::get<OpenedFileBase>(doc_.id().base);
  const bool same =
      waited.file.fingerprint.empty() ? waited.file.name == name : file.fingerprint == waited.file.fingerprint;
  if (same)
    messages.unlessOutOfMemory("to replay the link's edits",
                               [&] { replay(waited.edits, waited.editTexts, waited.badEdit, change); });
  else if (waited.editCount > 0)
    messages.warning += name + " is not the file the link was made with (" + waited.file.name +
                        (waited.file.name == name ? ", other contents" : "") + "): its " +
                        std::to_string(waited.editCount) + " edits were not replayed\n";
}

bool Editor::loadObj(std::string_view bytes, const std::string& name, bool shipped,
                     const std::function<void()>& release, Change& change) {
  const std::unique_ptr<FileLoad> load = beginLoad(bytes, name, shipped, release);
  if (!load) return false;
  for (;;)
    if (const LoadStep s = stepLoad(*load, change); s != LoadStep::More) return s == LoadStep::Shown;
}

bool Editor::await(std::string_view linkText) {
  const auto parsed = parseMeshId(linkText);
  if (!parsed) {
    messages.error = "the link's mesh '" + std::string(linkText) + "' names no file";
    return false;
  }
  AwaitedFile file{std::string(linkText), std::get<OpenedFileBase>(parsed->id.base),
                   parsed->id.edits,      parsed->editTexts,
                   parsed->badEdit,       0};
  file.editCount = split(linkText, '+').size() - 1;
  awaited = std::move(file);
  return true;
}

std::optional<Editor::TriangleEdit> Editor::randomFlipsOf(const ddg::SurfaceMesh& mesh, const RandomFlipsEdit& e,
                                                          std::size_t& flipped) {
  if (!mesh.isTriangleMesh()) {
    messages.error = "edge flips need a triangle mesh";
    return std::nullopt;
  }
  ddg::PolygonSoup soup = mesh.soup();
  const std::size_t count = std::size_t(e.count);
  // Any edge but one whose flip would make a degenerate or folded triangle (a flat quad's never does).
  std::optional<ddg::VertexNormals> computed;
  flipped = e.keepSurface ? ddg::flipRandomEdgesKeepingSurface(soup, e.seed, count, &mesh)
                          : ddg::flipRandomEdges(soup, e.seed, count, &mesh, &angleWeightedOf(mesh, computed));
  const std::string what = counted(flipped, "edge") + " flipped" + (e.keepSurface ? ", the surface kept" : "");
  return TriangleEdit{std::move(soup), what, e, e.keepSurface};
}

std::optional<Editor::TriangleEdit> Editor::edgeFlipOf(const ddg::SurfaceMesh& mesh, std::uint64_t a, std::uint64_t b) {
  const std::string edge = std::to_string(a + 1) + "-" + std::to_string(b + 1);
  ddg::PolygonSoup soup = mesh.soup();
  if (a >= mesh.nVertices() || b >= mesh.nVertices() || !ddg::flipEdge(soup, Index(a), Index(b), &mesh)) {
    messages.error =
        "edge " + edge +
        " cannot flip: it is on the boundary or beside a polygon, or the other diagonal is an edge already";
    return std::nullopt;
  }
  messages.error.clear();
  return TriangleEdit{std::move(soup), "edge " + edge + " flipped", FlipEdit{a, b}};
}

// None where cutting the region's polygons would make an invalid mesh (a diagonal that is an edge
// already, as where a triangle sits on a quad along two of its sides): refused, saying why.
std::optional<Editor::TriangleEdit> Editor::regionOf(const ddg::SurfaceMesh& mesh, const RegionEdit& e,
                                                     ddg::RegionReport& report) {
  const std::vector<Index> region = ddg::faceRegion(mesh, Index(e.face), e.rings);
  ddg::PolygonSoup soup = mesh.soup();
  std::optional<ddg::VertexNormals> computed;
  try {
    report = ddg::retriangulateRegion(soup, region, e.how, e.seed, &mesh, &angleWeightedOf(mesh, computed));
  } catch (const ddg::MeshError& error) {
    messages.error = "the edit '" + formatEdit(e) + "' is refused: it would make " + error.what();
    return std::nullopt;
  }
  messages.error.clear();
  const bool delaunay = e.how == ddg::RegionTriangulation::Delaunay;
  return TriangleEdit{std::move(soup),
                      std::to_string(region.size()) + " faces around face " + std::to_string(e.face + 1) +
                          " retriangulated (" + (delaunay ? "Delaunay" : "random") +
                          "): " + counted(report.polygonsSplit, "polygon") + " split, " +
                          counted(report.flips, "edge") + " flipped",
                      e};
}

// An edit of the triangles as a link holds it, where it applies to `mesh` (none: it does not).
std::optional<Editor::TriangleEdit> Editor::triangleEditOf(const ddg::SurfaceMesh& mesh, const Edit& edit) {
  std::size_t flipped = 0;
  ddg::RegionReport report;
  if (const auto* e = std::get_if<RandomFlipsEdit>(&edit)) return randomFlipsOf(mesh, *e, flipped);
  // An edge between two triangles flips on a mesh of polygons too, as the edge tool flips it.
  if (const auto* e = std::get_if<FlipEdit>(&edit)) return edgeFlipOf(mesh, e->a, e->b);
  if (const auto* e = std::get_if<RegionEdit>(&edit); e && e->face < mesh.nFaces()) return regionOf(mesh, *e, report);
  return std::nullopt;
}

// How far each scheme's normals moved from `before` to the mesh shown (same vertices, other
// triangles). Where `changed` lists the only vertices whose normals can have moved, `before` holds
// theirs alone, and every other vertex counts as not moved (the same bits: an angle of exactly 0).
void Editor::report(const Normals& before, const std::string& what, const std::vector<Index>* changed,
                    bool surfaceKept) {
  moved.text = what + ", no vertex moved; each scheme's normals moved by:\n";
  const Normals after = changed ? doc_.normalsAt(*changed) : Normals{};
  for (std::size_t s = 0; s < ddg::kSchemeCount; ++s) {
    const ddg::VertexNormals& now = doc_.normals()[s];
    auto st = ddg::angleStatistics(ddg::anglesBetween(before[s], changed ? after[s] : now));
    if (changed) {  // the mean over every vertex defined in both: the changed ones' and the others' (defined alike)
      const std::size_t compared =
          now.normal.size() - now.countUndefined() - (after[s].normal.size() - after[s].countUndefined()) + st.count;
      st.mean = compared ? st.mean * double(st.count) / double(compared) : 0.0;
    }
    moved.max[s] = st.max, moved.mean[s] = st.mean;
    char line[160];
    std::snprintf(line, sizeof line, "%-17s mean %8.4f°  max %8.4f°\n",
                  std::string(ddg::schemeName(ddg::kSchemes[s])).c_str(), st.mean, st.max);
    moved.text += line;
  }
  std::string moving, still;  // the schemes that moved, and those that did not (below 1e-9°)
  for (std::size_t s = 0; s < ddg::kSchemeCount; ++s) {
    std::string& list = moved.max[s] < 1e-9 ? still : moving;
    if (!list.empty()) list += ", ";
    list += ddg::schemeName(ddg::kSchemes[s]);
  }
  moved.text += "moved: " + (moving.empty() ? std::string("none") : moving) +
                "; not moved: " + (still.empty() ? std::string("none") : still) + "\n";
  if (surfaceKept)
    moved.text +=
        "The surface is the same, only the cut of its flat quads changed: angle weighting, mean curvature and "
        "Gauss curvature depend on the flat pieces (a planar quad's tip angles and area gradient are the same "
        "for either diagonal; a flat edge has no dihedral angle). Equal and area weighting count the triangles; "
        "sphere-inscribed weighting moves too, except where a quad's four corners lie on one circle (its terms "
        "then sum the same for either diagonal).\n";
}

namespace {
// The faces `step` changes, as they are in `was`: those listed (`changed`), or (none) all.
void keepFacesBefore(HistoryStep& step, const ddg::SurfaceMesh& was, const std::vector<Index>* changed) {
  if (!changed) {
    step.corners = was.faceVertices(), step.faceStart = was.faceStart();
    return;
  }
  step.faces = *changed;
  step.corners.reserve(3 * step.faces.size());
  for (Index f : step.faces)
    for (Index k = was.faceStart()[f]; k < was.faceStart()[f + 1]; ++k) step.corners.push_back(was.faceVertices()[k]);
}
}  // namespace

// After edge flips only the changed faces' vertices: their normals recomputed, and compared. Where
// `step` is given, the faces before go into it and it into the history (room made before the edit).
Change Editor::showRetriangulated(ddg::SurfaceMesh mesh, MeshId id, const std::string& what, bool surfaceKept,
                                  HistoryStep* step) {
  auto triangles = ddg::changedTriangles(doc_.mesh(), mesh);
  const Normals before = triangles ? doc_.normalsAt(triangles->vertices) : doc_.normals();
  const bool local = triangles.has_value();
  if (step) {
    keepFacesBefore(*step, doc_.mesh(), triangles ? &triangles->faces : nullptr);
    undo_.reserve(undo_.size() + 1);
  }
  Change change = doc_.showEdited(std::move(mesh), std::move(id), std::move(triangles));
  scene_ = nullptr, awaited.reset(), ++meshesShown;
  if (step) remember(std::move(*step));
  const std::vector<Index>* only = local ? &change.vertices : nullptr;
  if (!messages.unlessOutOfMemory("to report how far the normals moved",
                                  [&] { report(before, what, only, surfaceKept); }))
    moved = {};
  return change;
}

const ddg::VertexNormals& Editor::angleWeightedOf(const ddg::SurfaceMesh& mesh,
                                                  std::optional<ddg::VertexNormals>& computed) const {
  if (!doc_.empty() && &mesh == &doc_.mesh()) return doc_.normals(ddg::Scheme::AngleWeighted);
  return computed.emplace(ddg::vertexNormals(mesh, ddg::Scheme::AngleWeighted));
}

namespace {
std::string faultText(const ddg::TriangleFault& fault) {
  const auto& c = fault.corners;
  const std::string triangle = "the triangle of vertices " + std::to_string(c[0] + 1) + ", " +
                               std::to_string(c[1] + 1) + " and " + std::to_string(c[2] + 1);
  if (fault.degenerate)
    return "it would make " + triangle +
           " degenerate (its area at most 1e-10 of its perimeter squared: its corners on a line)";
  char degrees[32];
  std::snprintf(degrees, sizeof degrees, "%.1f°", fault.degrees);
  return "it would fold " + triangle + " over: its normal " + degrees + " from vertex " +
         std::to_string(fault.vertex + 1) + "'s angle-weighted normal before the edit";
}
}  // namespace

// The edited triangles' mesh, built from `like`'s pairing where few faces changed. None where the
// edit would make an invalid mesh (a region's polygon cut along a diagonal that is an edge already),
// or a degenerate or folded triangle: refused, saying why.
std::optional<ddg::SurfaceMesh> Editor::built(TriangleEdit& e, const ddg::SurfaceMesh& like) {
  const std::string refused = "the edit '" + formatEdit(e.edit) + "' is refused: ";
  std::optional<ddg::SurfaceMesh> mesh;
  try {
    mesh.emplace(std::move(e.soup), like);
  } catch (const ddg::MeshError& error) {
    messages.error = refused + "it would make " + error.what();
    return std::nullopt;
  }
  std::optional<ddg::VertexNormals> computed;
  if (const auto fault = ddg::firstFaultOfEdit(like, *mesh, angleWeightedOf(like, computed))) {
    messages.error = refused + faultText(*fault);
    return std::nullopt;
  }
  return mesh;
}

// An edit of the triangles shown, remembered for undo; a new one (not a redo) ends what there was to redo.
Change Editor::retriangulate(TriangleEdit e, bool redoing) {
  auto mesh = built(e, doc_.mesh());
  if (!mesh) return {};
  MeshId id = doc_.id();
  id.edits.push_back(e.edit);
  HistoryStep step;
  step.edit = e.edit, step.sceneBefore = scene_, step.what = e.what, step.surfaceKept = e.surfaceKept;
  Change change = showRetriangulated(std::move(*mesh), std::move(id), e.what, e.surfaceKept, &step);
  if (change.shown() && !redoing) redo_.clear();
  return change;
}

Change Editor::flipRandomEdges(std::uint64_t seed, std::size_t count, std::size_t& flipped, FlipMode mode) {
  flipped = 0;
  Change change;
  if (doc_.empty()) return change;
  if (count == 0) {  // said before the soup's copy and the shuffle of every edge
    messages.error = "no edge to flip: the count is 0";
    return change;
  }
  const bool keep = mode == FlipMode::KeepSurface;
  messages.unlessOutOfMemory("to flip the edges", [&] {
    auto e = randomFlipsOf(doc_.mesh(), RandomFlipsEdit{seed, count, keep}, flipped);
    if (e && flipped > 0) change = retriangulate(std::move(*e));
    else if (e && keep)
      messages.error =
          "no edge can flip keeping the surface: no two neighbouring triangles of this mesh lie in one plane as a "
          "convex quad (the regular cylinder, torus, plane and cube have such edges; flips of any edge change the "
          "surface too)";
    else if (e)
      messages.error =
          "no edge could flip: every interior edge's other diagonal is an edge already, or there is no interior edge";
  });
  return change;
}

Change Editor::flipEdge(Index a, Index b) {
  auto e = edgeFlipOf(doc_.mesh(), a, b);
  return e ? retriangulate(std::move(*e)) : Change{};
}

// A region that changes nothing (Delaunay already, no polygon to split) adds no edit to the id.
Change Editor::retriangulateRegion(Index face, int rings, ddg::RegionTriangulation how, std::uint64_t seed,
                                   ddg::RegionReport& report) {
  auto e = regionOf(doc_.mesh(), RegionEdit{face, rings, how, seed}, report);
  if (e && report.polygonsSplit == 0 && report.flips == 0) {
    messages.error =
        "the faces around face " + std::to_string(face + 1) + " stay as they are: " +
        (how == ddg::RegionTriangulation::Delaunay ? "they are Delaunay already" : "no edge of them could flip");
    return {};
  }
  return e ? retriangulate(std::move(*e)) : Change{};
}

// A run of edits of the triangles is made on a mesh of its own and shown once, at its end: showing
// a mesh (its hierarchy, normals, buffers) was most of an edit's time on large meshes.
bool Editor::replay(const std::vector<Edit>& edits, const std::vector<std::string>& texts,
                    const std::optional<std::string>& badEdit, Change& change) {
  std::optional<ddg::SurfaceMesh> edited;  // the run's triangles so far, not shown yet
  std::vector<HistoryStep> steps;          // theirs, for undo once shown
  MeshId editedId;
  std::string what;
  int run = 0;
  bool kept = true;  // every edit of the run kept the surface
  auto show = [&] {  // false out of memory: the mesh shown stays as it was before the run
    const bool ok = !edited || messages.unlessOutOfMemory("to show the link's edits", [&] {
      undo_.reserve(undo_.size() + steps.size());
      change.merge(showRetriangulated(std::move(*edited), editedId,
                                      run == 1 ? what : std::to_string(run) + " edits of the link replayed", kept));
      for (auto& step : steps) remember(std::move(step));
      redo_.clear();
    });
    edited.reset(), steps.clear(), run = 0, kept = true;
    return ok;
  };
  auto stop = [&](const std::string& text) {
    show();
    if (messages.error.empty()) messages.error = "the link's edit '" + text + "' does not apply to this mesh";
    return false;
  };
  for (std::size_t i = 0; i < edits.size(); ++i) {
    const Edit& edit = edits[i];
    const ddg::SurfaceMesh& mesh = edited ? *edited : doc_.mesh();
    bool applied = false;
    if (const auto* m = std::get_if<MoveEdit>(&edit)) {
      if (m->vertex < mesh.nVertices()) {
        if (!show()) return false;
        const std::size_t recorded = doc_.id().edits.size();
        change.merge(move(Index(m->vertex), m->position));
        applied = doc_.id().edits.size() > recorded;  // a move records itself where the vertex moved
      }
    } else {
      messages.unlessOutOfMemory("to replay the link's edits", [&] {
        auto e = triangleEditOf(mesh, edit);
        auto next = e ? built(*e, mesh) : std::nullopt;
        if (!next) return;
        HistoryStep step;
        step.edit = e->edit, step.sceneBefore = edited ? nullptr : scene_, step.what = e->what;
        step.surfaceKept = e->surfaceKept;
        const auto triangles = ddg::changedTriangles(mesh, *next);
        keepFacesBefore(step, mesh, triangles ? &triangles->faces : nullptr);
        steps.push_back(std::move(step));
        if (!edited) editedId = doc_.id();
        editedId.edits.push_back(e->edit), what = std::move(e->what), kept = kept && e->surfaceKept;
        edited = std::move(*next), ++run, applied = true;
      });
    }
    if (!applied) return stop(i < texts.size() ? texts[i] : formatEdit(edit));
  }
  if (badEdit) return stop(*badEdit);
  return show();
}

// A move's room in the history and in the id is made before the vertex moves: once it has moved,
// recording it allocates nothing, and the id always reopens to the mesh.
bool Editor::beginMove(Index v) {
  return messages.unlessOutOfMemory("to move the vertex", [&] {
    doc_.id().edits.reserve(doc_.id().edits.size() + 1);
    undo_.reserve(undo_.size() + 1);
    const Vec3 at = doc_.mesh().position(v);
    move_.emplace();
    move_->edit = MoveEdit{v, at}, move_->from = at;
  });
}

bool Editor::beginDrag(Index v) { return beginMove(v); }

Change Editor::moveTo(Index v, const Vec3& p) {
  try {
    return doc_.moveVertex(v, p);
  } catch (const ddg::MeshError& e) {
    messages.error = e.what();
  } catch (const std::bad_alloc&) {
    messages.error = "not enough memory to move the vertex";
  }
  return {};
}

Change Editor::dragTo(Index v, const Vec3& p) { return moveTo(v, p); }

void Editor::endDrag() { recordLastMove(); }

// The move begun has ended where its vertex is now: the id and the history record it, unless the
// vertex is where it was.
void Editor::recordLastMove(bool redoing) {
  if (!move_) return;
  const Index v = Index(std::get<MoveEdit>(move_->edit).vertex);
  const Vec3 now = doc_.mesh().position(v);
  if (now != move_->from) {
    move_->edit = MoveEdit{v, now};
    doc_.id().edits.push_back(move_->edit);  // into the room beginMove made
    remember(std::move(*move_));
    if (!redoing) redo_.clear();
  }
  move_.reset();
}

Change Editor::move(Index v, const Vec3& p) { return moveOnce(v, p, false); }

Change Editor::moveOnce(Index v, const Vec3& p, bool redoing) {
  if (!beginMove(v)) return {};
  Change change = moveTo(v, p);
  if (!change.any()) {
    move_.reset();
    return change;
  }
  recordLastMove(redoing);
  return change;
}

// Into the room made before the edit (the oldest step goes beyond kHistorySteps).
void Editor::remember(HistoryStep&& step) noexcept {
  if (undo_.size() >= kHistorySteps) undo_.erase(undo_.begin());
  undo_.push_back(std::move(step));
}

// The triangles before `step` (the last edit) on the vertices as they are, the id without its last edit.
Change Editor::undoTriangles(const HistoryStep& step) {
  const ddg::SurfaceMesh& now = doc_.mesh();
  ddg::PolygonSoup soup;
  if (step.faceStart.empty()) {
    soup = now.soup();
    for (std::size_t i = 0; i < step.faces.size(); ++i)
      std::copy_n(step.corners.begin() + std::ptrdiff_t(3 * i), 3,
                  soup.faceVertices.begin() + soup.faceStart[step.faces[i]]);
  } else {
    soup.positions = now.positions(), soup.faceVertices = step.corners, soup.faceStart = step.faceStart;
  }
  MeshId id = doc_.id();
  id.edits.pop_back();
  Change change = showRetriangulated(ddg::SurfaceMesh(std::move(soup), now), std::move(id), step.what + ", undone",
                                     step.surfaceKept);
  scene_ = step.sceneBefore;
  return change;
}

bool Editor::undo(Change& change) {
  if (undo_.empty() || doc_.empty() || move_) return false;  // not in the middle of a drag
  const HistoryStep& step = undo_.back();
  Change undone;
  if (!messages.unlessOutOfMemory("to undo the edit",
                                  [&] {
                                    redo_.reserve(redo_.size() + 1);
                                    if (const auto* m = std::get_if<MoveEdit>(&step.edit)) {
                                      undone = moveTo(Index(m->vertex), step.from);
                                      if (undone.any()) doc_.id().edits.pop_back();
                                    } else {
                                      undone = undoTriangles(step);
                                    }
                                  }) ||
      !undone.any())
    return false;
  redo_.push_back(std::move(undo_.back()));  // into the room made
  undo_.pop_back();
  change.merge(std::move(undone));
  return true;
}

// A move again, or the edit of the triangles made again on the triangles it was made on (the same
// result: every edit is a function of the mesh it applies to).
Change Editor::redoStep(const HistoryStep& step) {
  if (const auto* m = std::get_if<MoveEdit>(&step.edit)) return moveOnce(Index(m->vertex), m->position, true);
  auto e = triangleEditOf(doc_.mesh(), step.edit);
  if (!e) return {};
  return retriangulate(std::move(*e), true);
}

bool Editor::redo(Change& change) {
  if (redo_.empty() || doc_.empty() || move_) return false;
  Change redone;
  if (!messages.unlessOutOfMemory("to redo the edit", [&] { redone = redoStep(redo_.back()); }) || !redone.any())
    return false;
  redo_.pop_back();
  change.merge(std::move(redone));
  return true;
}

}  // namespace lab
