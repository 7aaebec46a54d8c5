// Normals Lab in the browser: the mesh shaded by a chosen vertex-normal scheme, glyphs, heatmaps of
// the angle between schemes, and a scripting API on window.normalsLab (web/normals-lab.js).

#include <emscripten.h>
#include <emscripten/html5.h>
#define GLFW_INCLUDE_ES3
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cfloat>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <iterator>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <utility>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_inverse.hpp>

#include "allocation_failure.h"
#include "analysis.h"
#include "bench.h"
#include "camera.h"
#include "fingerprint.h"
#include "geometry.h"
#include "imgui.h"
#include "imgui_impl_glfw.h"
#include "imgui_impl_opengl3.h"
#include "imgui_internal.h"  // ErrorCheckEndFrameRecover: a frame cut short by std::bad_alloc
#include "normals.h"
#include "obj_io.h"
#include "ray_cast.h"
#include "renderer.h"
#include "shapes.h"
#include "study.h"
#include "surfaces.h"
#include "tessellation.h"

namespace {

using ddg::Index;
using ddg::Vec3;

// Okabe–Ito colours, distinguishable with every common colour-vision deficiency; kSchemes order.
const glm::vec3 kSchemeColors[ddg::kSchemeCount] = {{0.902f, 0.624f, 0.0f}, {0.337f, 0.706f, 0.914f}, {0.0f, 0.620f, 0.451f},
                                                    {0.835f, 0.369f, 0.0f}, {0.800f, 0.475f, 0.655f}, {0.0f, 0.447f, 0.698f}};
// Scheme s's colour for the panel's widgets.
ImVec4 schemeColor(std::size_t s) { return ImVec4(kSchemeColors[s].x, kSchemeColors[s].y, kSchemeColors[s].z, 1.0f); }
// Under the schemes' list, the one shown: its term and what sets it apart (the font has Latin-1,
// not Greek, so the letters are spelt out).
const char* const kSchemeNotes[ddg::kSchemeCount] = {
    "sum of N_f: every face counts the same, however small, so the normal changes when the faces "
    "around p are cut differently.",
    "sum of A_f N_f, the vector area (1/3 of it is the volume gradient): large faces count more. "
    "At a vertex inside the surface it depends only on the ring of neighbours, not on where p is.",
    "sum of theta_f N_f, theta_f the tip angle at p: unchanged however the faces around p are cut "
    "into flat pieces.",
    "the area gradient, sum of ½ u_f-perp (the cotan formula on triangles): outward on convex surfaces, "
    "inward on concave ones, undefined where the surface is flat.",
    "sum of (e_j × e_j+1) / (|e_j|² |e_j+1|²), e_j = p_j - p (Max 1999): exact when p and its "
    "neighbours lie on a sphere.",
    "sum of -½ phi_e ê over the edges e at p, phi_e the signed dihedral angle: the gradient of the "
    "total mean curvature, outward where the Gauss curvature is positive (beyond the homework).",
};
constexpr int kExact = int(ddg::kSchemeCount);  // heatmap comparison against the exact normal

// The glyph length, in mean edge lengths: the slider's range and the default (which links omit).
constexpr struct {
  float lo, hi, standard;
} kGlyphLength{0.1f, 10.0f, 0.8f};

struct Lab {
  GLFWwindow* window = nullptr;
  Renderer renderer;
  OrbitCamera camera;

  std::optional<ddg::SurfaceMesh> mesh;
  std::optional<ddg::TriangleBvh> bvh;  // for picking, refitted as vertices move
  std::string meshId;
  Vec3 origin{0.0};
  double meanEdge = 1.0;  // the mean halfedge length
  std::array<ddg::VertexNormals, ddg::kSchemeCount> normals;
  ddg::NormalsWorkspace workspace;
  std::optional<ddg::VertexNormals> exact;  // procedural shapes whose true normal is known
  std::optional<ddg::Study> study;          // the last convergence study the panel ran
  bool studyJustRun = false;                // the panel then opens its section and scrolls to it

  int scheme = int(ddg::Scheme::AngleWeighted);
  bool wireframe = true, flat = false, glyphs = false, allGlyphs = false, heatmap = false;
  float glyphLength = kGlyphLength.standard;  // × mean edge length
  int glyphBuilds = 0;       // full glyph uploads (state(): the length slider causes none)
  int meshesShown = 0;       // setMesh calls (state(): a link's run of edits shows the mesh once)
  int glyphStride = 1;
  int heatA = int(ddg::Scheme::EquallyWeighted), heatB = int(ddg::Scheme::AngleWeighted);
  float heatMax = 5.0f;
  ddg::AngleStatistics stats;
  std::vector<float> histogram;
  bool attributesDirty = true, glyphsDirty = true, fitHeatRange = true;
  // Only the heatmap's statistics over the whole mesh are stale: the vertices' attributes were
  // written where they changed (a drag, edge flips), and a whole upload is not needed.
  bool statisticsDirty = false;

  std::string error, warning;
  // A link's mesh that is a file opened from disk: its id (the link's, kept in the address bar),
  // fingerprint (empty in links from before they had one), name and edits, until the user opens it.
  struct AwaitedFile {
    std::string id, fingerprint, name;
    std::vector<std::string> edits;
  };
  std::optional<AwaitedFile> awaited;
  float uiScale = 1.0f;
  int hoverVertex = -1;
  float hoverWidth = 0.0f;  // the vertex's table, in canvas pixels (0: none shown)
  double lastMouseX = -1, lastMouseY = -1;

  // Procedural shape controls (the catalogue of surfaces.h) and the shipped teaching set.
  int shapeKind = 1, resolution = 3, tessellation = 0, seed = 1;
  bool quads = false;
  std::vector<std::string> shipped;  // file names under meshes/, handed over by the page
  int shippedChoice = 0;

  std::vector<std::pair<int, int>> keyPresses;  // (key, mods), queued by the GLFW callback: a tap within one frame still counts
  bool doubleClicked = false;                    // likewise: two clicks within one slow frame are still a double-click
  double lastClickTime = -1e9, lastClickX = 0, lastClickY = 0;

  // The drag demo (Exercises 2.3–2.6 live): tool, the vertex being dragged, undo, the totals.
  bool dragTool = false, dragging = false;
  bool alongNormal = false;  // the drag moves the vertex along its normal (as Shift does): a touch screen has no Shift
  int dragVertex = -1;
  std::vector<std::pair<Index, Vec3>> undo;  // (vertex, position before the drag)
  ddg::MeshTotals totals;  // area, volume, vector area (Exercise 2.2's too), halfedge lengths
  Vec3 areaGradient{0.0}, areaGradientFD{0.0}, volumeGradient{0.0}, volumeGradientFD{0.0};
  // Exercise scenes: the current one (or none), Exercise 2.1's point q.
  int scene = -1;
  double recomputeMs = 0.0, localUpdateMs = -1.0, glyphMs = 0.0;  // the panel's performance line (−1: no move timed yet)
  unsigned recomputeThreads = 1;  // and on how many threads that recompute ran
  double parseMs = 0.0, setupMs = 0.0, bvhMs = 0.0, moveMs = -1.0;   // the last OBJ parse, mesh set-up, hierarchy build, vertex move
  double editMs = -1.0;   // the last edit of the triangles (edge flips, a region): its normals' recompute (−1: none on this mesh)
  Index editVertices = 0;  // and at how many vertices: those of the changed faces
  glm::vec2 sceneQ{0.3f, 0.4f};
  // The tessellation lab: how far each scheme's normals moved at the last edge flips.
  std::string flipReport;
  std::array<double, ddg::kSchemeCount> movedMax{}, movedMean{};  // per scheme, the largest and the mean angle a normal moved
  int flipSeed = 1;
  bool edgeTool = false;
  // Region retriangulation: the tool (click a face), how many rings around it, Delaunay or random.
  bool regionTool = false;
  int regionRings = 2;
  int regionMode = 0;  // 0 Delaunay, 1 random
  bool draggingQ = false;  // Exercise 2.1: q follows the mouse
  bool readyReported = false;
  long frame = 0;
  std::string lastHash;
  int width = 0, height = 0;
  float panelRight = 0.0f;  // where the panel ends, in canvas pixels: the 3-D view starts there
  float pixelRatio = 1.0f;
};
Lab lab;

// Canvas pixels per CSS pixel of the UI: the projector setting times the device pixel ratio.
float uiPixels() { return lab.uiScale * lab.pixelRatio; }

// The part of the canvas the 3-D view uses: right of the panel when the canvas is wide enough for
// both, so that the mesh is not hidden behind it; the whole canvas otherwise.
struct Viewport {
  float x0, width, height;
  float aspect() const { return width / height; }
};
Viewport viewport() {
  const float w = float(lab.width), h = float(std::max(lab.height, 1));
  if (lab.panelRight > 0.0f && w > 2.2f * lab.panelRight) return {lab.panelRight, w - lab.panelRight, h};
  return {0.0f, std::max(w, 1.0f), h};
}
glm::mat4 viewProjection() { return lab.camera.projection(viewport().aspect()) * lab.camera.view(); }

glm::vec3 viridis(float t) {  // the shader's polynomial, for the colour bar
  const glm::vec3 c0(0.2777273f, 0.0054073f, 0.3340998f), c1(0.1050930f, 1.4046135f, 1.3845902f), c2(-0.3308618f, 0.2148476f, 0.0950952f),
      c3(-4.6342305f, -5.7991010f, -19.3324410f), c4(6.2282699f, 14.1799334f, 56.6905526f), c5(4.7763850f, -13.7451454f, -65.3530326f),
      c6(-5.4354559f, 4.6458526f, 26.3124352f);
  t = std::clamp(t, 0.0f, 1.0f);
  return c0 + t * (c1 + t * (c2 + t * (c3 + t * (c4 + t * (c5 + t * c6)))));
}

// The parts of s between the separators (none after a last one). Not through a stringstream: out of
// memory, getline sets the stream's badbit instead of throwing, and a link would come apart silently.
std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  for (std::size_t begin = 0; begin < s.size();) {
    const std::size_t end = std::min(s.find(sep, begin), s.size());
    parts.push_back(s.substr(begin, end - begin));
    begin = end + 1;
  }
  return parts;
}

// The integer a link's text begins with (0 where none), clamped to [lo, hi]: std::atoi's result out
// of int's range is undefined, strtoll's is its limit.
int clampedInt(const std::string& text, int lo, int hi) { return int(std::clamp<long long>(std::strtoll(text.c_str(), nullptr, 10), lo, hi)); }

// Files opened from disk in links: a link can name such a file but not carry it. Its id is
// obj:FINGERPRINT:NAME, the name percent-encoded so that a '+', '&' or '#' in it does not end the id
// or the link's field; the link then waits for the user to open that file, and replays its edits on it.
std::string percentEncoded(const std::string& text) {
  std::string out;
  for (const unsigned char c : text) {
    if ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '-' || c == '_') {
      out += char(c);
    } else {
      char escaped[4];
      std::snprintf(escaped, sizeof escaped, "%%%02X", c);
      out += escaped;
    }
  }
  return out;
}

std::string percentDecoded(const std::string& text) {
  auto digit = [](char c) { return c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : c >= 'A' && c <= 'F' ? c - 'A' + 10 : -1; };
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '%' && i + 2 < text.size() && digit(text[i + 1]) >= 0 && digit(text[i + 2]) >= 0) {
      out += char(16 * digit(text[i + 1]) + digit(text[i + 2]));
      i += 2;
    } else {
      out += text[i];
    }
  }
  return out;
}

std::string fileOpenedId(std::string_view bytes, const std::string& name) {
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(ddg::fingerprint(bytes)));
  return "obj:" + std::string(hex) + ":" + percentEncoded(name);
}

// The fingerprint and the name of a file opened from disk, from its id without the edits (obj:NAME
// in links from before they had a fingerprint: none).
std::pair<std::string, std::string> fileOpenedOf(const std::string& base) {
  const auto fields = split(base, ':');
  const bool fingerprinted = fields.size() == 3 && fields[1].size() == 16 && fields[1].find_first_not_of("0123456789abcdef") == std::string::npos;
  return fingerprinted ? std::pair(fields[1], percentDecoded(fields[2])) : std::pair(std::string(), base.substr(std::min<std::size_t>(4, base.size())));
}

// "1 face", "2 faces".
std::string counted(std::size_t n, const char* one, const char* many = nullptr) {
  return std::to_string(n) + " " + (n == 1 ? one : many ? many : std::string(one) + "s");
}

// The panel's name for the mesh: its id without the edits (a file by its name), then the edits
// counted by kind. The id itself is the link's: every drag adds its coordinates to 17 digits, and
// after a few drags the panel's first lines would be digits.
std::string meshLabel() {
  const auto parts = split(lab.meshId, '+');
  if (parts.empty()) return lab.meshId;
  std::string label = parts[0].rfind("obj:", 0) == 0 ? fileOpenedOf(parts[0]).second : parts[0];
  struct Kind {
    const char *id, *one, *many;
    std::size_t count = 0;
  };
  Kind kinds[] = {{"flips", "run of random flips", "runs of random flips"},
                  {"flip", "edge flip", "edge flips"},
                  {"region", "region retriangulated", "regions retriangulated"},
                  {"move", "vertex move", "vertex moves"}};
  for (std::size_t i = 1; i < parts.size(); ++i)
    for (Kind& kind : kinds)
      if (parts[i].rfind(std::string(kind.id) + ":", 0) == 0) ++kind.count;
  const char* separator = ", edited: ";
  for (const Kind& kind : kinds)
    if (kind.count > 0) label += separator + counted(kind.count, kind.one, kind.many), separator = ", ";
  return label;
}

// The threads of the whole-mesh pass: with pthreads (app-threads.js, a cross-origin isolated page)
// as many as the workers that start with the module and the page's thread (two), and the cores allow;
// else one.
unsigned passThreads() {
#if defined(__EMSCRIPTEN_PTHREADS__)
  static const unsigned threads = std::clamp(std::thread::hardware_concurrency(), 1u, unsigned(NL_WASM_THREADS));
  return threads;
#else
  return 1;
#endif
}

// Whether the page's clock resolves microseconds: in a cross-origin isolated page (5 µs in
// Chromium); elsewhere it ticks in tenths of a millisecond.
bool fineClock() {
  static const bool fine = EM_ASM_INT({ return self.crossOriginIsolated ? 1 : 0; }) != 0;
  return fine;
}

// Recomputes every scheme's normals of `mesh` into the app's arrays, timing the call (the panel's
// "per recompute"). A page that is not cross-origin isolated has a clock that ticks in tenths of a
// millisecond, longer than a small mesh's recompute: that one is made again, with the same result,
// until a millisecond has passed, and the mean is shown.
void recomputeNormals(const ddg::SurfaceMesh& mesh) {
  using S = ddg::Scheme;
  const unsigned threads = passThreads();
  const double t0 = emscripten_get_now();
  int calls = 0;
  double elapsed = 0.0;
  do {
    ddg::vertexNormalsInto(mesh, {S::EquallyWeighted, S::AreaWeighted, S::AngleWeighted, S::MeanCurvature, S::SphereInscribed, S::GaussCurvature},
                           lab.workspace, lab.normals, threads);
    elapsed = emscripten_get_now() - t0, ++calls;
  } while (elapsed < 1.0 && calls < 1000);
  lab.recomputeMs = elapsed / calls;
  lab.recomputeThreads = mesh.isTriangleMesh() ? lab.workspace.threads : 1;  // the pass takes fewer on a small mesh
}

// A duration read once on the page's clock, as the panel shows it: on a coarse clock, below one tick
// "< 0.1 ms"; on a fine one, below a millisecond to a microsecond.
std::string onceText(double ms) {
  char text[32];
  if (fineClock() && ms < 1.0) std::snprintf(text, sizeof text, "%.3f ms", ms);
  else if (ms < 0.1) return "< 0.1 ms";
  else std::snprintf(text, sizeof text, "%.1f ms", ms);
  return text;
}

