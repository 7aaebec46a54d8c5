#include "app.h"

#include "clock.h"

#include <algorithm>
#include <cctype>
#include <iterator>

#include "browser.h"
#include "obj_io.h"
#include "surfaces.h"

const char* toolId(Tool t) {
  switch (t) {
    case Tool::Drag:
      return "drag";
    case Tool::Edge:
      return "edge";
    case Tool::Region:
      return "region";
    case Tool::Orbit:
      break;
  }
  return "orbit";
}

lab::ProceduralBase ShapeControls::base() const {
  const std::string_view name = ddg::kShapeIds[std::size_t(kind)];
  const auto tessellations = ddg::tessellationsOf(name);
  lab::ProceduralBase b;
  b.shape = std::string(name);
  b.resolution = resolution > 0 ? resolution : ddg::defaultResolution(name);
  b.tessellation = tessellations[std::size_t(std::clamp(tessellation, 0, int(tessellations.size()) - 1))];
  b.seed = std::uint64_t(std::max(0, seed));
  b.quads = quads;
  return b;
}

void ShapeControls::show(const lab::ProceduralBase& b) {
  const auto names = std::find(std::begin(ddg::kShapeIds), std::end(ddg::kShapeIds), b.shape);
  const auto tessellations = ddg::tessellationsOf(b.shape);
  kind = int(names == std::end(ddg::kShapeIds) ? 0 : names - std::begin(ddg::kShapeIds));
  tessellation = int(std::find(tessellations.begin(), tessellations.end(), b.tessellation) - tessellations.begin());
  resolution = b.resolution, seed = int(std::min<std::uint64_t>(b.seed, 1u << 30)), quads = b.quads;
}

App::App(unsigned threads, bool fine) : editor(threads), gpu(renderer), passThreads(threads), fineClock(fine) {
  editor.document().onStage([this](const ddg::SurfaceMesh& next, const ddg::Vec3& origin,
                                   const ddg::TriangleChange* change) { gpu.stage(doc(), next, origin, change); });
}

void App::apply(const lab::Change& change) {
  view.follow(change, doc());
  if (change.shown()) hoverVertex = drag.vertex = -1, drag.dragging = false;
  if (change.mesh && editor.scene() != drag.qScene)
    if ((drag.qScene = editor.scene())) drag.q = lab::startingQ(*drag.qScene), drag.draggingQ = false;
  // The panel's shape controls show a shape shown (a link or the console may have chosen it), so
  // that Generate starts from it; out of memory they keep what they showed (the mesh is whole).
  if (const auto* procedural = std::get_if<lab::ProceduralBase>(&doc().id().base); procedural && change.mesh) try {
      shape.show(*procedural);
    } catch (const std::bad_alloc&) {}
  gpu.apply(doc(), change, view);
  if (change.triangles) gpu.statisticsDirty = true;
  // A move's statistics over the whole mesh: live up to kLiveStatistics vertices (a few
  // milliseconds), once the drag ends on larger meshes (and a frame later when memory runs short).
  constexpr ddg::Index kLiveStatistics = 200000;
  if (!change.shown() && !change.moved.empty() && doc().mesh().nVertices() <= kLiveStatistics &&
      !messages().unlessOutOfMemory("for the statistics", [&] { view.heat.update(doc()); }))
    gpu.statisticsDirty = true;
}

void App::selectScheme(ddg::Scheme s) {
  view.scheme = s;
  gpu.attributesDirty = gpu.glyphsDirty = true;
}

bool App::openMeshId(const std::string& id) {
  lab::Change change;
  const bool opened = editor.open(id, change);
  apply(change);
  return opened;
}

bool App::runStudy() {
  const lab::ProceduralBase b = shape.base();
  return studyJustRun = messages().unlessOutOfMemory(
             "for the convergence study", [&] { study = ddg::convergenceStudy(b.shape, b.tessellation, 5, b.seed); });
}

void App::applyLink(const std::string& hash) {
  const lab::LinkOutcome opened = lab::openLink(hash, editor, view);
  apply(opened.change);
  if (opened.attributes) gpu.attributesDirty = true;
  if (opened.glyphs) gpu.glyphsDirty = true;
  if (opened.fetch) browser::loadShipped(opened.fetch->first, opened.fetch->second);
}

void App::stepLoading() {
  if (!loading) return;
  const double t0 = lab::nowMs();
  const lab::FileLoad::Stage stage = loading->stage();
  lab::Change change;
  lab::LoadStep step;
  do step = editor.stepLoad(*loading, change);
  while (step == lab::LoadStep::More && loading->stage() == stage &&
         lab::nowMs() - t0 < std::clamp(2.0 * frameWorkMs, 12.0, 250.0));
  if (step == lab::LoadStep::More) return;
  loading.reset();
  apply(change);
  browser::reportLoaded(step == lab::LoadStep::Shown ? nullptr : messages().error.c_str());
}

std::optional<App::LoadProgress> App::loadProgress() const {
  if (loading) return LoadProgress{loading->name, 1 + int(loading->stage()), loading->fraction()};
  if (reading) return LoadProgress{reading->first, 0, reading->second};
  return std::nullopt;
}

void App::resetAll() {
  const float radius = view.camera.sceneRadius;
  lab::Change change;
  editor.open(lab::kDefaultMesh, change);  // its history gone, as on a page just opened
  view = lab::View{};
  view.camera.reset(change.viewRadius.value_or(radius));
  change.viewRadius.reset();
  tool = Tool::Orbit, drag = DragState{}, shape = ShapeControls{}, flipMode = lab::FlipMode::KeepSurface;
  study.reset(), help = false, uiScalePending.reset(), demo = nullptr, demoStep = 0;
  setSplit(std::nullopt);
  editor.messages = {}, editor.awaited.reset();
  apply(change);
  gpu.attributesDirty = gpu.glyphsDirty = gpu.statisticsDirty = true;
}

std::string App::exportText(ddg::Scheme s, bool csv) const {
  const ddg::VertexNormals& normals = doc().normals(s);
  return csv ? ddg::normalsCsv(normals) : ddg::objWithNormals(doc().mesh(), normals, s);
}

std::string App::pictureName(const char* extension) const {
  std::string name = lab::formatBase(doc().id().base).substr(0, 60);
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '.') c = '-';
  return name + "." + std::string(ddg::schemeId(view.scheme)) + "." + extension;
}

bool App::showDemoStep(const lab::Demonstration& d, std::size_t step) {
  if (step >= d.steps.size()) return false;
  demo = &d, demoStep = step;
  applyLink(d.steps[step].link);
  return true;
}

Viewport App::viewport(double x) const {
  const Viewport vp = viewportOf(width, height, panelRight);
  if (!view.split) return vp;
  const Viewport right = halfOf(vp, 1);
  return halfOf(vp, x >= double(right.x0) ? 1 : 0);
}

void App::setSplit(std::optional<ddg::Scheme> s) {
  view.split = s;
  gpu.attributesDirty = gpu.glyphsDirty = true;
}

void App::hintSeen() {
  if (hint) hint = false, browser::rememberHintSeen();
}

const std::vector<lab::SchemeError>& App::rankingNow() const {
  return ranking.of(doc(), [&] { return lab::rankedErrors(doc()); });
}

const lab::LaplacianErrors& App::laplacianNow() const {
  return laplacian.of(doc(), [&] { return lab::laplacianErrors(doc().mesh()); });
}
