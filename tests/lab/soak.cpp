// A model-based soak of the lab: seeded random actions on an editor (shapes and scenes opened,
// hostile OBJ texts, random links, vertex drags and moves, edge flips, regions, undo and redo, schemes and
// heatmaps), checking after each that the document is whole (document_checks.h). Under ASan and
// UBSan in ctest; for a person, any seed and a duration:
//   lab_soak [--actions N] [--seconds S] [--seed K] [--trace 1]  (--trace: each action and link as it runs)
// Exits 1 at the first finding, naming the action and the seed that reproduce it.

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "document_checks.h"
#include "random.h"
#include "view.h"

#if defined(__SANITIZE_ADDRESS__)
extern "C" std::size_t
__sanitizer_get_current_allocated_bytes();  // the ASan runtime's (sanitizer/allocator_interface.h)
static std::size_t liveHeapBytes() { return __sanitizer_get_current_allocated_bytes(); }
#else
#include <malloc.h>
static std::size_t liveHeapBytes() { return mallinfo2().uordblks; }
#endif

namespace {

using lab::Change;
using lab::Index;
using lab::Vec3;

const char* const kShapes[] = {"icosphere:1",
                               "icosphere:2:random-flips:3",
                               "torus:6",
                               "torus:8:alternating:2",
                               "cylinder:8:random-flips:5",
                               "cube:2",
                               "cube:2:regular:1:quads",
                               "plane:6:jitter:4",
                               "saddle:6",
                               "bump:6:fans:1",
                               "schwarz-lantern:3",
                               "monkey-saddle:6:anisotropic:1",
                               "scene:polygon",
                               "scene:patch",
                               "scene:band",
                               "scene:triangle",
                               "scene:one-ring",
                               "scene:laplacian:1",
                               "scene:laplacian:9",
                               "scene:tetrahedra"};
const char* const kObjs[] = {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n",
                             "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n",
                             "v 0 0 0\nf 1 2 3\n",
                             "",
                             "v nan 0 0\n",
                             "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n",
                             "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 3 1 4\n"};
const char* const kNumbers[] = {"0",   "1",  "-1",     "3", "1e99", "nan", "inf", "", "abc", "99999999999999999999",
                                "0.5", "-0", "1e-320", "7"};

struct Soak {
  ddg::Random rng;
  lab::Editor editor;
  lab::View view;
  long action = 0;
  bool trace = false;

  explicit Soak(std::uint64_t seed) : rng(seed) {}
  std::size_t below(std::size_t n) { return std::min(n - 1, std::size_t(rng.uniform(0.0, double(n)))); }
  template <class T, std::size_t N>
  const T& pick(const T (&a)[N]) {
    return a[below(N)];
  }
  const lab::Document& doc() const { return editor.document(); }
  Index vertex() { return Index(below(doc().mesh().nVertices())); }

  std::string randomLink() {
    auto n = [&] { return std::string(pick(kNumbers)); };
    std::string mesh = pick(kShapes);
    for (int k = int(below(3)); k > 0; --k)
      mesh +=
          "+" + std::string(below(2) ? "flips:" + n() + ":" + n() : "move:" + n() + ":" + n() + ":" + n() + ":" + n());
    return "#mesh=" + mesh + "&scheme=" + std::string(below(2) ? "angle-weighted" : "x") + "&ha=" + n() + "&hb=" + n() +
           "&cam=" + n() + "," + n() + ",1,0,0,0&ui=" + n() + "&glen=" + n();
  }

  // Edits of the triangles and moves of vertices (kinds 3 to 7).
  void edit(std::size_t kind) {
    std::size_t flipped = 0;
    ddg::RegionReport report;
    switch (kind) {
      case 3:
        editor.flipRandomEdges(rng.next(), below(20), flipped,
                               below(2) ? lab::FlipMode::KeepSurface : lab::FlipMode::AnyEdge);
        break;
      case 4: {
        const auto& m = doc().mesh();
        const Index h = Index(below(m.nHalfedges()));
        editor.flipEdge(m.tailVertex(h), m.tipVertex(h));
        break;
      }
      case 5:
        editor.retriangulateRegion(Index(below(doc().mesh().nFaces())), int(below(4)),
                                   below(2) ? ddg::RegionTriangulation::Delaunay : ddg::RegionTriangulation::Random,
                                   rng.next(), report);
        break;
      case 6: {
        const Index v = vertex();
        editor.move(
            v, doc().mesh().position(v) + Vec3(rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1)));
        break;
      }
      default: {  // a drag of a few steps
        const Index v = vertex();
        if (!editor.beginDrag(v)) break;
        for (int k = int(below(5)); k >= 0; --k)
          editor.dragTo(v, doc().mesh().position(v) + Vec3(rng.uniform(-0.05, 0.05), 0.0, rng.uniform(-0.05, 0.05)));
        editor.endDrag();
        break;
      }
    }
  }