// Runs `work` (an edit of the mesh shown, a rebuild of what draws it); out of memory, says so in the
// panel and returns false: an edit leaves the mesh as it was (setMesh replaces it whole or not at
// all) or, short of memory only for its report, the new mesh without one.
template <class F>
bool unlessOutOfMemory(const char* what, F&& work) {
  try {
    work();
    return true;
  } catch (const std::bad_alloc&) {
    lab.error = std::string("not enough memory ") + what;
    return false;
  }
}

void updateAttributesOf(const std::vector<Index>& vertices);
void updateGlyphsOf(const std::vector<Index>& vertices);

// Shows `mesh`. Out of memory (std::bad_alloc, thrown on), the mesh shown stays, whole: what can run
// short runs before anything of it changes — the picking hierarchy into a copy of its own, the GPU
// buffers' arrays before they are handed over — but the normals, which go into the shown mesh's
// arrays (fresh ones would hold both meshes' at once), and are then computed again for it.
// `change`, where given, is where `mesh` differs from the mesh shown (ddg::changedTriangles: the same
// positions, a few other triangles): only its vertices' normals are recomputed, and only its faces'
// totals, picking boxes and triangles drawn are taken again.
void setMesh(ddg::SurfaceMesh mesh, std::string id, std::optional<ddg::VertexNormals> exact, bool keepView = false,
             const ddg::TriangleChange* change = nullptr) {
  const double setupStart = emscripten_get_now();
  Vec3 lo(INFINITY), hi(-INFINITY);
  if (!change || !keepView)  // for the view; after edge flips, kept
    for (const Vec3& p : mesh.positions()) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
  const Vec3 origin = change ? lab.origin : 0.5 * (lo + hi);  // the same positions: the same origin
  ddg::MeshTotals totals = change ? lab.totals : ddg::meshTotals(mesh);
  if (change)
    for (Index f : change->faces) totals.add(*lab.mesh, f, -1.0), totals.add(mesh, f);
  const double bvhStart = emscripten_get_now();
  // Other triangles on the same vertices (another tessellation): the hierarchy shown, copied and
  // refitted, where its faces are as many and as large (a million faces in Chromium: 0.34 s to build,
  // 0.05-0.07 s to copy and refit after the first flip's 0.23: tests/e2e/large_mesh.mjs, one run at
  // 23d1aa5); anything else is built anew. After edge flips (`change`), the hierarchy shown is
  // refitted in place to the changed faces alone, once nothing can run short.
  std::optional<ddg::TriangleBvh> bvh;
  if (!change) {
    if (lab.bvh && lab.mesh && lab.mesh->positions() == mesh.positions()) bvh = *lab.bvh;
    if (!bvh || !bvh->refit(mesh)) bvh.emplace(mesh);
  }
  double bvhMs = emscripten_get_now() - bvhStart;
  double editMs = -1.0;  // after edge flips, the changed vertices' recompute
  try {
    // The performance line: what one full recompute of all six schemes costs on this mesh, here,
    // into the arrays of the last mesh. Where they must grow, the first call writes fresh memory
    // (on a million faces most of its time: pages the browser hands over on first touch), so the
    // second call is the one timed.
    // After edge flips only the changed faces' vertices are recomputed (the same bits as a full
    // recompute, tested), timed for the performance line, which keeps the full recompute's figure
    // (of a mesh as large) beside it. With the rest of a flip local too, a flip on a million faces
    // in Chromium took 0.08-0.18 s against 0.22-0.25, the first 0.18 s against 1.44
    // (tests/e2e/large_mesh.mjs, one run each).
    const bool grows = lab.normals[0].normal.capacity() < mesh.nVertices();
    if (change) {
      const double t0 = emscripten_get_now();
      ddg::recomputeNormalsAt(mesh, change->vertices, lab.normals);
      editMs = emscripten_get_now() - t0;
      lab.renderer.setTriangles(*lab.mesh, mesh, *change);
    } else {
      recomputeNormals(mesh);
      if (grows) recomputeNormals(mesh);
      lab.renderer.setMesh(mesh, origin);
    }
  } catch (...) {
    // Into arrays that held them: no memory to find.
    if (lab.mesh && change) ddg::recomputeNormalsAt(*lab.mesh, change->vertices, lab.normals);
    else if (lab.mesh) recomputeNormals(*lab.mesh);
    throw;
  }
  // From here on nothing allocates: the new mesh replaces the old whole.
  if (change) {
    const double refitStart = emscripten_get_now();
    lab.bvh->refitFaces(mesh, change->faces);
    bvhMs = emscripten_get_now() - refitStart;
  } else {
    lab.bvh = std::move(bvh);
  }
  lab.totals = totals;
  lab.meanEdge = totals.halfedgeLength / std::max<Index>(mesh.nHalfedges(), 1);
  lab.origin = origin;
  lab.bvhMs = bvhMs;
  lab.exact = std::move(exact);
  if (!lab.exact && lab.heatB == kExact) lab.heatB = int(ddg::Scheme::AngleWeighted);
  if (!keepView) lab.camera.reset(std::max(float(0.5 * glm::length(hi - lo)), 1e-6f));
  lab.scene = -1;
  lab.mesh = std::move(mesh);
  lab.meshId = std::move(id);
  lab.awaited.reset();  // another mesh shown: a link's file opened from disk is no longer waited for
  ++lab.meshesShown;
  lab.moveMs = lab.localUpdateMs = -1.0;  // the performance line times this mesh's moves, not the last one's
  lab.editMs = editMs, lab.editVertices = change ? Index(change->vertices.size()) : 0;  // and its edit, if it is one
  lab.hoverVertex = lab.dragVertex = -1;
  lab.dragging = false;
  lab.undo.clear();
  if (!keepView) lab.flipReport.clear(), lab.movedMax = lab.movedMean = {};
  lab.renderer.setOverlay({}, {});
  // After edge flips the changed vertices' attributes and glyphs are rewritten in place: a whole
  // upload of a million vertices' waited 1.2-1.3 s for the frame being drawn under headless
  // Chromium's software GL; in place, a flip took 0.08-0.14 s and the next frame's statistics 13-19 ms
  // (scratch timers, frames drawn between flips, the 1M-face torus).
  if (change) updateAttributesOf(change->vertices), updateGlyphsOf(change->vertices), lab.statisticsDirty = true;
  else lab.attributesDirty = lab.glyphsDirty = true;
  lab.fitHeatRange = true;
  lab.setupMs = emscripten_get_now() - setupStart;
}

// The homework's exercises as small scenes: a mesh, one paragraph, the formula it demonstrates.
struct Scene {
  const char* id;
  const char* title;
  const char* text;
  ddg::PolygonSoup (*build)();
};
const Scene kScenes[] = {
    {"polygon", "Exercise 2.1: signed areas from any point q",
     "The triangles (q, p_i, p_i+1) are counted with sign: positive (blue) where they turn like the polygon, negative "
     "(vermillion) where they turn back. Move q anywhere, even outside: their sum stays the polygon's area, "
     "A = 1/2 sum ((p_i - q) x (p_i+1 - q)) . N.",
     [] {
       ddg::PolygonSoup s;
       s.positions = {Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(2, 1, 0), Vec3(1, 1, 0), Vec3(1, 2, 0), Vec3(0, 2, 0)};
       s.addFace({0, 1, 2, 3, 4, 5});
       return s;
     }},
    {"patch", "Exercise 2.2: the vector area depends only on the boundary",
     "A dome spanning a fixed circle. Drag its interior vertices (D): the area changes, the vector area "
     "1/2 sum over faces of A_f N_f does not - it is 1/2 the integral of the boundary loop, x cross dx.",
     [] { return ddg::diskPatch(16, 5, [](double r) { return 0.8 * std::sqrt(1 - r * r); }); }},
    {"band", "Exercise 2.2: a circular band has zero vector area",
     "A cylinder without caps: its two boundary circles run opposite ways, so the vector area is zero however the band "
     "is shaped. Drag vertices and watch it stay (near) zero.",
     [] { return ddg::makeShape("cylinder", {8, ddg::Tessellation::Regular, 1}).soup; }},
    {"triangle", "Exercise 2.3: the area gradient of a triangle",
     "Drag a corner: the gradient of the area with respect to it is 1/2 u-perp, the opposite edge turned a quarter "
     "toward the corner, half its length (the orange arrow). Moving the corner along the edge changes nothing.",
     [] {
       ddg::PolygonSoup s;
       s.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.3, 0.8, 0)};
       s.addFace({0, 1, 2});
       return s;
     }},
    {"one-ring", "Exercise 2.4: the cotan formula on a one-ring",
     "Drag the centre: each face adds its 1/2 u-perp, and together they make 1/2 sum (cot a_j + cot b_j)(p - p_j). "
     "The weights cot a_j + cot b_j are written on the edges; the two gradients in the panel agree.",
     [] { return ddg::oneRing(6, 0.4); }},
};

bool polygonScene() { return lab.scene >= 0 && std::string(kScenes[lab.scene].id) == "polygon"; }
// Exercise 2.1's point q, in the polygon's plane.
Vec3 sceneQPoint() { return Vec3(lab.sceneQ.x, lab.sceneQ.y, 0.0); }
// Exercise 2.1's two numbers: the signed areas of the triangles (q, p_i, p_i+1) summed, and the area.
struct SignedAreas {
  double sum, area;
};
SignedAreas exerciseSignedAreas() {
  const std::vector<Vec3> polygon = ddg::facePolygon(*lab.mesh, 0);
  return {ddg::signedArea(polygon, sceneQPoint(), Vec3(0, 0, 1)), glm::length(ddg::vectorArea(polygon))};
}

void reportRetriangulation(const std::array<ddg::VertexNormals, ddg::kSchemeCount>& before, const std::string& what,
                           const std::vector<Index>* changed = nullptr);

// The id of a procedural mesh (the form loadProcedural reads), for the mesh shown and for Generate.
std::string proceduralId(std::string_view shape, int resolution, ddg::Tessellation t, std::uint64_t seed, bool quads) {
  return std::string(shape) + ":" + std::to_string(resolution) + ":" + std::string(ddg::tessellationId(t)) + ":" + std::to_string(seed) + (quads ? ":quads" : "");
}

// Procedural ids: SHAPE:RESOLUTION:TESSELLATION:SEED[:quads], e.g. cube:2:random-flips:1 (the CLI's
// generate options). The exact normals come along, for the heatmap.
bool loadProcedural(const std::string& id) {
  const auto p = split(id, ':');
  if (p.size() == 2 && p[0] == "scene") {
    for (int k = 0; k < int(std::size(kScenes)); ++k)
      if (p[1] == kScenes[k].id) {
        setMesh(ddg::SurfaceMesh{kScenes[k].build()}, id, std::nullopt);
        lab.scene = k;
        return true;
      }
    return false;
  }
  if (p.empty() || ddg::tessellationsOf(p[0]).empty()) return false;
  ddg::ShapeOptions options;
  options.resolution = p.size() > 1 ? clampedInt(p[1], INT_MIN, INT_MAX) : 0;
  if (p.size() > 2) options.tessellation = ddg::tessellationFromId(p[2]);
  options.seed = p.size() > 3 ? std::uint64_t(clampedInt(p[3], 0, INT_MAX)) : 1;
  options.quads = p.size() > 4 && p[4] == "quads";
  try {
    ddg::ShapeMesh shape = ddg::makeShape(p[0], options);
    ddg::SurfaceMesh m{shape.soup};
    // The same vertices under another tessellation: keep the view, and say how far each scheme moved.
    const bool sameVertices = lab.mesh && lab.mesh->positions() == m.positions();
    const auto before = sameVertices ? lab.normals : std::array<ddg::VertexNormals, ddg::kSchemeCount>{};
    const ddg::Tessellation t = options.tessellation.value_or(ddg::tessellationsOf(p[0]).front());
    const int resolution = options.resolution > 0 ? options.resolution : ddg::defaultResolution(p[0]);
    setMesh(std::move(m), proceduralId(p[0], resolution, t, options.seed, options.quads), std::move(shape.exact), sameVertices);
    // The panel's shape controls show this shape (a link or the console may have chosen it), so that
    // Generate starts from it.
    const auto kinds = std::find(std::begin(ddg::kShapeIds), std::end(ddg::kShapeIds), p[0]);
    const auto tessellations = ddg::tessellationsOf(p[0]);
    lab.shapeKind = int(kinds == std::end(ddg::kShapeIds) ? 0 : kinds - std::begin(ddg::kShapeIds));
    lab.tessellation = int(std::find(tessellations.begin(), tessellations.end(), t) - tessellations.begin());
    lab.resolution = resolution, lab.seed = int(std::min<std::uint64_t>(options.seed, 1u << 30)), lab.quads = options.quads;
    if (sameVertices && !unlessOutOfMemory("to report how far the normals moved", [&] { reportRetriangulation(before, "tessellation now " + std::string(ddg::tessellationId(t))); }))
      lab.flipReport.clear();
    return true;
  } catch (const std::bad_alloc&) {
    lab.error = "not enough memory to make " + id;
    return false;
  } catch (const std::exception& e) {
    lab.error = e.what();
    return false;
  }
}

// The procedural id the panel's shape controls make (what Generate loads).
// The panel's shape and its tessellation.
std::pair<std::string_view, ddg::Tessellation> panelShape() {
  const std::string_view kind = ddg::kShapeIds[std::size_t(lab.shapeKind)];
  const auto tessellations = ddg::tessellationsOf(kind);
  return {kind, tessellations[std::size_t(std::clamp(lab.tessellation, 0, int(tessellations.size()) - 1))]};
}
std::string panelShapeId() {
  const auto [kind, t] = panelShape();
  return proceduralId(kind, lab.resolution, t, std::uint64_t(std::max(0, lab.seed)), lab.quads);
}

// The convergence study of the panel's shape and tessellation (as `normals-lab study` runs it:
// triangles, five levels, the resolution doubling from half the shape's default), kept for the panel.
bool runStudy() {
  const auto [kind, t] = panelShape();
  return lab.studyJustRun = unlessOutOfMemory("for the convergence study", [&, kind = kind, t = t] {
    lab.study = ddg::convergenceStudy(kind, t, 5, std::uint64_t(std::max(0, lab.seed)));
  });
}

const ddg::VertexNormals& heatNormals(int which) { return which == kExact ? *lab.exact : lab.normals[std::size_t(which)]; }

// The heatmap's statistics and histogram over the whole mesh; returns the angles they came from.
ddg::VertexAngles updateStatistics() {
  ddg::VertexAngles angles = ddg::anglesBetween(heatNormals(lab.heatA), heatNormals(lab.heatB));
  lab.stats = ddg::angleStatistics(angles);
  if (lab.fitHeatRange) lab.heatMax = float(std::max(lab.stats.p95, 1e-3)), lab.fitHeatRange = false;  // a new mesh or pair
  const auto counts = ddg::angleHistogram(angles, 32, 0.0, lab.heatMax);
  lab.histogram.assign(counts.begin(), counts.end());
  lab.statisticsDirty = false;
  return angles;
}

void updateAttributes() {
  const auto& selected = lab.normals[std::size_t(lab.scheme)];
  const ddg::VertexAngles angles = updateStatistics();
  std::vector<float> values(angles.degrees.begin(), angles.degrees.end());
  lab.renderer.setVertexAttributes(selected.normal, values, lab.heatmap ? angles.defined : selected.defined);
  lab.attributesDirty = false;
}

