// The whole-mesh pass of the normals: the polygon pass, and the triangle kernel's on one thread or
// several, each owning runs of vertices, to the same bits on any number of threads.

#include <exception>
#include <thread>
#include <vector>
#ifdef __EMSCRIPTEN_PTHREADS__
#include <pthread.h>

#include <cerrno>
#include <functional>
#include <memory>
#include <system_error>

// Emscripten's runtime (threading.h), declared here: the core includes no platform header.
extern "C" void emscripten_current_thread_process_queued_calls(void);
#endif

#include "normals_kernel.h"

namespace ddg {

using namespace kernel;

namespace {
// The polygon-mesh pass for the schemes in `mask`: one pass over the faces scattering every corner's
// terms into the workspace's sums, then one normalisation per vertex.
void polygonNormalsInto(const SurfaceMesh& mesh, unsigned mask, NormalsWorkspace& ws,
                        std::array<VertexNormals, kSchemeCount>& out) {
  const Index nV = mesh.nVertices();
  auto& sum = ws.sum;
  auto& magnitude = ws.magnitude;
  for (std::size_t s = 0; s < kSchemeCount; ++s)
    if (mask & bit(s)) sum[s].assign(nV, Vec3(0.0)), magnitude[s].assign(nV, 0.0);
  const Index* fv = mesh.faceVertices().data();
  for (Index f = 0; f < mesh.nFaces(); ++f) {
    const FaceFrame frame = faceFrame(mesh, f);
    if (frame.degenerate) continue;
    for (Index h = mesh.faceStart()[f]; h < mesh.faceStart()[f + 1]; ++h) {
      const CornerTerms corner = polygonCornerTermsAt(mesh, h, frame, mask);
      for (std::size_t s = 0; s < kSchemeCount; ++s)
        if (mask & bit(s)) sum[s][fv[h]] += corner.term[s], magnitude[s][fv[h]] += corner.magnitude[s];
    }
  }
  const NormalsView view(out, 0);
  for (std::size_t s = 0; s < kSchemeCount; ++s)
    if (mask & bit(s))
      for (Index v = 0; v < nV; ++v) view.set(s, v, unitOrUndefined(sum[s][v], magnitude[s][v]));
}

// Where thread t's share of n items begins (share t runs to shareStart(n, t + 1, threads)).
Index shareStart(Index n, unsigned t, unsigned threads) { return Index(std::uint64_t(n) * t / threads); }

// The share holding item i: floor(i · threads / n), or the next one where the shares' rounding down
// starts that one at or before i.
unsigned shareOf(Index n, Index i, unsigned threads) {
  unsigned t = unsigned(std::uint64_t(i) * threads / n);
  if (t + 1 < threads && shareStart(n, t + 1, threads) <= i) ++t;
  return t;
}

#ifdef __EMSCRIPTEN_PTHREADS__
// The threads of a pass, started as pthreads: on the browser's main thread a join cannot block, so
// Emscripten spins there, and pthread_join warns ("Blocking on the main thread is very dangerous").
// The same spin on pthread_tryjoin_np, serving the calls workers proxy to this thread as
// Emscripten's own wait does, joins them without the warning.
class PassThreads {
public:
  explicit PassThreads(unsigned n) { ids_.reserve(n); }
  PassThreads(const PassThreads&) = delete;
  PassThreads& operator=(const PassThreads&) = delete;
  ~PassThreads() {
    for (pthread_t id : ids_)
      while (pthread_tryjoin_np(id, nullptr) == EBUSY) emscripten_current_thread_process_queued_calls();
  }
  template <class G>
  void start(G g) {
    auto task = std::make_unique<std::function<void()>>(std::move(g));
    pthread_t id;
    if (const int error = pthread_create(&id, nullptr, &run, task.get()))
      throw std::system_error(error, std::generic_category(), "cannot start a thread of the pass");
    task.release();
    ids_.push_back(id);  // reserved: does not throw
  }

private:
  static void* run(void* task) {
    std::unique_ptr<std::function<void()>>(static_cast<std::function<void()>*>(task))->operator()();
    return nullptr;
  }
  std::vector<pthread_t> ids_;
};
#else
// The threads of a pass, joined as they are destroyed.
class PassThreads {
public:
  explicit PassThreads(unsigned n) { threads_.reserve(n); }
  ~PassThreads() {
    for (auto& thread : threads_) thread.join();
  }
  template <class G>
  void start(G g) {
    threads_.emplace_back(std::move(g));
  }

private:
  std::vector<std::thread> threads_;
};
#endif

// Runs f(0), …, f(count − 1) at once, f(0) on the calling thread; rethrows what one of them threw
// (std::bad_alloc, say) once all have ended, as it does a failure to start a thread: an exception
// left in a thread, or a thread left running, would end the program.
template <class F>
void onThreads(unsigned count, const F& f) {
  if (count == 1) return f(0);  // allocating nothing (the speed report's recovery counts on it)
  std::vector<std::exception_ptr> failure(count);
  auto run = [&](unsigned t) {
    try {
      f(t);
    } catch (...) {
      failure[t] = std::current_exception();
    }
  };
  {
    PassThreads pool(count - 1);
    for (unsigned t = 1; t < count; ++t) pool.start([&run, t] { run(t); });
    run(0);
  }
  for (const auto& e : failure)
    if (e) std::rethrow_exception(e);
}

// How many threads the triangle pass takes of the `threads` asked for: below 32,768 faces per thread
// starting one costs more than it saves.
unsigned passThreads(const SurfaceMesh& mesh, unsigned threads) {
#if defined(__EMSCRIPTEN__) && !defined(__EMSCRIPTEN_PTHREADS__)
  threads = 1;  // a WASM build without pthreads has no second thread to start
#elif defined(__EMSCRIPTEN_PTHREADS__)
  threads =
      std::min(threads, unsigned(NL_WASM_THREADS));  // the workers that start with the module (src/core/CMakeLists.txt)
#endif
  return std::clamp<unsigned>(std::min<unsigned>(threads, mesh.nFaces() / 32768), 1u, 64u);
}

// The workspace's per-vertex sums, `stride` doubles a vertex and a sink slot per thread, all zero and
// starting on a cache line: a vertex's sums are 32-byte vectors, and where the array starts 16 bytes
// past a line (as large allocations do), every other one would straddle two lines. All zero between
// calls (normalizeSums clears what it reads, the sinks are cleared, growing adds zeros): no zeroing
// pass unless a pass was cut short (an exception starting a thread).
double* zeroedSums(NormalsWorkspace& ws, std::size_t stride, Index nV, unsigned threads) {
  if (!ws.sumsZero) std::fill(ws.triangleSums.begin(), ws.triangleSums.end(), 0.0);
  ws.sumsZero = false;
  ws.triangleSums.resize(stride * (std::size_t(nV) + threads) + 7);
  return ws.triangleSums.data() + (-(reinterpret_cast<std::uintptr_t>(ws.triangleSums.data()) / sizeof(double)) & 7);
}

// The faces each thread looks at, as found by each part of the vertices: [part p · threads + thread u].
using Windows = std::vector<std::pair<Index, Index>>;

// Thread t's part of what comes before the sums: its share of the faces' unit normals (for the
// Gauss-curvature term, which reads both faces' at every edge), and, where the owners are not known
// for this mesh, the owner of each run of vertices in its share of the runs and the faces each owner
// looks at for them.
void prepareShare(const SurfaceMesh& mesh, unsigned t, unsigned threads, bool faceNormals, bool ownersKnown,
                  NormalsWorkspace& ws, Windows& window) {
  const Index nV = mesh.nVertices(), nF = mesh.nFaces();
  if (faceNormals)
    for (Index f = shareStart(nF, t, threads); f < shareStart(nF, t + 1, threads); ++f) {
      const Index* v = mesh.faceVertices().data() + 3 * std::size_t(f);
      ws.faceNormals[f] = triangleFrame(mesh.position(v[0]), mesh.position(v[1]), mesh.position(v[2])).normal;
    }
  if (ownersKnown) return;
  const Index runs = (nV + kOwnerRun - 1) / kOwnerRun;
  for (Index r = shareStart(runs, t, threads); r < shareStart(runs, t + 1, threads); ++r) {
    // The run's first and last face (corners are listed in face order; a triangle's are 3f, 3f+1, 3f+2).
    Index first = nF, last = 0;
    for (Index v = r * kOwnerRun; v < std::min(nV, (r + 1) * kOwnerRun); ++v)
      if (mesh.cornersBegin(v) != mesh.cornersEnd(v))
        first = std::min(first, *mesh.cornersBegin(v) / 3), last = std::max(last, mesh.cornersEnd(v)[-1] / 3);
    const unsigned u = first < nF ? shareOf(nF, first, threads) : 0;  // a run of isolated vertices: thread 0
    ws.owner[r] = std::uint8_t(u);
    auto& [b, e] = window[std::size_t(t) * threads + u];
    if (first < nF) b = std::min(b, first), e = std::max(e, last + 1);
  }
}

// Thread t's vertices, as runs; and within its window, the runs of kBlock faces it looks at, those
// holding a corner of its vertices (on a torus the first thread's window is every face). Runs where
// every corner is its own are added as one thread adds them, asking no owner: most faces.
void listSpans(const SurfaceMesh& mesh, unsigned t, unsigned threads, const Windows& window, NormalsWorkspace& ws) {
  const Index nV = mesh.nVertices(), nF = mesh.nFaces(), runs = (nV + kOwnerRun - 1) / kOwnerRun;
  for (Index r = 0; r < runs; ++r)
    if (ws.owner[r] == t) {
      const Index b = r * kOwnerRun, e = std::min(nV, b + kOwnerRun);
      auto& spans = ws.vertexSpans[t];
      if (!spans.empty() && spans.back().second == b) spans.back().second = e;
      else
        spans.push_back({b, e});
    }
  Index b = nF, e = 0;
  for (unsigned p = 0; p < threads; ++p)
    b = std::min(b, window[std::size_t(p) * threads + t].first),
    e = std::max(e, window[std::size_t(p) * threads + t].second);
  const CornerShare share{0, 0, ws.owner.data(), std::uint8_t(t), 0};
  auto& spans = ws.faceSpans[t];
  for (Index f = b; f < e; f += kBlock) {
    const Index end = std::min(e, f + kBlock);
    bool any = false, all = true;
    for (Index g = f; g < end; ++g) {
      const Index* v = mesh.faceVertices().data() + 3 * std::size_t(g);
      any = any || share.touches(v), all = all && share.mine(v[0]) && share.mine(v[1]) && share.mine(v[2]);
    }
    if (!any) continue;
    if (!spans.empty() && spans.back().last == f && spans.back().allMine == all) spans.back().last = end;
    else
      spans.push_back({f, end, all});
  }
}

// Who owns which vertices depends on the connectivity alone: found once per mesh and thread count.
void findOwners(const SurfaceMesh& mesh, unsigned threads, bool faceNormals, NormalsWorkspace& ws) {
  const Index runs = (mesh.nVertices() + kOwnerRun - 1) / kOwnerRun;
  ws.ownersOf = 0, ws.owner.resize(runs);
  Windows window(std::size_t(threads) * threads, {mesh.nFaces(), 0});
  onThreads(threads, [&](unsigned t) { prepareShare(mesh, t, threads, faceNormals, false, ws, window); });
  ws.faceSpans.assign(threads, {}), ws.vertexSpans.assign(threads, {});
  onThreads(threads, [&](unsigned t) { listSpans(mesh, t, threads, window, ws); });
  ws.ownersOf = mesh.connectivityId(), ws.ownersThreads = threads;
}

// The whole-mesh pass for the schemes in `mask`. Every run of kOwnerRun vertices belongs to the
// thread whose share of the faces holds the run's first face; each thread adds, in face order, the
// corners of its own vertices only, over the faces from its vertices' first to their last (faces with
// corners of two threads' vertices are computed by both: few, where faces and vertices are numbered
// alike, as meshes are), then normalises its vertices (only it adds to their sums, so it need not
// wait for the others). So every vertex's sum is added in the order the per-vertex functions add it:
// the same bits on any number of threads, into one array.
void normalsOfSchemesInto(const SurfaceMesh& mesh, unsigned mask, unsigned threads, NormalsWorkspace& ws,
                          std::array<VertexNormals, kSchemeCount>& out) {
  const Index nV = mesh.nVertices(), nF = mesh.nFaces();
  // The other schemes' arrays are left as they are: clearing them would mean zeroing them on the
  // next call that asks for them, which costs as much as a scheme.
  for (std::size_t s = 0; s < kSchemeCount; ++s)
    if (mask & bit(s)) out[s].normal.resize(nV), out[s].defined.resize(nV);
  if (!mesh.isTriangleMesh()) return polygonNormalsInto(mesh, mask, ws, out);
  threads = passThreads(mesh, threads);
  const bool faceNormals = dispatched(mask) & bit(5);
  if (faceNormals) ws.faceNormals.resize(nF);
  const std::size_t stride = std::size_t(strideOf(mask));
  double* const sums = zeroedSums(ws, stride, nV, threads);
  ws.threads = threads;
  const bool ownersKnown = threads == 1 || (ws.ownersOf == mesh.connectivityId() && ws.ownersThreads == threads);
  if (!ownersKnown) findOwners(mesh, threads, faceNormals, ws);
  else if (faceNormals) {
    Windows none;
    onThreads(threads, [&](unsigned t) { prepareShare(mesh, t, threads, true, true, ws, none); });
  }
  const NormalsView view(out, 0);
  static const bool fourLanes = fourLanesPay();
  const Vec3* faceUnitNormals = faceNormals ? ws.faceNormals.data() : nullptr;
  const bool stream = std::size_t(nV) * sizeof(Vec3) * std::popcount(mask) > ws.streamNormalsAbove;
  onThreads(threads, [&](unsigned t) {
    if (threads == 1) {
      scatterTriangles(mesh, mask, CornerShare{0, nF}, sums, faceUnitNormals, fourLanes);
      return normalizeSums(mesh, mask, sums, 0, nV, view, fourLanes, stream);
    }
    for (const auto& span : ws.faceSpans[t])
      scatterTriangles(
          mesh, mask,
          CornerShare{span.first, span.last, span.allMine ? nullptr : ws.owner.data(), std::uint8_t(t), nV + t}, sums,
          faceUnitNormals, fourLanes);
    for (const auto& [b, e] : ws.vertexSpans[t]) normalizeSums(mesh, mask, sums, b, e, view, fourLanes, stream);
    std::fill_n(sums + stride * (nV + t), stride, 0.0);  // the sink
  });
  ws.sumsZero = true;
}

std::array<VertexNormals, kSchemeCount> normalsOfSchemes(const SurfaceMesh& mesh, unsigned mask) {
  NormalsWorkspace ws;
  std::array<VertexNormals, kSchemeCount> out;
  normalsOfSchemesInto(mesh, mask, 1, ws, out);
  return out;
}

unsigned maskOf(std::initializer_list<Scheme> schemes) {
  unsigned mask = 0;
  for (Scheme s : schemes) mask |= bit(std::size_t(s));
  return mask;
}
}  // namespace

std::array<VertexNormals, kSchemeCount> allVertexNormals(const SurfaceMesh& mesh) {
  return normalsOfSchemes(mesh, kAll);
}

std::array<VertexNormals, kSchemeCount> vertexNormalsOf(const SurfaceMesh& mesh,
                                                        std::initializer_list<Scheme> schemes) {
  return normalsOfSchemes(mesh, maskOf(schemes));
}

void vertexNormalsInto(const SurfaceMesh& mesh, std::initializer_list<Scheme> schemes, NormalsWorkspace& workspace,
                       std::array<VertexNormals, kSchemeCount>& out, unsigned threads) {
  normalsOfSchemesInto(mesh, maskOf(schemes), threads, workspace, out);
}

VertexNormals vertexNormals(const SurfaceMesh& mesh, Scheme s) {
  return std::move(normalsOfSchemes(mesh, bit(std::size_t(s)))[std::size_t(s)]);
}

}  // namespace ddg