  void step() {
    Change change;
    const std::size_t kind = below(12);
    if (trace) std::printf("%ld: action %zu on %s\n", action, kind, lab::formatMeshId(doc().id()).c_str());
    switch (kind) {
      case 0:
        editor.open(pick(kShapes), change);
        break;
      case 1:
        editor.loadObj(pick(kObjs), "soak.obj", below(2) == 0, {}, change);
        break;
      case 2: {
        const std::string link = randomLink();
        if (trace) std::printf("  %s\n", link.c_str());
        lab::openLink(link, editor, view);
        break;
      }
      case 3:
      case 4:
      case 5:
      case 6:
      case 7:
        edit(kind);
        break;
      case 8:
        undoRedo();
        break;
      case 9:
        view.scheme = ddg::kSchemes[below(ddg::kSchemeCount)];
        break;
      case 10:
        view.heat.b = below(2) && doc().exact() ? lab::HeatTarget::exact()
                                                : lab::HeatTarget{ddg::kSchemes[below(ddg::kSchemeCount)]};
        break;
      default:
        editor.move(vertex(), Vec3(NAN, 0.0, 0.0));
        break;  // refused: not finite
    }
    view.follow(change, doc());
    view.heat.fit(doc());
    view.heat.update(doc());
  }

  // An undo, and half the time a redo at once, which must bring back the identical id and mesh (or
  // a redo alone, of what an earlier undo left).
  void undoRedo() {
    Change change;
    if (below(4) == 0) {
      editor.redo(change);
      return;
    }
    const std::string id = lab::formatMeshId(doc().id());
    const auto faces = doc().mesh().faceVertices();
    const auto positions = doc().mesh().positions();
    if (!editor.undo(change) || below(2)) return;
    if (!editor.redo(change)) finding = "an edit undone could not be redone: " + editor.messages.error;
    else if (lab::formatMeshId(doc().id()) != id || doc().mesh().faceVertices() != faces ||
             doc().mesh().positions() != positions)
      finding = "undo then redo did not bring back " + id + ": " + lab::formatMeshId(doc().id());
  }

  std::string finding;  // of the last action itself

  // The document is whole; every 25th action its id reopens to it too (a replay of its edits).
  std::string check() {
    if (!finding.empty()) return finding;
    std::string d = action % 25 == 0 ? lab::test::documentDifference(doc()) : lab::test::normalsDifference(doc());
    const std::string link = lab::formatLink(lab::linkOf(editor, view));
    if (d.empty() && (link.find("nan") != std::string::npos || link.find("inf") != std::string::npos))
      d = "the link holds a NaN or an infinity: " + link;
    return d;
  }
};

}  // namespace

int main(int argc, char** argv) {
  long actions = 100000;
  double seconds = 0.0;
  std::uint64_t seed = 1;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--actions") actions = std::strtol(argv[i + 1], nullptr, 10);
    else if (flag == "--seconds")
      seconds = std::strtod(argv[i + 1], nullptr), actions = -1;
    else if (flag == "--seed")
      seed = std::strtoull(argv[i + 1], nullptr, 10);
  }
  Soak soak(seed);
  for (int i = 1; i + 1 < argc; i += 2) soak.trace = soak.trace || std::string(argv[i]) == "--trace";
  Change change;
  soak.editor.open(lab::kDefaultMesh, change);
  const auto start = std::chrono::steady_clock::now();
  std::size_t peakEarly = 0, peak = 0;
  for (;; ++soak.action) {
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (actions >= 0 ? soak.action >= actions : elapsed >= seconds) break;
    soak.step();
    if (const std::string d = soak.check(); !d.empty()) {
      std::printf("lab_soak: action %ld (--seed %llu): %s\n", soak.action, static_cast<unsigned long long>(seed),
                  d.c_str());
      return 1;
    }
    peak = std::max(peak, liveHeapBytes());
    if (soak.action < 1000) peakEarly = peak;
  }
  std::printf("lab_soak: %ld actions (--seed %llu), peak live heap %.1f MB, %.1f MB in the first 1,000\n", soak.action,
              static_cast<unsigned long long>(seed), double(peak) / 1e6, double(peakEarly) / 1e6);
  if (soak.action >= 1000 && double(peak) > 1.5 * double(peakEarly)) {
    std::printf("lab_soak: the live heap grew more than 1.5 times after the first 1,000 actions\n");
    return 1;
  }
  return 0;
}