// The attributes of vertices whose normals changed, rewritten in place (allocating nothing: a drag
// calls it after its vertex has moved, edge flips once the new mesh is shown).
void updateAttributesOf(const std::vector<Index>& vertices) {
  if (lab.attributesDirty) return;  // uploaded in full before the next draw anyway
  const auto& selected = lab.normals[std::size_t(lab.scheme)];
  for (Index u : vertices) {
    const auto a = heatNormals(lab.heatA).at(u), b = heatNormals(lab.heatB).at(u);
    const float value = a && b ? float(ddg::angleBetween(*a, *b) * 180.0 / M_PI) : 0.0f;
    lab.renderer.updateVertexAttributes(u, selected.normal[u], value, lab.heatmap ? std::uint8_t(a && b) : selected.defined[u]);
  }
}

// Glyphs sit in fixed slots, one per (shown scheme, every glyphStride-th vertex), so that a drag
// rewrites only the moved vertices' slots; an undefined normal's glyph has direction zero (a segment
// of length zero). Each scheme's slots are one run, drawn in its colour; the length is the
// renderer's uniform, so its slider rewrites no glyph.
bool glyphShown(std::size_t s) { return lab.allGlyphs || int(s) == lab.scheme; }
std::size_t glyphSlotsPerScheme() { return (lab.mesh->nVertices() + Index(lab.glyphStride) - 1) / Index(lab.glyphStride); }
void glyphOf(std::size_t s, Index v, float (&out)[kGlyphFloats]) {
  const auto& n = lab.normals[s];
  const glm::vec3 p(lab.mesh->position(v) - lab.origin);
  const glm::vec3 d = n.defined[v] ? glm::vec3(n.normal[v]) : glm::vec3(0.0f);
  const float ends[kGlyphFloats] = {p.x, p.y, p.z, d.x, d.y, d.z, p.x, p.y, p.z, d.x, d.y, d.z};
  std::copy(std::begin(ends), std::end(ends), out);
}

void updateGlyphs() {
  const double t0 = emscripten_get_now();
  static std::vector<float> data;  // reused: a large mesh's glyphs are tens of megabytes
  data.clear();
  float glyph[kGlyphFloats];
  std::vector<glm::vec3> colors;
  for (std::size_t s = 0; s < ddg::kSchemeCount; ++s) {
    if (!glyphShown(s)) continue;
    colors.push_back(kSchemeColors[s]);
    for (Index v = 0; v < lab.mesh->nVertices(); v += Index(lab.glyphStride)) {
      glyphOf(s, v, glyph);
      data.insert(data.end(), std::begin(glyph), std::end(glyph));
    }
  }
  lab.renderer.setGlyphs(data, colors);
  ++lab.glyphBuilds;
  lab.glyphsDirty = false;
  lab.glyphMs = emscripten_get_now() - t0;
}

// The glyphs of vertices whose normals changed, rewritten in their slots (allocating nothing: a
// drag calls it after its vertex has moved).
void updateGlyphsOf(const std::vector<Index>& vertices) {
  if (!lab.glyphs || lab.glyphsDirty) return;  // rebuilt in full before the next draw anyway
  const std::size_t perScheme = glyphSlotsPerScheme();
  float glyph[kGlyphFloats];
  for (Index v : vertices) {
    if (v % Index(lab.glyphStride)) continue;
    for (std::size_t s = 0, run = 0; s < ddg::kSchemeCount; ++s)
      if (glyphShown(s)) glyphOf(s, v, glyph), lab.renderer.updateGlyph(run++ * perScheme + v / Index(lab.glyphStride), glyph);
  }
}

// The view ray through a pixel, in the mesh's coordinates.
struct Ray {
  Vec3 origin, direction;
};
Ray rayThrough(double mx, double my) {
  const Viewport vp = viewport();
  const glm::mat4 inv = glm::inverse(viewProjection());
  const float x = float(2.0 * (mx - vp.x0) / vp.width - 1.0), y = float(1.0 - 2.0 * my / vp.height);
  const glm::vec4 a = inv * glm::vec4(x, y, -1, 1), b = inv * glm::vec4(x, y, 1, 1);
  const Vec3 o = Vec3(glm::vec3(a) / a.w) + lab.origin;
  return {o, glm::normalize(Vec3(glm::vec3(b) / b.w) + lab.origin - o)};
}

// The first triangle (of the drawing fans) the ray hits: its distance and nearest corner. The CPU
// casts the ray (through the mesh's hierarchy) because WebGL cannot read depth back.
struct Hit {
  double t = INFINITY;
  int vertex = -1, face = -1;
};
Hit castRay(const Ray& ray) {
  Hit hit;
  if (!lab.mesh) return hit;
  const ddg::RayHit r = lab.bvh->cast(*lab.mesh, ray.origin, ray.direction);
  if (r.face == ddg::kNone) return hit;
  hit.t = r.t, hit.face = int(r.face);
  const Vec3 at = ray.origin + r.t * ray.direction;
  double nearest = INFINITY;
  for (Index c : r.triangle)
    if (const double dist = glm::length(lab.mesh->position(c) - at); dist < nearest) nearest = dist, hit.vertex = int(c);
  return hit;
}

// The vertex under the mouse: the nearest corner of the first triangle the view ray hits.
int pick(double mx, double my) { return castRay(rayThrough(mx, my)).vertex; }

// Canvas pixel of vertex v, or nothing when it is behind the camera, off the canvas or hidden.
// Canvas pixel of point x (mesh coordinates), or nothing when it is behind the camera.
std::optional<glm::vec2> project(const Vec3& x) {
  const glm::vec4 clip = viewProjection() * glm::vec4(glm::vec3(x - lab.origin), 1.0f);
  if (clip.w <= 0.0f) return std::nullopt;
  const Viewport vp = viewport();
  return glm::vec2(vp.x0 + (clip.x / clip.w + 1.0f) * 0.5f * vp.width, (1.0f - clip.y / clip.w) * 0.5f * vp.height);
}

std::optional<glm::vec2> screenPosition(Index v) {
  const auto px = project(lab.mesh->position(v));
  const Viewport vp = viewport();
  if (!px || px->x < vp.x0 || px->x > vp.x0 + vp.width || px->y < 0.0f || px->y > vp.height) return std::nullopt;
  const Ray ray = rayThrough(px->x, px->y);
  const double distance = glm::length(lab.mesh->position(v) - ray.origin);
  if (castRay(ray).t < distance - 1e-3 * lab.camera.sceneRadius) return std::nullopt;  // something is in front
  return px;
}

// Moves vertex v to p: the totals by their local change, the normals of the vertices it touches,
// and their drawing, all in place (nothing else on the mesh changes). What allocates runs before the
// vertex moves: out of memory, it stays where it was, and nothing changes.
bool moveVertex(Index v, const Vec3& p) {
  const double moveStart = emscripten_get_now();
  auto& m = *lab.mesh;
  // The totals change by the faces around v alone.
  ddg::MeshTotals totals = lab.totals;
  auto addFacesAround = [&](double sign) {
    for (const Index* c = m.cornersBegin(v); c != m.cornersEnd(v); ++c) totals.add(m, m.face(*c), sign);
  };
  std::vector<Index> affected;
  try {
    affected = ddg::verticesSharingAFace(m, v);
    addFacesAround(-1.0);
    m.setPosition(v, p);
    addFacesAround(1.0);
    lab.totals = totals;
  } catch (const ddg::MeshError& e) {
    lab.error = e.what();
    return false;
  } catch (const std::bad_alloc&) {
    lab.error = "not enough memory to move the vertex";
    return false;
  }
  lab.renderer.updateVertex(v, glm::vec3(p - lab.origin));
  lab.bvh->refitAround(m, v);
  const double t0 = emscripten_get_now();
  ddg::recomputeNormalsAt(m, affected, lab.normals);
  lab.localUpdateMs = emscripten_get_now() - t0;
  updateAttributesOf(affected);
  updateGlyphsOf(affected);
  // The statistics cover the whole mesh: every move on meshes up to kLiveStatistics vertices (a few
  // milliseconds), once the drag ends on larger ones (and on a later frame when memory runs short).
  constexpr Index kLiveStatistics = 200000;
  if (m.nVertices() <= kLiveStatistics && !unlessOutOfMemory("for the statistics", [] { updateStatistics(); })) lab.statisticsDirty = true;
  lab.moveMs = emscripten_get_now() - moveStart;
  return true;
}

// A move as the mesh id (and so the link) records it: move:V:X:Y:Z, V numbered from 1, the
// coordinates to 17 digits, so that replaying it gives the same bits (exponents without their '+',
// which separates edits).
std::string moveEdit(Index v, const Vec3& p) {
  char text[96];
  std::snprintf(text, sizeof text, "move:%u:%.17g:%.17g:%.17g", unsigned(v + 1), p.x, p.y, p.z);
  std::string edit = text;
  edit.erase(std::remove(edit.begin(), edit.end(), '+'), edit.end());
  return edit;
}

// The last entry of the undo list has moved to where its vertex is now: the mesh id records it (a
// drag's end, a scripted move), or the entry goes where the vertex did not move.
void recordLastMove() {
  if (lab.undo.empty()) return;
  const auto [v, was] = lab.undo.back();
  if (lab.mesh->position(v) == was) return lab.undo.pop_back();
  unlessOutOfMemory("to put the move in the link", [&, v = v] { lab.meshId += "+" + moveEdit(v, lab.mesh->position(v)); });
}

// Moves the last entry of the undo list back; false (the entry kept) when it could not. The mesh id
// forgets the move.
bool undoLastMove() {
  if (lab.undo.empty()) return false;
  const auto [v, p] = lab.undo.back();
  if (!moveVertex(v, p)) return false;
  lab.undo.pop_back();
  const std::string recorded = "+move:" + std::to_string(v + 1) + ":";
  if (const std::size_t last = lab.meshId.rfind('+'); last != std::string::npos && lab.meshId.compare(last, recorded.size(), recorded) == 0)
    lab.meshId.erase(last);
  lab.statisticsDirty = true;  // over the whole mesh
  return true;
}

// Moves vertex v to p as one step of a drag, undoable and recorded in the mesh id: false (said in
// the panel) when it could not.
bool moveVertexRecorded(Index v, const Vec3& p) {
  if (!unlessOutOfMemory("to move the vertex", [&] { lab.undo.emplace_back(v, lab.mesh->position(v)); })) return false;
  if (!moveVertex(v, p)) {
    lab.undo.pop_back();
    return false;
  }
  recordLastMove();
  lab.statisticsDirty = true;  // over the whole mesh, as when a drag ends
  return true;
}

void sceneOverlay(std::vector<glm::vec3>& points, std::vector<glm::vec3>& colors);

// The gradients at the dragged vertex, by their formulas and by finite differences, and the arrows
// that show them: the total area gradient and each face's own ½u⊥ (orange), the volume gradient
// ⅓ Σ A N (blue) beside the area-weighted normal (green).
void updateDragDemo() {
  if (lab.dragVertex < 0) {
    std::vector<glm::vec3> points, colors;
    sceneOverlay(points, colors);
    lab.renderer.setOverlay(points, colors);
    return;
  }
  const auto& m = *lab.mesh;
  const Index v = Index(lab.dragVertex);
  lab.areaGradient = m.isTriangleMesh() ? ddg::areaGradientCotan(m, v) : ddg::areaGradient(m, v);
  lab.areaGradientFD = ddg::areaGradientFiniteDifference(m, v, 1e-6 * lab.meanEdge);
  lab.volumeGradient = ddg::volumeGradient(m, v);
  lab.volumeGradientFD = ddg::volumeGradientFiniteDifference(m, v, 1e-6 * lab.meanEdge);
  std::vector<glm::vec3> points, colors;
  const glm::vec3 p(m.position(v) - lab.origin);
  // One scale for the total and the faces' parts (largest arrow 2 mean edges), so they add up on screen.
  double longest = glm::length(lab.areaGradient);
  for (const Index* c = m.cornersBegin(v); c != m.cornersEnd(v); ++c) longest = std::max(longest, glm::length(ddg::cornerAreaGradient(m, *c)));
  const double scale = 2.0 * lab.meanEdge / std::max(longest, 1e-300);
  auto arrow = [&](const glm::vec3& from, const Vec3& vector, double s, const glm::vec3& colour) {
    points.push_back(from);
    points.push_back(from + glm::vec3(s * vector));
    colors.push_back(colour);
  };
  const glm::vec3 orange(0.835f, 0.369f, 0.0f), blue(0.0f, 0.447f, 0.698f), green(0.0f, 0.620f, 0.451f);
  arrow(p, lab.areaGradient, scale, orange);
  for (const Index* c = m.cornersBegin(v); c != m.cornersEnd(v); ++c) {
    Vec3 centroid(0.0);
    const Index f = m.face(*c);
    for (Index h = m.faceStart()[f]; h < m.faceStart()[f + 1]; ++h) centroid += m.position(m.tailVertex(h));
    centroid /= double(m.faceDegree(f));
    arrow(glm::vec3(centroid - lab.origin), ddg::cornerAreaGradient(m, *c), scale, orange);
  }
  arrow(p, lab.volumeGradient, 2.0 * lab.meanEdge / std::max(glm::length(lab.volumeGradient), 1e-300), blue);
  if (const auto n = lab.normals[std::size_t(ddg::Scheme::AreaWeighted)].at(v)) arrow(p, *n, 1.5 * lab.meanEdge, green);
  sceneOverlay(points, colors);
  lab.renderer.setOverlay(points, colors);
}

// What the current exercise scene draws: Exercise 2.1's signed triangles from q; the vector area
// arrow of Exercise 2.2 (from the centroid, scaled to the mesh); the cotan weights of Exercise 2.4.
void sceneOverlay(std::vector<glm::vec3>& points, std::vector<glm::vec3>& colors) {
  if (lab.scene < 0) return;
  const auto& m = *lab.mesh;
  const std::string id = kScenes[lab.scene].id;
  if (id == "polygon") {
    const std::vector<Vec3> polygon = ddg::facePolygon(m, 0);
    const Vec3 q = sceneQPoint();
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      const Vec3 &a = polygon[i], &b = polygon[(i + 1) % polygon.size()];
      const bool positive = glm::cross(a - q, b - q).z >= 0.0;
      const glm::vec3 colour = positive ? glm::vec3(0.0f, 0.447f, 0.698f) : glm::vec3(0.835f, 0.369f, 0.0f);
      for (const auto& [from, to] : {std::pair{q, a}, std::pair{a, b}, std::pair{b, q}}) {
        points.push_back(glm::vec3(from - lab.origin) + glm::vec3(0, 0, 0.01f));
        points.push_back(glm::vec3(to - lab.origin) + glm::vec3(0, 0, 0.01f));
        colors.push_back(colour);
      }
    }
  }
  if (id == "patch" || id == "band") {
    Vec3 centroid(0.0);
    for (const Vec3& x : m.positions()) centroid += x;
    centroid /= double(m.nVertices());
    const glm::vec3 from(centroid - lab.origin);
    points.push_back(from);
    points.push_back(from + glm::vec3(lab.totals.vectorArea / std::max(std::sqrt(lab.totals.area), 1e-300)));
    colors.push_back(glm::vec3(0.8f, 0.475f, 0.655f));
  }
}

// Exercise 2.4's cotan weights, written at the midpoints of the dragged vertex's edges.
void cotanLabels() {
  if (lab.scene < 0 || std::string(kScenes[lab.scene].id) != "one-ring" || lab.dragVertex < 0) return;
  const auto& m = *lab.mesh;
  const Index v = Index(lab.dragVertex);
  ImDrawList* dl = ImGui::GetForegroundDrawList();
  for (const Index* c = m.cornersBegin(v); c != m.cornersEnd(v); ++c) {
    const Index h = *c;
    const double weight = ddg::cotanOpposite(m, h) + (m.isBoundary(h) ? 0.0 : ddg::cotanOpposite(m, m.twin(h)));
    const auto at = project(0.5 * (m.position(v) + m.position(m.tipVertex(h))));
    if (!at) continue;
    char text[32];
    std::snprintf(text, sizeof text, "%.3f", weight);
    dl->AddText(ImVec2(at->x, at->y), IM_COL32(20, 20, 30, 255), text);
  }
}

// The normals shown at `vertices` only, in their order.
std::array<ddg::VertexNormals, ddg::kSchemeCount> normalsShownAt(const std::vector<Index>& vertices) {
  std::array<ddg::VertexNormals, ddg::kSchemeCount> out;
  for (std::size_t s = 0; s < ddg::kSchemeCount; ++s)
    for (Index v : vertices) out[s].normal.push_back(lab.normals[s].normal[v]), out[s].defined.push_back(lab.normals[s].defined[v]);
  return out;
}

// How far each scheme's normals moved from `before` to the current mesh (same vertices, other
// triangles): the tessellation lab's report, for the panel and for state(). Where `changed` lists the
// only vertices whose normals can have moved, `before` holds theirs alone (normalsShownAt), and every
// other vertex counts as not moved (the same bits: an angle of exactly 0).
void reportRetriangulation(const std::array<ddg::VertexNormals, ddg::kSchemeCount>& before, const std::string& what,
                           const std::vector<Index>* changed) {
  char line[160];
  lab.flipReport = what + ", no vertex moved; each scheme's normals moved by:\n";
  const auto after = changed ? normalsShownAt(*changed) : std::array<ddg::VertexNormals, ddg::kSchemeCount>{};
  for (std::size_t s = 0; s < ddg::kSchemeCount; ++s) {
    auto st = ddg::angleStatistics(ddg::anglesBetween(before[s], changed ? after[s] : lab.normals[s]));
    if (changed) {  // the mean over every vertex defined in both: the changed ones' and the others' (defined alike)
      const std::size_t definedAfter = lab.normals[s].normal.size() - lab.normals[s].countUndefined();
      const std::size_t compared = definedAfter - (after[s].normal.size() - after[s].countUndefined()) + st.count;
      st.mean = compared ? st.mean * double(st.count) / double(compared) : 0.0;
    }
    lab.movedMax[s] = st.max, lab.movedMean[s] = st.mean;
    std::snprintf(line, sizeof line, "%-17s mean %8.4f°  max %8.4f°\n", std::string(ddg::schemeName(ddg::kSchemes[s])).c_str(), st.mean, st.max);
    lab.flipReport += line;
  }
}

// The tessellation lab: flip edges (at random, seeded; or the one clicked) without moving a vertex.
// Each edit is appended to the mesh's id, which the link holds, so that a link replays it (edits):
// +flips:SEED:COUNT, +flip:A-B (the edge of vertices A and B, numbered from 1),
// +region:FACE:RINGS:delaunay|random:SEED (FACE numbered from 1); and the drag's +move:V:X:Y:Z.
// An edit of the triangles: the new soup, the panel's words for it, the edit as the id records it.
struct TriangleEdit {
  ddg::PolygonSoup soup;
  std::string what, edit;
};

// Shows `mesh`, whose triangles the edits have changed (id `id`), keeping the view, and reports how
// far each scheme's normals moved.
void showRetriangulated(ddg::SurfaceMesh mesh, std::string id, const std::string& what) {
  // After edge flips only the changed faces' vertices: their normals recomputed, and compared.
  const auto change = ddg::changedTriangles(*lab.mesh, mesh);
  const auto before = change ? normalsShownAt(change->vertices) : lab.normals;
  auto exact = lab.exact;
  const std::vector<Index>* only = change ? &change->vertices : nullptr;
  setMesh(std::move(mesh), std::move(id), std::move(exact), true, change ? &*change : nullptr);
  if (!unlessOutOfMemory("to report how far the normals moved", [&] { reportRetriangulation(before, what, only); })) lab.flipReport.clear();
}

// The edited triangles' mesh is built from the shown one's pairing where few faces changed.
void retriangulate(TriangleEdit e) { showRetriangulated(ddg::SurfaceMesh(std::move(e.soup), *lab.mesh), lab.meshId + "+" + e.edit, e.what); }

// `count` random edges of `mesh` flipped (seeded), `flipped` of them flippable; none on a mesh not of
// triangles (said in the panel).
std::optional<TriangleEdit> randomFlipsOf(const ddg::SurfaceMesh& mesh, std::uint64_t seed, std::size_t count, std::size_t& flipped) {
  if (!mesh.isTriangleMesh()) {
    lab.error = "edge flips need a triangle mesh";
    return std::nullopt;
  }
  ddg::PolygonSoup soup = mesh.soup();
  flipped = ddg::flipRandomEdges(soup, seed, count, &mesh);
  return TriangleEdit{std::move(soup), counted(flipped, "edge") + " flipped", "flips:" + std::to_string(seed) + ":" + std::to_string(count)};
}

// The edge of vertices a and b (0-based) of `mesh` flipped; none where it cannot flip (said in the panel).
std::optional<TriangleEdit> edgeFlipOf(const ddg::SurfaceMesh& mesh, Index a, Index b) {
  ddg::PolygonSoup soup = mesh.soup();
  const std::string edge = std::to_string(a + 1) + "-" + std::to_string(b + 1);
  if (a >= mesh.nVertices() || b >= mesh.nVertices() || !ddg::flipEdge(soup, a, b, &mesh)) {
    lab.error = "edge " + edge + " cannot flip: it is on the boundary or beside a polygon, or the other diagonal is an edge already";
    return std::nullopt;
  }
  lab.error.clear();
  return TriangleEdit{std::move(soup), "edge " + edge + " flipped", "flip:" + edge};
}

// The faces of `mesh` within `rings` rings of `face` retriangulated, no vertex moving (random flips
// drawn from `seed`); what was done into `report`.
TriangleEdit regionRetriangulationOf(const ddg::SurfaceMesh& mesh, Index face, int rings, ddg::RegionTriangulation how, std::uint64_t seed, ddg::RegionReport& report) {
  const std::vector<Index> region = ddg::faceRegion(mesh, face, rings);
  ddg::PolygonSoup soup = mesh.soup();
  report = ddg::retriangulateRegion(soup, region, how, seed, &mesh);
  lab.error.clear();
  const bool delaunay = how == ddg::RegionTriangulation::Delaunay;
  return TriangleEdit{std::move(soup),
                      std::to_string(region.size()) + " faces around face " + std::to_string(face + 1) + " retriangulated (" + (delaunay ? "Delaunay" : "random") +
                          "): " + counted(report.polygonsSplit, "polygon") + " split, " + counted(report.flips, "edge") + " flipped",
                      "region:" + std::to_string(face + 1) + ":" + std::to_string(rings) + ":" + (delaunay ? "delaunay" : "random") + ":" + std::to_string(seed)};
}

int flipEdges(std::uint64_t seed, std::size_t count) {
  std::size_t flipped = 0;
  if (lab.mesh && count == 0) lab.error = "no edge to flip: the count is 0";  // before the soup's copy and the shuffle of every edge
  else if (lab.mesh)
    unlessOutOfMemory("to flip the edges", [&] {
      auto e = randomFlipsOf(*lab.mesh, seed, count, flipped);
      if (e && flipped > 0) retriangulate(std::move(*e));
      // The mesh as it was: no edit for the link to carry.
      else if (e) lab.error = "no edge could flip: every interior edge's other diagonal is an edge already, or there is no interior edge";
    });
  return int(flipped);
}

// Flips the edge of vertices a and b (0-based); false, said in the panel, where it cannot flip.
bool flipEdgeBetween(Index a, Index b) {
  auto e = edgeFlipOf(*lab.mesh, a, b);
  if (e) retriangulate(std::move(*e));
  return e.has_value();
}

// The edge tool: flips the polygon edge nearest to where the mouse ray meets the surface.
void flipEdgeAt(double mx, double my) {
  const Ray ray = rayThrough(mx, my);
  const Hit hit = castRay(ray);
  if (hit.face < 0) return;
  const auto& m = *lab.mesh;
  const Vec3 at = ray.origin + hit.t * ray.direction;
  double best = INFINITY;
  Index a = 0, b = 0;
  const Index f = Index(hit.face);
  for (Index h = m.faceStart()[f]; h < m.faceStart()[f + 1]; ++h) {
    const Vec3 p = m.position(m.tailVertex(h)), q = m.position(m.tipVertex(h));
    const double t = std::clamp(glm::dot(at - p, q - p) / std::max(glm::dot(q - p, q - p), 1e-300), 0.0, 1.0);
    if (const double d = glm::length(at - (p + t * (q - p))); d < best) best = d, a = m.tailVertex(h), b = m.tipVertex(h);
  }
  flipEdgeBetween(a, b);
}

// The region tool: retriangulates the faces within `rings` rings of `face`, no vertex moving (random
// flips drawn from `seed`).
ddg::RegionReport retriangulateRegionAround(Index face, int rings, ddg::RegionTriangulation how, std::uint64_t seed) {
  ddg::RegionReport report;
  retriangulate(regionRetriangulationOf(*lab.mesh, face, rings, how, seed, report));
  return report;
}

void retriangulateRegionAt(double mx, double my) {
  const Hit hit = castRay(rayThrough(mx, my));
  if (hit.face < 0) return;
  retriangulateRegionAround(Index(hit.face), lab.regionRings, lab.regionMode == 0 ? ddg::RegionTriangulation::Delaunay : ddg::RegionTriangulation::Random,
                            std::uint64_t(lab.flipSeed++));
}

// Replays a link's edits (the parts of a mesh id after its first '+', see retriangulate) on the mesh
// shown; stops at the first that does not apply, saying so in the panel. False then. A run of
// edits of the triangles is made on a mesh of its own and shown once, at its end: showing a mesh
// (its picking hierarchy, normals, GPU buffers) was most of an edit's time on large meshes (1.5 s
// of each flip edit on the 1M-face torus in Chromium).
bool replayEdits(const std::vector<std::string>& edits) {
  std::optional<ddg::SurfaceMesh> edited;  // the run's triangles so far, not shown yet
  std::string editedId, what;
  int run = 0;
  auto show = [&] {  // false out of memory: the mesh shown stays as it was before the run
    const bool shown = !edited || unlessOutOfMemory("to show the link's edits", [&] {
      showRetriangulated(std::move(*edited), editedId, run == 1 ? what : std::to_string(run) + " edits of the link replayed");
    });
    edited.reset(), run = 0;
    return shown;
  };
  for (const std::string& edit : edits) {
    const auto p = split(edit, ':');
    auto number = [&](const std::string& text) { return std::strtoull(text.c_str(), nullptr, 10); };
    const ddg::SurfaceMesh& mesh = edited ? *edited : *lab.mesh;
    bool applied = false;
    if (p.size() == 5 && p[0] == "move" && number(p[1]) >= 1 && number(p[1]) <= mesh.nVertices()) {
      if (!show()) return false;
      const std::string before = lab.meshId;
      moveVertexRecorded(Index(number(p[1]) - 1), Vec3(std::strtod(p[2].c_str(), nullptr), std::strtod(p[3].c_str(), nullptr), std::strtod(p[4].c_str(), nullptr)));
      applied = lab.meshId.rfind(before + "+", 0) == 0;  // a move appends itself to the id
    } else {
      unlessOutOfMemory("to replay the link's edits", [&] {
        std::optional<TriangleEdit> e;
        if (p.size() == 3 && p[0] == "flips") {
          std::size_t flipped = 0;
          e = randomFlipsOf(mesh, number(p[1]), std::size_t(number(p[2])), flipped);
        } else if (p.size() == 2 && p[0] == "flip" && mesh.isTriangleMesh()) {
          const auto ab = split(p[1], '-');
          if (ab.size() == 2 && number(ab[0]) >= 1 && number(ab[1]) >= 1) e = edgeFlipOf(mesh, Index(number(ab[0]) - 1), Index(number(ab[1]) - 1));
        } else if (p.size() == 5 && p[0] == "region" && (p[3] == "delaunay" || p[3] == "random") && number(p[1]) >= 1 && number(p[1]) <= mesh.nFaces()) {
          ddg::RegionReport report;
          e = regionRetriangulationOf(mesh, Index(number(p[1]) - 1), int(std::min(number(p[2]), 64ull)), p[3] == "delaunay" ? ddg::RegionTriangulation::Delaunay : ddg::RegionTriangulation::Random,
                                      number(p[4]), report);
        }
        if (!e) return;
        ddg::SurfaceMesh next(std::move(e->soup), mesh);
        editedId = (edited ? editedId : lab.meshId) + "+" + e->edit, what = std::move(e->what);
        edited = std::move(next), ++run, applied = true;
      });
    }
    if (!applied) {
      show();
      if (lab.error.empty()) lab.error = "the link's edit '" + edit + "' does not apply to this mesh";
      return false;
    }
  }
  return show();
}

// A mesh id as a link holds it: a procedural id, then the edits to replay on it. An id of no shape
// or scene says so in the panel (a mistyped link showed the default mesh without a word).
bool loadMeshId(const std::string& id) {
  const auto parts = split(id, '+');
  const std::string before = lab.error;
  if (parts.empty() || !loadProcedural(parts[0])) {
    if (lab.error == before) {  // loadProcedural said nothing: no such shape or scene (an earlier error is superseded)
      std::string shapes, scenes;
      for (std::string_view shape : ddg::kShapeIds) shapes += (shapes.empty() ? "" : ", ") + std::string(shape);
      for (const Scene& scene : kScenes) scenes += (scenes.empty() ? "scene:" : ", scene:") + std::string(scene.id);
      lab.error = "no mesh is called '" + id + "': the shapes are " + shapes + " (SHAPE:RESOLUTION:TESSELLATION:SEED), the exercise scenes " + scenes;
    }
    return false;
  }
  replayEdits(std::vector<std::string>(parts.begin() + 1, parts.end()));
  return true;
}

// Exercise 2.1's q: where the view ray through a pixel meets the polygon's plane z = 0.
std::optional<glm::vec2> pointOnPolygonPlane(double mx, double my) {
  const Ray ray = rayThrough(mx, my);
  if (std::abs(ray.direction.z) < 1e-9) return std::nullopt;
  const double t = -ray.origin.z / ray.direction.z;
  if (t <= 0.0) return std::nullopt;
  const Vec3 at = ray.origin + t * ray.direction;
  return glm::vec2(float(at.x), float(at.y));
}

std::string hashState() {
  char cam[160];
  std::snprintf(cam, sizeof cam, "%.3f,%.3f,%.4g,%.4g,%.4g,%.4g", lab.camera.yaw, lab.camera.pitch, lab.camera.distance, lab.camera.target.x,
                lab.camera.target.y, lab.camera.target.z);
  std::string h = "#mesh=" + (lab.awaited ? lab.awaited->id : lab.meshId) + "&scheme=" + std::string(ddg::schemeId(ddg::Scheme(lab.scheme))) + "&wire=" + (lab.wireframe ? "1" : "0") +
                  "&flat=" + (lab.flat ? "1" : "0") + "&glyphs=" + (lab.glyphs ? (lab.allGlyphs ? "all" : "1") : "0") + "&heat=" + (lab.heatmap ? "1" : "0") +
                  "&ha=" + std::to_string(lab.heatA) + "&hb=" + std::to_string(lab.heatB) + "&cam=" + cam;
  if (lab.uiScale != 1.0f) {  // the presentation scale travels with a lecturer's link
    char ui[32];
    std::snprintf(ui, sizeof ui, "&ui=%.2f", lab.uiScale);
    h += ui;
  }
  if (lab.glyphLength != kGlyphLength.standard) {  // and so does the glyph length, in mean edge lengths
    char glen[32];
    std::snprintf(glen, sizeof glen, "&glen=%.2f", lab.glyphLength);
    h += glen;
  }
  return h;
}

// v clamped to [lo, hi]; NaN (a link's "nan", a console call) gives `otherwise`, never NaN.
float clampedOr(double v, float lo, float hi, float otherwise) { return std::isnan(v) ? otherwise : std::clamp(float(v), lo, hi); }

void applyHash(const std::string& hash) {
  std::string cam;
  for (const auto& kv : split(hash.empty() || hash[0] != '#' ? hash : hash.substr(1), '&')) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos) continue;
    const std::string k = kv.substr(0, eq), v = kv.substr(eq + 1);
    if (k == "mesh" && lab.mesh && v == lab.meshId) {
      lab.awaited.reset();  // shown already (a link changed in its other parts)
    } else if (k == "mesh" && v.rfind("obj:", 0) == 0) {
      // A file opened from disk: the mesh shown stays until the user opens that file.
      const auto parts = split(v, '+');  // not empty: v begins with "obj:"
      auto [fingerprint, name] = fileOpenedOf(parts[0]);
      if (name.empty()) {  // nothing to ask for
        lab.error = "the link's mesh '" + v + "' names no file";
        continue;
      }
      lab.awaited = Lab::AwaitedFile{v, std::move(fingerprint), std::move(name), std::vector<std::string>(parts.begin() + 1, parts.end())};
    } else if (k == "mesh" && v.rfind("file:", 0) == 0) {
      lab.awaited.reset();
      // A shipped mesh: the page fetches it, then replays the edits; the default shows until it arrives.
      const std::size_t plus = std::min(v.find('+'), v.size());
      EM_ASM({
        const edits = UTF8ToString($1);
        window.normalsLab && window.normalsLab.loadShipped(UTF8ToString($0)).then((error) => {
          if (error === null && edits) Module.ccall('nl_replay_edits', 'number', ['string'], [edits]);
        });
      }, v.substr(5, plus - 5).c_str(), v.substr(plus).c_str());
    } else if (k == "mesh") {
      lab.awaited.reset();
      loadMeshId(v);
    }
    else if (k == "scheme") {
      if (auto s = ddg::schemeFromId(v)) lab.scheme = int(*s);
    } else if (k == "wire") lab.wireframe = v == "1";
    else if (k == "flat") lab.flat = v == "1";
    else if (k == "glyphs") lab.glyphs = v != "0", lab.allGlyphs = v == "all";
    else if (k == "heat") lab.heatmap = v == "1";
    else if (k == "ha") lab.heatA = clampedInt(v, 0, kExact - 1);
    else if (k == "hb") lab.heatB = clampedInt(v, 0, kExact);
    else if (k == "cam") cam = v;
    else if (k == "ui") lab.uiScale = clampedOr(std::strtod(v.c_str(), nullptr), 0.75f, 3.0f, 1.0f);
    else if (k == "glen") lab.glyphLength = clampedOr(std::strtod(v.c_str(), nullptr), kGlyphLength.lo, kGlyphLength.hi, kGlyphLength.standard);
  }
  if (!lab.mesh) {  // a link's mesh that failed keeps the one shown, with its error; one that waits for a file shows this meanwhile
    auto awaited = std::move(lab.awaited);
    loadProcedural("icosphere:3:regular:1");
    lab.awaited = std::move(awaited);
  }
  if (lab.heatB == kExact && !lab.exact) lab.heatB = int(ddg::Scheme::AngleWeighted);
  if (cam.empty()) return;
  // Six finite floats or none (std::stof threw on "1e99" and on text, and took "nan"): a link edited
  // by hand leaves the view as it was (opened with the page, the mesh's own), and says why.
  const auto parts = split(cam, ',');
  std::vector<float> c;
  for (const std::string& text : parts) {
    char* end = nullptr;
    const double x = std::strtod(text.c_str(), &end);
    if (!text.empty() && *end == '\0' && std::abs(x) <= FLT_MAX) c.push_back(float(x));
  }
  if (parts.size() != 6 || c.size() != 6) {
    lab.error += std::string(lab.error.empty() ? "" : "\n") + "the link's view 'cam=" + cam +
                 "' is not six finite numbers (yaw, pitch, distance, target x, y, z): the view stays as it was";
    return;
  }
  lab.camera.set(c[0], c[1], c[2], glm::vec3(c[3], c[4], c[5]));
}

void selectScheme(int s) {
  lab.scheme = s;
  lab.attributesDirty = lab.glyphsDirty = true;
}

void handleInput() {
  ImGuiIO& io = ImGui::GetIO();
  const bool doubleClicked = std::exchange(lab.doubleClicked, false);
  // ImGui 1.86 samples key state once a frame, so a quick tap can fall between two frames: the
  // app's own keys come from a queue filled by the GLFW key callback instead.
  if (!io.WantCaptureKeyboard)
    for (const auto& [key, mods] : lab.keyPresses) {
      if (key >= GLFW_KEY_1 && key < GLFW_KEY_1 + int(ddg::kSchemeCount)) selectScheme(key - GLFW_KEY_1);
      if (key == GLFW_KEY_W) lab.wireframe = !lab.wireframe;
      if (key == GLFW_KEY_F) lab.flat = !lab.flat;
      if (key == GLFW_KEY_G) lab.glyphs = !lab.glyphs, lab.glyphsDirty = true;
      if (key == GLFW_KEY_H) lab.heatmap = !lab.heatmap, lab.attributesDirty = true;
      if (key == GLFW_KEY_R) lab.camera.reset(lab.camera.sceneRadius);
      if (key == GLFW_KEY_D) lab.dragTool = !lab.dragTool, lab.edgeTool = lab.regionTool = false;
      if (key == GLFW_KEY_N) lab.alongNormal = !lab.alongNormal;
      if (key == GLFW_KEY_E) lab.edgeTool = !lab.edgeTool, lab.dragTool = lab.regionTool = false;
      if (key == GLFW_KEY_T) lab.regionTool = !lab.regionTool, lab.dragTool = lab.edgeTool = false;
      if (key == GLFW_KEY_Z && (mods & (GLFW_MOD_CONTROL | GLFW_MOD_SUPER))) undoLastMove();
    }
  lab.keyPresses.clear();
  if (lab.dragging && !ImGui::IsMouseDown(0)) {
    lab.dragging = false;
    lab.statisticsDirty = true;  // over the whole mesh, once the drag ends
    recordLastMove();
  }
  if (lab.draggingQ && !ImGui::IsMouseDown(0)) lab.draggingQ = false;
  if (io.WantCaptureMouse && !lab.dragging && !lab.draggingQ) return;
  // A touch lands where the pointer was not: the frame of a press moves nothing (no orbit or drag by the jump).
  const ImVec2 d = ImGui::IsMouseClicked(0) || ImGui::IsMouseClicked(1) ? ImVec2(0.0f, 0.0f) : io.MouseDelta;
  if (lab.edgeTool && ImGui::IsMouseClicked(0)) unlessOutOfMemory("to flip the edge", [&] { flipEdgeAt(io.MousePos.x, io.MousePos.y); });
  if (lab.regionTool && ImGui::IsMouseClicked(0)) unlessOutOfMemory("to retriangulate", [&] { retriangulateRegionAt(io.MousePos.x, io.MousePos.y); });
  // Exercise 2.1: a press near q grabs it (24 CSS pixels); then q follows the mouse in the plane z = 0.
  if (polygonScene() && !lab.dragTool && ImGui::IsMouseClicked(0))
    if (const auto at = project(sceneQPoint()))
      lab.draggingQ = glm::length(*at - glm::vec2(io.MousePos.x, io.MousePos.y)) < 24.0f * lab.pixelRatio;
  if (lab.draggingQ) {
    if (const auto q = pointOnPolygonPlane(io.MousePos.x, io.MousePos.y)) lab.sceneQ = glm::clamp(*q, glm::vec2(-3.0f), glm::vec2(5.0f));
    return;
  }
  if (lab.dragTool && ImGui::IsMouseClicked(0)) {
    const int v = pick(io.MousePos.x, io.MousePos.y);
    if (v >= 0 && unlessOutOfMemory("to drag the vertex", [&] { lab.undo.emplace_back(Index(v), lab.mesh->position(Index(v))); }))
      lab.dragVertex = v, lab.dragging = true;
  }
  if (lab.dragging) {
    if (d.x != 0.0f || d.y != 0.0f) {
      // In the view plane at the vertex's depth, or along its normal (the scheme shown, else angle
      // weighted; with mean curvature shown, the area gradient's direction) with Shift or the toggle.
      const Index v = Index(lab.dragVertex);
      const Vec3 p = lab.mesh->position(v);
      const double depth = glm::length(p - lab.origin - Vec3(lab.camera.eye()));
      const double perPixel = 2.0 * depth * std::tan(glm::radians(22.5)) / lab.height;
      const glm::mat4 view = lab.camera.view();
      const Vec3 right(view[0][0], view[1][0], view[2][0]), up(view[0][1], view[1][1], view[2][1]);
      Vec3 step = perPixel * (double(d.x) * right - double(d.y) * up);
      if (io.KeyShift || lab.alongNormal) {
        auto n = lab.normals[std::size_t(lab.scheme)].at(v);
        if (!n) n = lab.normals[std::size_t(ddg::Scheme::AngleWeighted)].at(v);
        if (n) step = -perPixel * double(d.y) * *n;  // up the screen: outward
      }
      moveVertex(v, p + step);
    }
  } else {
    // Orbit with the left button (or the right one in the drag tool), pan with the right or Shift.
    const bool tool = lab.dragTool || lab.edgeTool || lab.regionTool;
    const bool orbit = tool ? ImGui::IsMouseDown(1) || ImGui::IsMouseDown(0) : ImGui::IsMouseDown(0) && !io.KeyShift;
    const bool pan = !tool && (ImGui::IsMouseDown(1) || (ImGui::IsMouseDown(0) && io.KeyShift));
    if (pan) lab.camera.pan(d.x, d.y, float(lab.height));
    else if (orbit) lab.camera.orbit(d.x, d.y);
  }
  if (io.MouseWheel != 0.0f) lab.camera.zoom(io.MouseWheel);
  if (!lab.dragTool && doubleClicked) {
    const int v = pick(lab.lastClickX, lab.lastClickY);
    if (v >= 0) lab.camera.target = glm::vec3(lab.mesh->position(Index(v)) - lab.origin);
  }
  if (!ImGui::IsMouseDown(0) && !ImGui::IsMouseDown(1) && (io.MousePos.x != lab.lastMouseX || io.MousePos.y != lab.lastMouseY)) {
    lab.lastMouseX = io.MousePos.x, lab.lastMouseY = io.MousePos.y;
    lab.hoverVertex = io.MousePos.x >= 0 ? pick(io.MousePos.x, io.MousePos.y) : -1;
  }
}

void hoverTooltip() {
  lab.hoverWidth = 0.0f;
  if (lab.hoverVertex < 0 || ImGui::GetIO().WantCaptureMouse) return;
  const Index v = Index(lab.hoverVertex);
  ImGui::BeginTooltip();
  ImGui::Text("vertex %u  (%s%s)", v, counted(lab.mesh->vertexDegree(v), "face").c_str(), lab.mesh->isBoundaryVertex(v) ? ", boundary" : "");
  // Every pair's angle where the table fits (about 600 CSS pixels); on a narrower screen (a phone)
  // only the angle to the scheme shown.
  const bool compact = float(lab.width) < 620.0f * uiPixels();
  const std::size_t shown = std::size_t(lab.scheme);
  if (ImGui::BeginTable("hover", compact ? 3 : 2 + int(ddg::kSchemeCount), ImGuiTableFlags_Borders | ImGuiTableFlags_SizingFixedFit)) {
    ImGui::TableSetupColumn("scheme");
    ImGui::TableSetupColumn("normal");
    for (std::size_t s = 0; s < ddg::kSchemeCount; ++s)
      if (!compact || s == shown) ImGui::TableSetupColumn((std::string(compact ? "deg to " : "deg ") + char('1' + s)).c_str());
    ImGui::TableHeadersRow();
    for (std::size_t a = 0; a < ddg::kSchemeCount; ++a) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextColored(schemeColor(a), "%zu %s", a + 1, std::string(ddg::schemeName(ddg::kSchemes[a])).c_str());
      ImGui::TableNextColumn();
      const auto na = lab.normals[a].at(v);
      auto rounded = [](double x) { return std::abs(x) < 5e-5 ? 0.0 : x; };  // not "-0.0000" for a component that rounds to zero
      if (na) ImGui::Text("% .4f % .4f % .4f", rounded(na->x), rounded(na->y), rounded(na->z));
      else ImGui::TextDisabled("undefined");
      for (std::size_t b = 0; b < ddg::kSchemeCount; ++b) {
        if (compact && b != shown) continue;
        ImGui::TableNextColumn();
        const auto nb = lab.normals[b].at(v);
        if (na && nb && a != b) ImGui::Text("%.3f", ddg::angleBetween(*na, *nb) * 180.0 / M_PI);
        else ImGui::TextDisabled("-");
      }
    }
    ImGui::EndTable();
  }
  lab.hoverWidth = ImGui::GetWindowWidth();
  ImGui::EndTooltip();
}

void colorBar() {
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 p = ImGui::GetCursorScreenPos();
  const float w = ImGui::GetContentRegionAvail().x, h = ImGui::GetFrameHeight();
  const int n = 64;
  for (int i = 0; i < n; ++i) {
    const glm::vec3 c = viridis((i + 0.5f) / n);
    dl->AddRectFilled(ImVec2(p.x + w * i / n, p.y), ImVec2(p.x + w * (i + 1) / n + 1, p.y + h), ImGui::ColorConvertFloat4ToU32(ImVec4(c.x, c.y, c.z, 1)));
  }
  ImGui::Dummy(ImVec2(w, h));
  // Labels at the left end, the middle and the right end of the bar.
  char mid[32], end[32];
  std::snprintf(mid, sizeof mid, "%.3g°", lab.heatMax * 0.5);
  std::snprintf(end, sizeof end, "%.3g°", lab.heatMax);
  const float x0 = ImGui::GetCursorPosX();
  ImGui::Text("0°");
  ImGui::SameLine(x0 + 0.5f * (w - ImGui::CalcTextSize(mid).x));
  ImGui::TextUnformatted(mid);
  ImGui::SameLine(x0 + w - ImGui::CalcTextSize(end).x);
  ImGui::TextUnformatted(end);
}

// A scheme's error at one level of a study as the panel writes it: "n/a" where no vertex was
// compared, "exact" below rounding (ddg::kExactDegrees).
std::string studyError(const ddg::AngleStatistics& e) {
  if (e.count == 0) return "n/a";
  if (!ddg::aboveRounding(e)) return "exact";
  char text[32];
  std::snprintf(text, sizeof text, "%.3g°", e.rms);
  return text;
}

// The study's table (each scheme's error at the coarsest and the finest level, and its order) and
// a log-log plot of every scheme's error against h, in the schemes' colours.
void studyTable(const ddg::Study& study) {
  const auto& coarse = study.levels.front();
  const auto& fine = study.levels.back();
  ImGui::Text("%s, %s: %u to %u vertices", study.shape.c_str(), std::string(ddg::tessellationId(study.tessellation)).c_str(), coarse.vertices, fine.vertices);
  ImGui::PushTextWrapPos(-1.0f);  // the panel wraps text at its edge; in the table's columns that would wrap every name
  if (ImGui::BeginTable("study", 4, ImGuiTableFlags_Borders | ImGuiTableFlags_SizingFixedFit)) {
    ImGui::TableSetupColumn("scheme");
    ImGui::TableSetupColumn("coarsest");
    ImGui::TableSetupColumn("finest");
    ImGui::TableSetupColumn("order");
    ImGui::TableHeadersRow();
    for (std::size_t s = 0; s < ddg::kSchemeCount; ++s) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextColored(schemeColor(s), "%s", std::string(ddg::schemeName(ddg::kSchemes[s])).c_str());
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(studyError(coarse.error[s]).c_str());
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(studyError(fine.error[s]).c_str());
      ImGui::TableNextColumn();
      if (std::isfinite(study.order[s])) ImGui::Text("%.2f", study.order[s]);
      else ImGui::TextDisabled("-");  // fewer than three levels above rounding
    }
    ImGui::EndTable();
  }
  ImGui::PopTextWrapPos();
  // log RMS against log h over the levels above rounding; the axes' ends labelled.
  double hLo = INFINITY, hHi = -INFINITY, eLo = INFINITY, eHi = -INFINITY;
  for (const auto& level : study.levels)
    for (const auto& e : level.error)
      if (ddg::aboveRounding(e))
        hLo = std::min(hLo, level.meanEdge), hHi = std::max(hHi, level.meanEdge), eLo = std::min(eLo, e.rms), eHi = std::max(eHi, e.rms);
  if (!(hHi > hLo) || !(eHi > eLo)) return;
  const float k = uiPixels();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 p = ImGui::GetCursorScreenPos();
  const float w = ImGui::GetContentRegionAvail().x, h = 140.0f * k, margin = 4.0f * k;
  dl->AddRect(p, ImVec2(p.x + w, p.y + h), ImGui::GetColorU32(ImGuiCol_Border));
  auto at = [&](double edge, double rms) {
    const double x = std::log(edge / hLo) / std::log(hHi / hLo), y = std::log(rms / eLo) / std::log(eHi / eLo);
    return ImVec2(p.x + margin + float(x) * (w - 2 * margin), p.y + h - margin - float(y) * (h - 2 * margin));
  };
  for (std::size_t s = 0; s < ddg::kSchemeCount; ++s) {
    const ImU32 colour = ImGui::ColorConvertFloat4ToU32(schemeColor(s));
    std::vector<ImVec2> line;
    for (const auto& level : study.levels)
      if (ddg::aboveRounding(level.error[s])) line.push_back(at(level.meanEdge, level.error[s].rms));
    if (line.size() >= 2) dl->AddPolyline(line.data(), int(line.size()), colour, 0, 2.0f * k);
    for (const ImVec2& q : line) dl->AddCircleFilled(q, 2.5f * k, colour);
  }
  ImGui::Dummy(ImVec2(w, h));
  ImGui::TextDisabled("h %.3g to %.3g (log), RMS %.3g° to %.3g° (log)", hLo, hHi, eLo, eHi);
}

// The panel's window as ImGui last drew it (null before the first frame).
ImGuiWindow* panelWindow() { return ImGui::FindWindowByName("###panel"); }

void panel() {
  // Layout sizes follow the UI scale (projector setting × device pixel ratio), as the font does.
  const float k = uiPixels();
  static float laidOutFor = 0.0f;
  const ImGuiCond relayout = k != laidOutFor ? ImGuiCond_Always : ImGuiCond_FirstUseEver;
  laidOutFor = k;
  ImGui::SetNextWindowPos(ImVec2(10 * k, 10 * k), relayout);
  ImGui::SetNextWindowSize(ImVec2(380 * k, 0), relayout);
  // On a screen under 780 CSS pixels wide (a phone, a tablet upright), where the panel at its usual
  // scale would cover more than half, it starts collapsed: the mesh first. (Not by the projector
  // scale: a lecturer's link with a large UI opens with the panel.)
  static bool firstFrame = true;
  const bool startCollapsed = firstFrame && 390 * lab.pixelRatio > 0.5f * float(lab.width);
  if (firstFrame) ImGui::SetNextWindowCollapsed(startCollapsed), firstFrame = false;
  // Collapsed, the title says how to open it (one window, "###panel", whatever its title).
  const ImGuiWindow* last = panelWindow();
  const bool open = ImGui::Begin((last ? last->Collapsed : startCollapsed) ? "Normals Lab: tap or click here to open###panel" : "Normals Lab###panel");
  // For a finger, which has no wheel and finds the title's arrow a small target: dragging the panel's
  // background scrolls it (the title bar still moves it), and a tap anywhere on the title opens or
  // closes it.
  ImGuiWindow* window = ImGui::GetCurrentWindow();
  const ImGuiIO& io = ImGui::GetIO();
  if (open && ImGui::GetActiveID() == window->MoveId && !GImGui->MovingWindow && ImGui::IsMouseDragging(0, 0.0f))
    ImGui::SetScrollY(ImGui::GetScrollY() - io.MouseDelta.y);
  const ImRect title = window->TitleBarRect();
  const float pastArrow = title.Min.x + 2.0f * ImGui::GetStyle().FramePadding.x + ImGui::GetFontSize();  // the arrow toggles by itself
  if (ImGui::IsMouseReleased(0) && GImGui->HoveredWindow == window && title.Contains(io.MouseClickedPos[0]) && title.Contains(io.MousePos) &&
      io.MouseClickedPos[0].x > pastArrow && io.MouseDragMaxDistanceSqr[0] < io.MouseDragThreshold * io.MouseDragThreshold)
    ImGui::SetWindowCollapsed(open);
  // Text wraps at the panel's edge, and widgets leave room for their labels (the longest is the
  // region tool's): nothing is cut off at any UI scale.
  ImGui::PushTextWrapPos(0.0f);
  ImGui::PushItemWidth(-ImGui::CalcTextSize("rings around the face ").x);
  ImGui::Text("%s (%s, %s)", meshLabel().c_str(), counted(lab.mesh->nVertices(), "vertex", "vertices").c_str(), counted(lab.mesh->nFaces(), "face").c_str());
  // After an edit of the triangles, what it recomputed: a lecturer shows that a flip costs its few vertices, not the mesh.
  const std::string edit = lab.editMs < 0.0 ? "" : "the last edit recomputed " + counted(lab.editVertices, "vertex", "vertices") + ": " + onceText(lab.editMs) + "; ";
  const std::string move = lab.moveMs < 0.0 ? "no vertex moved yet" : "a vertex move " + onceText(lab.moveMs) + " (normals " + onceText(lab.localUpdateMs) + ")";
  const std::string threads = lab.recomputeThreads > 1 ? " on " + std::to_string(lab.recomputeThreads) + " threads" : "";
  ImGui::TextDisabled("six schemes: %.*f ms per recompute%s; %s%s; glyphs %s", lab.recomputeMs < 1.0 ? 3 : 1, lab.recomputeMs, threads.c_str(), edit.c_str(), move.c_str(),
                      onceText(lab.glyphMs).c_str());
  if (!lab.error.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.35f, 1));
    ImGui::TextWrapped("%s", lab.error.c_str());
    ImGui::PopStyleColor();
    if (ImGui::SmallButton("dismiss")) lab.error.clear();
  }
  if (!lab.warning.empty()) ImGui::TextWrapped("%s", lab.warning.c_str());
  if (lab.awaited) {
    const std::size_t n = lab.awaited->edits.size();
    ImGui::TextWrapped("This link is of %s, a file opened from disk: a link names it but cannot carry it. Open it here%s.", lab.awaited->name.c_str(),
                       n == 0 ? "" : n == 1 ? " and the link's edit is replayed on it" : (" and the link's " + std::to_string(n) + " edits are replayed on it").c_str());
    if (ImGui::SmallButton("Open it...")) EM_ASM(window.normalsLab && window.normalsLab.openFilePicker(););
    ImGui::SameLine();
    if (ImGui::SmallButton("dismiss##awaited")) lab.awaited.reset();
  }

  if (ImGui::CollapsingHeader("Mesh", ImGuiTreeNodeFlags_DefaultOpen)) {
    const char* kinds[std::size(ddg::kShapeIds)];
    static std::string kindNames[std::size(ddg::kShapeIds)];
    for (std::size_t i = 0; i < std::size(ddg::kShapeIds); ++i) kinds[i] = (kindNames[i] = std::string(ddg::kShapeIds[i])).c_str();
    const std::string_view kind = ddg::kShapeIds[std::size_t(lab.shapeKind)];
    if (ImGui::Combo("shape", &lab.shapeKind, kinds, int(std::size(kinds)))) {
      lab.tessellation = 0;
      lab.resolution = ddg::defaultResolution(ddg::kShapeIds[std::size_t(lab.shapeKind)]);
    }
    const auto tessellations = ddg::tessellationsOf(kind);
    lab.tessellation = std::min(lab.tessellation, int(tessellations.size()) - 1);
    if (ImGui::BeginCombo("tessellation", std::string(ddg::tessellationId(tessellations[std::size_t(lab.tessellation)])).c_str())) {
      for (std::size_t t = 0; t < tessellations.size(); ++t)
        if (ImGui::Selectable(std::string(ddg::tessellationId(tessellations[t])).c_str(), int(t) == lab.tessellation)) lab.tessellation = int(t);
      ImGui::EndCombo();
    }
    ImGui::SliderInt(kind == "icosphere" ? "subdivisions" : "resolution", &lab.resolution, 1, kind == "icosphere" ? 7 : 256, "%d",
                     ImGuiSliderFlags_Logarithmic);
    ImGui::InputInt("seed", &lab.seed);
    ImGui::Checkbox("quads (regular, jitter)", &lab.quads);
    if (ImGui::Button("Generate")) loadProcedural(panelShapeId());
    ImGui::TextDisabled("same shape, other tessellation: same vertices, other triangles");
    if (!lab.shipped.empty()) {
      std::vector<const char*> names;
      for (const auto& n : lab.shipped) names.push_back(n.c_str());
      // Narrow enough that its label and the Load button fit on the line at any UI scale.
      const ImGuiStyle& style = ImGui::GetStyle();
      const float load = ImGui::CalcTextSize("Load").x + 2 * style.FramePadding.x;
      ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - ImGui::CalcTextSize("teaching set").x - style.ItemInnerSpacing.x -
                              style.ItemSpacing.x - load);
      ImGui::Combo("teaching set", &lab.shippedChoice, names.data(), int(names.size()));
      ImGui::SameLine();
      if (ImGui::Button("Load")) EM_ASM({ window.normalsLab.loadShipped(UTF8ToString($0)); }, lab.shipped[std::size_t(lab.shippedChoice)].c_str());
    }
    if (ImGui::Button("Open OBJ...")) EM_ASM(window.normalsLab && window.normalsLab.openFilePicker(););
    ImGui::SameLine();
    ImGui::TextDisabled("or drop an .obj file onto the page");
  }

  if (ImGui::CollapsingHeader("Normals", ImGuiTreeNodeFlags_DefaultOpen)) {
    for (int s = 0; s < int(ddg::kSchemeCount); ++s) {
      // The swatch is the glyph legend: each scheme's glyphs are drawn in its colour.
      ImGui::ColorButton(("##swatch" + std::to_string(s)).c_str(), schemeColor(std::size_t(s)), ImGuiColorEditFlags_NoTooltip,
                         ImVec2(ImGui::GetFrameHeight(), ImGui::GetFrameHeight()));
      ImGui::SameLine();
      ImGui::PushStyleColor(ImGuiCol_CheckMark, schemeColor(std::size_t(s)));
      char label[64];
      std::snprintf(label, sizeof label, "%d  %s", s + 1, std::string(ddg::schemeName(ddg::kSchemes[std::size_t(s)])).c_str());
      if (ImGui::RadioButton(label, lab.scheme == s)) selectScheme(s);
      ImGui::PopStyleColor();
      ImGui::SameLine(270 * k);
      const std::size_t undefined = lab.normals[std::size_t(s)].countUndefined();
      if (undefined) ImGui::TextColored(ImVec4(1, 0.3f, 1, 1), "%zu undefined", undefined);
      else ImGui::TextDisabled("all defined");
    }
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped("%s: %s", std::string(ddg::schemeName(ddg::kSchemes[std::size_t(lab.scheme)])).c_str(), kSchemeNotes[lab.scheme]);
    ImGui::PopStyleColor();
    if (ImGui::Checkbox("wireframe (W)", &lab.wireframe)) {}
    ImGui::SameLine();
    ImGui::Checkbox("flat (F)", &lab.flat);
    if (ImGui::Checkbox("glyphs (G)", &lab.glyphs)) lab.glyphsDirty = true;
    ImGui::SameLine();
    if (ImGui::Checkbox("all schemes", &lab.allGlyphs)) lab.glyphsDirty = true;
    ImGui::SliderFloat("glyph length", &lab.glyphLength, kGlyphLength.lo, kGlyphLength.hi, "%.1f edges", ImGuiSliderFlags_Logarithmic);
    if (ImGui::SliderInt("every n-th vertex", &lab.glyphStride, 1, 64)) lab.glyphsDirty = true;
    ImGui::TextDisabled("magenta: undefined normal");
  }

  if (ImGui::CollapsingHeader("Heatmap: angle between normals", ImGuiTreeNodeFlags_DefaultOpen)) {
    if (ImGui::Checkbox("show heatmap (H)", &lab.heatmap)) lab.attributesDirty = true;
    const char* items[ddg::kSchemeCount + 1];
    static std::string labels[ddg::kSchemeCount + 1];
    for (std::size_t s = 0; s < ddg::kSchemeCount; ++s) labels[s] = std::string(ddg::schemeName(ddg::kSchemes[s]));
    labels[ddg::kSchemeCount] = "exact normal";
    for (std::size_t s = 0; s <= ddg::kSchemeCount; ++s) items[s] = labels[s].c_str();
    if (ImGui::Combo("scheme A", &lab.heatA, items, int(ddg::kSchemeCount))) lab.attributesDirty = lab.fitHeatRange = true;
    if (ImGui::Combo("scheme B", &lab.heatB, items, int(ddg::kSchemeCount) + (lab.exact ? 1 : 0))) lab.attributesDirty = lab.fitHeatRange = true;
    if (ImGui::SliderFloat("range max", &lab.heatMax, 0.001f, 180.0f, "%.3f°", ImGuiSliderFlags_Logarithmic)) lab.attributesDirty = true;
    if (ImGui::SmallButton("fit to 95th percentile")) lab.heatMax = float(std::max(lab.stats.p95, 1e-3)), lab.attributesDirty = true;
    colorBar();
    ImGui::Text("mean %.4f°  rms %.4f°", lab.stats.mean, lab.stats.rms);
    ImGui::Text("p95 %.4f°  max %.4f°", lab.stats.p95, lab.stats.max);
    ImGui::Text("compared %zu vertices, %zu undefined", lab.stats.count, lab.stats.undefined);
    ImGui::PlotHistogram("##histogram", lab.histogram.data(), int(lab.histogram.size()), 0, "vertices per bin", 0.0f, FLT_MAX, ImVec2(0, 60));
  }

  if (ImGui::CollapsingHeader("Exercises", ImGuiTreeNodeFlags_DefaultOpen)) {
    for (int n = 0; n < int(std::size(kScenes)); ++n)
      if (ImGui::Selectable(kScenes[n].title, lab.scene == n)) loadProcedural(std::string("scene:") + kScenes[n].id), lab.dragTool = n != 0;
    if (lab.scene >= 0) {
      ImGui::Separator();
      ImGui::TextWrapped("%s", kScenes[lab.scene].text);
      if (polygonScene()) {
        ImGui::DragFloat2("q", &lab.sceneQ.x, 0.01f, -3.0f, 5.0f);
        ImGui::TextDisabled("or grab q (where the triangles meet) on the canvas");
        const SignedAreas areas = exerciseSignedAreas();
        ImGui::Text("sum of signed areas %.12f", areas.sum);
        ImGui::Text("polygon area        %.12f", areas.area);
      }
      const Vec3& a = lab.totals.vectorArea;
      ImGui::Text("vector area (% .6f, % .6f, % .6f)", a.x, a.y, a.z);
    }
  }

  if (ImGui::CollapsingHeader("Drag a vertex: the area gradient", ImGuiTreeNodeFlags_DefaultOpen)) {
    if (ImGui::Checkbox("drag tool (D)", &lab.dragTool)) lab.edgeTool = false;
    ImGui::SameLine();
    if (ImGui::Button("undo (Ctrl+Z)")) undoLastMove();
    ImGui::SameLine();
    if (ImGui::Button("reset")) {
      while (undoLastMove()) {
      }
    }
    ImGui::Checkbox("along its normal (N, or hold Shift)", &lab.alongNormal);
    ImGui::TextWrapped(
        "Grab a vertex with the left button and move it in the view plane, or, up and down the screen, along the normal "
        "shown (with mean curvature shown: along the area gradient); the right button orbits. The gradient of the total "
        "area A with respect to the vertex is the sum over its faces of 1/2 u-perp, each "
        "face's opposite edge turned a quarter toward the vertex (orange arrows, one per face); on triangles it is the "
        "cotan formula 1/2 sum (cot a + cot b)(p - p_j). Moving the vertex along it grows the area fastest. The volume "
        "gradient 1/3 sum A_f N_f (blue) is parallel to the area-weighted normal (green).");
    ImGui::Text("area %.9g   volume %.9g", lab.totals.area, lab.totals.volume);
    if (lab.dragVertex >= 0) {
      const Vec3 &g = lab.areaGradient, &fd = lab.areaGradientFD;
      ImGui::Text("vertex %d", lab.dragVertex);
      ImGui::Text("area gradient, %s: (% .6g, % .6g, % .6g)", lab.mesh->isTriangleMesh() ? "cotan" : "sum of 1/2 u-perp", g.x, g.y, g.z);
      ImGui::Text("by finite differences:    (% .6g, % .6g, % .6g)", fd.x, fd.y, fd.z);
      ImGui::Text("  angle between %.3g°, length ratio %.9f", ddg::angleBetween(g, fd) * 180.0 / M_PI, glm::length(fd) / std::max(glm::length(g), 1e-300));
      const Vec3& vg = lab.volumeGradient;
      ImGui::Text("volume gradient 1/3 sum A N: (% .6g, % .6g, % .6g)", vg.x, vg.y, vg.z);
      ImGui::Text("  vs finite differences: %.3g°", ddg::angleBetween(vg, lab.volumeGradientFD) * 180.0 / M_PI);
      if (const auto n = lab.normals[std::size_t(ddg::Scheme::AreaWeighted)].at(Index(lab.dragVertex)))
        ImGui::Text("  vs the area-weighted normal: %.3g°", ddg::angleBetween(vg, *n) * 180.0 / M_PI);
    }
  }

  if (ImGui::CollapsingHeader("Tessellation lab")) {
    ImGui::TextWrapped("Flip edges of the triangulation without moving any vertex - at random, or by clicking one with the "
                       "edge tool - or pick another tessellation of a shape above, and see which schemes' normals move.");
    if (ImGui::Checkbox("edge tool (E): click an edge to flip it", &lab.edgeTool)) lab.dragTool = lab.regionTool = false;
    if (ImGui::Button("flip 10 random edges")) flipEdges(std::uint64_t(lab.flipSeed++), 10);
    ImGui::SameLine();
    if (ImGui::Button("flip 10%")) flipEdges(std::uint64_t(lab.flipSeed++), std::max<std::size_t>(lab.mesh->nEdges() / 10, 1));
    if (ImGui::Checkbox("region tool (T): click a face to retriangulate around it", &lab.regionTool)) lab.dragTool = lab.edgeTool = false;
    ImGui::SliderInt("rings around the face", &lab.regionRings, 0, 8);
    ImGui::RadioButton("Delaunay", &lab.regionMode, 0);
    ImGui::SameLine();
    ImGui::RadioButton("random flips", &lab.regionMode, 1);
    ImGui::TextDisabled("polygons in the region become triangles; then its edges flip");
    if (!lab.flipReport.empty()) ImGui::TextUnformatted(lab.flipReport.c_str());
  }

  if (lab.studyJustRun) ImGui::SetNextItemOpen(true);
  if (ImGui::CollapsingHeader("Convergence under refinement")) {
    ImGui::TextWrapped("The shape above with its tessellation, in triangles, refined five times (the resolution doubling from "
                       "half its default): each scheme's RMS angle to the exact normal at interior vertices, and the order fitted to "
                       "log error against log h (order 2: the error falls fourfold as h halves). Mean and Gauss curvature are "
                       "compared with sign(H) N and sign(K) N, where |H| and |K| are at least a tenth of their largest.");
    if (ImGui::Button("run the study")) runStudy();
    if (lab.study) studyTable(*lab.study);
    if (lab.studyJustRun) ImGui::SetScrollHereY(1.0f), lab.studyJustRun = false;
  }

  if (ImGui::CollapsingHeader("View")) {
    if (ImGui::SliderFloat("UI scale (projector)", &lab.uiScale, 0.75f, 3.0f, "%.2f")) {}
    ImGui::TextDisabled("left-drag orbit, right/shift-drag pan, wheel zoom");
    ImGui::TextDisabled("double-click: orbit about that point, R: reset");
    ImGui::TextDisabled("touch: one finger orbits, two pan and pinch to zoom, a tap on the title opens or closes this panel");
    ImGui::TextDisabled("keys 1-6 schemes, W wireframe, F flat, G glyphs, H heatmap, D drag, E edge tool, T region tool");
    if (ImGui::Button("Copy link to this view")) EM_ASM(navigator.clipboard && navigator.clipboard.writeText(location.href););
  }
  lab.panelRight = open ? ImGui::GetWindowPos().x + ImGui::GetWindowSize().x : 0.0f;  // collapsed, the view takes the width
  ImGui::PopItemWidth();
  ImGui::PopTextWrapPos();
  ImGui::End();
}

void resize() {
  double cssW = 0, cssH = 0;
  emscripten_get_element_css_size("#canvas", &cssW, &cssH);
  const float ratio = float(emscripten_get_device_pixel_ratio());
  // Draw in device pixels (crisp on high-DPI screens); the UI is scaled to match.
  const int w = std::max(1, int(cssW * ratio)), h = std::max(1, int(cssH * ratio));
  if (w != lab.width || h != lab.height || ratio != lab.pixelRatio) {
    lab.width = w, lab.height = h, lab.pixelRatio = ratio;
    // Not glfwSetWindowSize: Emscripten's GLFW asks for fullscreen when the size equals the screen's.
    emscripten_set_canvas_element_size("#canvas", w, h);
  }
}

// The UI drawn at `scale` canvas pixels per CSS pixel (projector setting × device pixel ratio): the
// font rasterised at that size and the style's sizes scaled with it, where scaling a 13-pixel
// atlas up blurred the text on high-DPI screens and projectors. The atlas is rebuilt only when the
// scale passes an eighth (a slider drag rebuilds it a few times, not every frame); FontGlobalScale
// covers the rest. Between ImGui_ImplOpenGL3_NewFrame (the GL objects exist) and ImGui::NewFrame.
void applyUiScale(float scale) {
  static float atlasScale = 0.0f;
  const float steps = std::max(1.0f, std::round(scale * 8.0f)) / 8.0f;
  ImGuiIO& io = ImGui::GetIO();
  if (steps != atlasScale) {
    atlasScale = steps;
    io.Fonts->Clear();
    ImFontConfig font;
    font.SizePixels = 13.0f * steps;  // ProggyClean's own size, 13 pixels, times the scale
    io.Fonts->AddFontDefault(&font);
    ImGui_ImplOpenGL3_DestroyFontsTexture();
    ImGui_ImplOpenGL3_CreateFontsTexture();
    ImGuiStyle style;
    ImGui::StyleColorsDark(&style);
    style.ScaleAllSizes(steps);
    ImGui::GetStyle() = style;
  }
  io.FontGlobalScale = scale / atlasScale;
}

void frame() {
  glfwPollEvents();
  resize();
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::GetIO().DisplaySize = ImVec2(float(lab.width), float(lab.height));  // canvas pixels, as GLFW reports the mouse
  ImGui::GetIO().DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
  applyUiScale(uiPixels());
  ImGui::NewFrame();
  // Out of memory in a frame, what it edits is whole (edits allocate before they change anything, or
  // recover); what it draws is cut short: the panel's open windows closed, the arrows and the link
  // as on the last frame.
  try {
    handleInput();
    panel();
    hoverTooltip();
    if (lab.attributesDirty) unlessOutOfMemory("to colour the mesh", updateAttributes);
    else if (lab.statisticsDirty) unlessOutOfMemory("for the statistics", [] { updateStatistics(); });
    if (lab.glyphsDirty && lab.glyphs && !unlessOutOfMemory("for the glyphs", updateGlyphs)) lab.glyphs = false;  // built when shown
    updateDragDemo();
    cotanLabels();
  } catch (const std::bad_alloc&) {
    ImGui::ErrorCheckEndFrameRecover(nullptr);
    lab.error = "not enough memory to draw everything";
  }

  ImGui::Render();
  glViewport(0, 0, lab.width, lab.height);
  glClearColor(0.96f, 0.96f, 0.97f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  DrawSettings s;
  s.flat = lab.flat, s.wireframe = lab.wireframe, s.heatmap = lab.heatmap, s.glyphs = lab.glyphs;
  s.glyphLength = float(lab.glyphLength * lab.meanEdge);
  s.heatRange = glm::vec2(0.0f, lab.heatMax);
  const Viewport vp = viewport();
  glViewport(GLint(vp.x0), 0, GLsizei(vp.width), GLsizei(vp.height));
  lab.renderer.draw(lab.camera.view(), lab.camera.projection(vp.aspect()), s);
  glViewport(0, 0, lab.width, lab.height);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  ++lab.frame;

  unlessOutOfMemory("to update the link", [] {
    std::string hash = hashState();
    if (hash == lab.lastHash) return;
    EM_ASM({ history.replaceState(null, "", UTF8ToString($0)); }, hash.c_str());
    lab.lastHash = std::move(hash);
  });
  if (!lab.readyReported) {
    lab.readyReported = true;
    EM_ASM(window.normalsLab && window.normalsLab._resolveReady(););
  }
}

std::string number(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", std::isfinite(x) ? x : 0.0);
  return buf;
}
std::string vec(const Vec3& v) { return "[" + number(v.x) + "," + number(v.y) + "," + number(v.z) + "]"; }

// {"scheme": value(s), ...} over every scheme, value(s) a JSON value.
template <class F>
std::string perScheme(F&& value) {
  std::string out = "{";
  for (std::size_t s = 0; s < ddg::kSchemeCount; ++s) out += (s ? ",\"" : "\"") + std::string(ddg::schemeId(ddg::kSchemes[s])) + "\":" + value(s);
  return out + "}";
}

// The last retriangulation's largest normal movement per scheme, as {"scheme": degrees, ...}.
std::string moved(const std::array<double, ddg::kSchemeCount>& degrees) {
  return perScheme([&](std::size_t s) { return number(degrees[s]); });
}

std::string jsonEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\', out += c;
    else if (static_cast<unsigned char>(c) < 0x20) out += ' ';
    else out += c;
  }
  return out;
}

}  // namespace

// The last study as JSON: {shape, tessellation, levels: [{resolution, vertices, faces, h, rms:
// {scheme: degrees or null where no vertex was compared}}], order: {scheme: fitted order or null}}.
std::string studyJson(const ddg::Study& study) {
  std::string levels;
  for (const auto& level : study.levels)
    levels += (levels.empty() ? "{" : ",{") + std::string("\"resolution\":") + std::to_string(level.resolution) + ",\"vertices\":" + std::to_string(level.vertices) +
              ",\"faces\":" + std::to_string(level.faces) + ",\"h\":" + number(level.meanEdge) + ",\"rms\":" +
              perScheme([&](std::size_t s) { return level.error[s].count > 0 ? number(level.error[s].rms) : std::string("null"); }) + "}";
  return "{\"shape\":\"" + jsonEscape(study.shape) + "\",\"tessellation\":\"" + std::string(ddg::tessellationId(study.tessellation)) + "\",\"levels\":[" + levels +
         "],\"order\":" + perScheme([&](std::size_t s) { return std::isfinite(study.order[s]) ? number(study.order[s]) : std::string("null"); }) + "}";
}

extern "C" {

//! Loads OBJ bytes, which it takes (allocated by malloc) and frees once read; returns null on
//! success, else the located error (the previous mesh stays).
EMSCRIPTEN_KEEPALIVE const char* nl_load_obj(char* bytes, int length, const char* name, int shipped) {
  static std::string message;
  std::unique_ptr<char, void (*)(void*)> owned(bytes, std::free);
  try {
    ddg::ObjReadReport report;
    const double t0 = emscripten_get_now();
    ddg::SurfaceMesh m = ddg::readObjFromBuffer(std::string_view(bytes, std::size_t(length)), name, &report);
    lab.parseMs = emscripten_get_now() - t0;
    // A shipped mesh is named in a link by its name (file:NAME), a file opened from disk by its
    // fingerprint and name too: a link can only wait for it.
    std::string id = shipped ? "file:" + std::string(name) : fileOpenedId(std::string_view(bytes, std::size_t(length)), name);
    // The file freed before the mesh is set up, whose arrays can then reuse its memory.
    owned.reset();
    const std::optional<Lab::AwaitedFile> awaited = lab.awaited;
    setMesh(std::move(m), std::move(id), std::nullopt);
    lab.error.clear();
    lab.warning.clear();
    for (const auto& w : report.warnings) lab.warning += "warning: " + w + "\n";
    if (awaited && !shipped) {  // the file a link waits for, or another
      const bool same = awaited->fingerprint.empty() ? awaited->name == name : fileOpenedOf(lab.meshId).first == awaited->fingerprint;
      if (same) unlessOutOfMemory("to replay the link's edits", [&] { replayEdits(awaited->edits); });
      else if (!awaited->edits.empty())
        lab.warning += std::string(name) + " is not the file the link was made with (" + awaited->name + (awaited->name == name ? ", other contents" : "") +
                       "): its " + std::to_string(awaited->edits.size()) + " edits were not replayed\n";
    }
    return nullptr;
  } catch (const ddg::InputError& e) {
    message = e.what();
  } catch (const std::bad_alloc&) {
    message = std::string(name) + ": not enough memory to load this mesh";
  } catch (const std::exception& e) {
    message = std::string(name) + ": " + e.what();
  }
  lab.error = message;
  return message.c_str();
}

//! Times the normals of the mesh shown, as `normals-lab bench` does, on one thread or on up to the
//! pass's (passThreads): its JSON object, or null with no mesh or when it runs out of memory (said
//! in the panel). The mesh and its normals end as they began.
EMSCRIPTEN_KEEPALIVE const char* nl_bench(int repeat, int threads) {
  static std::string json;
  if (!lab.mesh) return nullptr;
  try {
    json = ddg::benchJson(*lab.mesh, std::clamp(unsigned(std::max(threads, 1)), 1u, passThreads()), std::clamp(repeat, 1, 1000), lab.workspace, lab.normals);
    return json.c_str();
  } catch (const std::bad_alloc&) {
    lab.error = "bench: not enough memory to time this mesh";
  }
  return nullptr;
}

//! A pinch over the view: closer by the ratio of the fingers' spread to the last (the page's glue
//! makes two-finger touches into it; over the panel it does nothing).
EMSCRIPTEN_KEEPALIVE void nl_pinch(double spread) {
  if (spread > 0.0 && std::isfinite(spread) && !ImGui::GetIO().WantCaptureMouse) lab.camera.dolly(float(spread));
}

//! Makes the n-th C++ allocation from now on (0: the next) throw std::bad_alloc, once; -1: none.
EMSCRIPTEN_KEEPALIVE void nl_fail_allocation(int n) { ddg::failAllocations(n, 1); }

//! Sets the glyphs' length, in mean edge lengths (clamped to the slider's range).
EMSCRIPTEN_KEEPALIVE void nl_set_glyph_length(double edges) { lab.glyphLength = clampedOr(edges, kGlyphLength.lo, kGlyphLength.hi, lab.glyphLength); }

//! Selects a scheme by CLI id; returns 0 for an unknown id.
EMSCRIPTEN_KEEPALIVE int nl_set_scheme(const char* id) {
  const auto s = ddg::schemeFromId(id);
  if (!s) return 0;
  selectScheme(int(*s));
  return 1;
}

//! Shows an error the page found (a file too large, a failed fetch) where the core's errors show.
EMSCRIPTEN_KEEPALIVE void nl_report_error(const char* message) {
  try {
    lab.error = message;
  } catch (const std::bad_alloc&) {
    lab.error.clear();  // no memory for the words: at least no stale message, and nothing thrown into the page
  }
}

//! The names of the shipped meshes, one per line.
EMSCRIPTEN_KEEPALIVE void nl_set_shipped(const char* names) { unlessOutOfMemory("to list the teaching set", [&] { lab.shipped = split(names, '\n'); }); }

//! Loads a procedural shape by id (e.g. "cube:2:random-flips:1"); returns 0 for an unknown id.
EMSCRIPTEN_KEEPALIVE int nl_load_shape(const char* id) {
  bool loaded = false;
  unlessOutOfMemory("to open the shape", [&] { loaded = loadMeshId(id); });
  return loaded ? 1 : 0;
}

//! Applies a link's state (location.hash, "#mesh=…&scheme=…"): the page calls it when the hash
//! changes (the app's own updates of it do not fire the event). The next frame writes the hash of
//! what is shown, even where that is the state before (a link that did not apply: else the address
//! bar kept its text, a "nan" with it).
EMSCRIPTEN_KEEPALIVE void nl_apply_hash(const char* hash) {
  unlessOutOfMemory("to open the link", [&] { applyHash(hash); });
  lab.lastHash.clear();
}

//! Replays the edits of a link ("+flips:3:20+flip:5-9…") on the mesh shown: 1 when all applied.
EMSCRIPTEN_KEEPALIVE int nl_replay_edits(const char* edits) {
  bool replayed = false;
  unlessOutOfMemory("to replay the link's edits", [&] {
    auto parts = split(edits, '+');
    replayed = lab.mesh && !parts.empty() && replayEdits(std::vector<std::string>(parts.begin() + 1, parts.end()));
  });
  return replayed ? 1 : 0;
}

//! Canvas position (device pixels) of vertex i and whether it is visible: [x, y, visible].
EMSCRIPTEN_KEEPALIVE const double* nl_vertex_screen(int i) {
  static double out[3];
  out[0] = out[1] = out[2] = 0.0;
  if (lab.mesh && i >= 0 && Index(i) < lab.mesh->nVertices())
    if (const auto p = screenPosition(Index(i))) out[0] = p->x, out[1] = p->y, out[2] = 1.0;
  return out;
}

//! Position of vertex i and whether there is such a vertex: [x, y, z, exists].
EMSCRIPTEN_KEEPALIVE const double* nl_vertex_position(int i) {
  static double out[4];
  const bool exists = lab.mesh && i >= 0 && Index(i) < lab.mesh->nVertices();
  const Vec3 p = exists ? lab.mesh->position(Index(i)) : Vec3(0.0);
  out[0] = p.x, out[1] = p.y, out[2] = p.z, out[3] = exists ? 1.0 : 0.0;
  return out;
}

//! The vertices of face f (nFaceVertices(f) of them), or none for a face that does not exist.
EMSCRIPTEN_KEEPALIVE const Index* nl_face_vertices(int f) {
  return lab.mesh && f >= 0 && Index(f) < lab.mesh->nFaces() ? lab.mesh->faceVertices().data() + lab.mesh->faceStart()[Index(f)] : nullptr;
}
EMSCRIPTEN_KEEPALIVE int nl_face_degree(int f) { return lab.mesh && f >= 0 && Index(f) < lab.mesh->nFaces() ? int(lab.mesh->faceDegree(Index(f))) : 0; }

//! Normal of vertex i under the scheme with CLI id `scheme`: [x, y, z, defined].
EMSCRIPTEN_KEEPALIVE const double* nl_vertex_normal(int i, const char* scheme) {
  static double out[4];
  out[0] = out[1] = out[2] = out[3] = 0.0;
  const auto s = ddg::schemeFromId(scheme);
  if (lab.mesh && s && i >= 0 && Index(i) < lab.mesh->nVertices())
    if (const auto n = lab.normals[std::size_t(*s)].at(Index(i))) out[0] = n->x, out[1] = n->y, out[2] = n->z, out[3] = 1.0;
  return out;
}

//! Moves vertex i to (x, y, z) as a step of a drag does, undoable (Ctrl+Z); 1 when it moved, 0 when
//! not (no such vertex, a coordinate not finite, out of memory: said in the panel).
EMSCRIPTEN_KEEPALIVE int nl_move_vertex(int i, double x, double y, double z) {
  if (!lab.mesh || i < 0 || Index(i) >= lab.mesh->nVertices()) return 0;
  return moveVertexRecorded(Index(i), Vec3(x, y, z)) ? 1 : 0;
}

//! Flips up to `count` random edges (seeded), no vertex moving; returns how many were flipped.
EMSCRIPTEN_KEEPALIVE int nl_flip_edges(int seed, int count) { return flipEdges(std::uint64_t(std::max(seed, 0)), std::size_t(std::max(count, 0))); }

//! Retriangulates the faces within `rings` rings of face `face` (0-based), Delaunay (mode 0) or by
//! random flips (mode 1); returns [polygons split, edges flipped], or [-1, -1] for a bad face.
EMSCRIPTEN_KEEPALIVE const double* nl_retriangulate_region(int face, int rings, int mode) {
  static double out[2];
  out[0] = out[1] = -1;
  if (!lab.mesh || face < 0 || Index(face) >= lab.mesh->nFaces()) return out;
  out[0] = out[1] = 0;  // and so out of memory (said in the panel)
  unlessOutOfMemory("to retriangulate", [&] {
    const auto r = retriangulateRegionAround(Index(face), std::clamp(rings, 0, 64), mode == 0 ? ddg::RegionTriangulation::Delaunay : ddg::RegionTriangulation::Random,
                                             std::uint64_t(lab.flipSeed++));
    out[0] = double(r.polygonsSplit), out[1] = double(r.flips);
  });
  return out;
}

//! Canvas position (device pixels) of Exercise 2.1's q: [x, y, visible].
EMSCRIPTEN_KEEPALIVE const double* nl_scene_q_screen() {
  static double out[3];
  out[0] = out[1] = out[2] = 0.0;
  if (lab.mesh && polygonScene())
    if (const auto p = project(sceneQPoint())) out[0] = p->x, out[1] = p->y, out[2] = 1.0;
  return out;
}

//! Runs the convergence study of the panel's shape and tessellation (as its button does): the
//! study as JSON (studyJson), or null out of memory.
EMSCRIPTEN_KEEPALIVE const char* nl_study() {
  static std::string json;
  if (!runStudy() || !unlessOutOfMemory("for the convergence study", [] { json = studyJson(*lab.study); })) return nullptr;
  return json.c_str();
}

//! The state that matters, as JSON.
EMSCRIPTEN_KEEPALIVE const char* nl_state() {
  static std::string json;
  const ImGuiWindow* drawn = panelWindow();
  char stats[320];
  std::snprintf(stats, sizeof stats, "{\"a\":\"%s\",\"b\":\"%s\",\"mean\":%.17g,\"rms\":%.17g,\"p95\":%.17g,\"max\":%.17g,\"count\":%zu,\"undefined\":%zu}",
                lab.heatA == kExact ? "exact" : std::string(ddg::schemeId(ddg::Scheme(lab.heatA))).c_str(),
                lab.heatB == kExact ? "exact" : std::string(ddg::schemeId(ddg::Scheme(lab.heatB))).c_str(), lab.stats.mean, lab.stats.rms, lab.stats.p95,
                lab.stats.max, lab.stats.count, lab.stats.undefined);
  std::string polygonJson;
  if (lab.mesh && polygonScene()) {
    const SignedAreas areas = exerciseSignedAreas();
    polygonJson = ",\"sceneQ\":[" + number(lab.sceneQ.x) + "," + number(lab.sceneQ.y) + "],\"signedAreaSum\":" + number(areas.sum) +
                  ",\"polygonArea\":" + number(areas.area);
  }
  json = "{\"mesh\":\"" + jsonEscape(lab.meshId) + "\",\"label\":\"" + jsonEscape(lab.mesh ? meshLabel() : std::string()) + "\",\"generate\":\"" + panelShapeId() + "\",\"vertices\":" + std::to_string(lab.mesh ? lab.mesh->nVertices() : 0) +
         ",\"faces\":" + std::to_string(lab.mesh ? lab.mesh->nFaces() : 0) + ",\"scheme\":\"" + std::string(ddg::schemeId(ddg::Scheme(lab.scheme))) +
         "\",\"wireframe\":" + (lab.wireframe ? "true" : "false") + ",\"flat\":" + (lab.flat ? "true" : "false") + ",\"glyphs\":" + (lab.glyphs ? "true" : "false") +
         ",\"heatmap\":" + (lab.heatmap ? "true" : "false") + ",\"hoverVertex\":" + (lab.hoverVertex < 0 ? std::string("null") : std::to_string(lab.hoverVertex)) + ",\"hoverWidth\":" + number(lab.hoverWidth) +
         ",\"stats\":" + stats + ",\"undefined\":" +
         std::to_string(lab.mesh ? lab.normals[std::size_t(lab.scheme)].countUndefined() : 0) + ",\"frame\":" + std::to_string(lab.frame) +
         ",\"error\":\"" + jsonEscape(lab.error) + "\",\"warning\":\"" + jsonEscape(lab.warning) + "\",\"awaiting\":" +
         (lab.awaited ? "{\"name\":\"" + jsonEscape(lab.awaited->name) + "\",\"edits\":" + std::to_string(lab.awaited->edits.size()) + "}" : std::string("null")) + ",\"tool\":\"" + (lab.dragTool ? "drag" : lab.edgeTool ? "edge" : lab.regionTool ? "region" : "orbit") + "\",\"alongNormal\":" + (lab.alongNormal ? "true" : "false") + ",\"area\":" + number(lab.totals.area) +
         ",\"volume\":" + number(lab.totals.volume) + ",\"dragVertex\":" + (lab.dragVertex < 0 ? std::string("null") : std::to_string(lab.dragVertex)) +
         ",\"areaGradient\":" + vec(lab.areaGradient) + ",\"areaGradientFD\":" + vec(lab.areaGradientFD) + ",\"volumeGradient\":" + vec(lab.volumeGradient) + ",\"uiScale\":" + number(lab.uiScale) + ",\"panelOpen\":" + (drawn && !drawn->Collapsed ? "true" : "false") + ",\"panelScroll\":" + number(drawn ? drawn->Scroll.y : 0.0) + ",\"fontPixels\":" + number(ImGui::GetIO().Fonts->Fonts.empty() ? 0.0 : ImGui::GetIO().Fonts->Fonts[0]->FontSize) + ",\"fontScale\":" + number(ImGui::GetIO().FontGlobalScale) + ",\"moved\":" + moved(lab.movedMax) + ",\"movedMean\":" + moved(lab.movedMean) + ",\"recomputeMs\":" + number(lab.recomputeMs) + ",\"recomputeThreads\":" + std::to_string(lab.recomputeThreads) + ",\"passThreads\":" + std::to_string(passThreads()) + ",\"fineClock\":" + (fineClock() ? "true" : "false") + ",\"glyphMs\":" + number(lab.glyphMs) + ",\"glyphLength\":" + number(lab.glyphLength) + ",\"glyphBuilds\":" + std::to_string(lab.glyphBuilds) + ",\"edgeListUploads\":" + std::to_string(lab.renderer.edgeListUploads()) + ",\"meshesShown\":" + std::to_string(lab.meshesShown) + ",\"parseMs\":" + number(lab.parseMs) + ",\"setupMs\":" + number(lab.setupMs) +
         ",\"bvhMs\":" + number(lab.bvhMs) + ",\"moveMs\":" + (lab.moveMs < 0.0 ? "null" : number(lab.moveMs)) + ",\"localUpdateMs\":" + (lab.localUpdateMs < 0.0 ? "null" : number(lab.localUpdateMs)) + ",\"editMs\":" + (lab.editMs < 0.0 ? "null" : number(lab.editMs)) + ",\"editVertices\":" + std::to_string(lab.editVertices) + ",\"vectorArea\":" + vec(lab.totals.vectorArea) + ",\"scene\":" +
         (lab.scene < 0 ? std::string("null") : "\"" + std::string(kScenes[lab.scene].id) + "\"") + polygonJson + "}";
  return json.c_str();
}

}  // extern "C"

EM_BOOL onWheel(int, const EmscriptenWheelEvent* e, void*) {
  const double perNotch = e->deltaMode == DOM_DELTA_PIXEL ? 100.0 : e->deltaMode == DOM_DELTA_LINE ? 3.0 : 1.0;
  ImGui::GetIO().MouseWheel -= float(e->deltaY / perNotch), ImGui::GetIO().MouseWheelH -= float(e->deltaX / perNotch);
  return EM_TRUE;  // the page does not scroll or zoom
}

int main() {
  if (!glfwInit()) return 1;
  glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_ES_API);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 0);
  lab.window = glfwCreateWindow(1280, 800, "Normals Lab", nullptr, nullptr);
  if (!lab.window) return 1;
  glfwMakeContextCurrent(lab.window);
  // Installed before ImGui's, which chain to them.
  glfwSetMouseButtonCallback(lab.window, [](GLFWwindow* window, int button, int action, int) {
    if (button != GLFW_MOUSE_BUTTON_LEFT || action != GLFW_PRESS) return;
    double x = 0, y = 0;
    glfwGetCursorPos(window, &x, &y);
    const double now = emscripten_get_now();
    if (now - lab.lastClickTime < 400.0 && std::abs(x - lab.lastClickX) < 6 && std::abs(y - lab.lastClickY) < 6) lab.doubleClicked = true;
    lab.lastClickTime = now, lab.lastClickX = x, lab.lastClickY = y;
  });
  glfwSetKeyCallback(lab.window, [](GLFWwindow*, int key, int, int action, int mods) {
    if (action == GLFW_PRESS) lab.keyPresses.emplace_back(key, mods);
  });
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // state lives in the URL, not in local storage
  ImGui::GetIO().ConfigWindowsMoveFromTitleBarOnly = true;  // dragging the panel's background scrolls it
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForOpenGL(lab.window, true);
  // Emscripten's GLFW hands on the browser's raw wheel delta (100 per notch in pixels, 3 in lines, and
  // down positive): the wheel is read here instead, in notches, up positive, as GLFW does natively.
  glfwSetScrollCallback(lab.window, nullptr);
  emscripten_set_wheel_callback("#canvas", nullptr, true, onWheel);
  ImGui_ImplOpenGL3_Init("#version 300 es");
  if (!lab.renderer.init()) return 1;
  char* hash = emscripten_run_script_string("location.hash");
  applyHash(hash ? hash : "");
  emscripten_set_main_loop(frame, 0, true);
  return 0;
}
