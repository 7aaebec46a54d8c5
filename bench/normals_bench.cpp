// Google Benchmark suite: the plain-loop floor, each scheme, the five in one call and the six (the
// five and Gauss curvature, as the app recomputes them), one and two threads, a local update, on a
// 1,310,720-face icosphere and a 1,048,576-face torus; and, where Debian's libopenmesh-dev is
// installed, OpenMesh 9 on the same meshes, and where libigl's headers and Eigen are (bench/
// CMakeLists.txt), libigl's per_vertex_normals. Each case reports `x_floor`, its median time over the
// plain loop's, the two called in turn (the machines are noisy: ratios travel better than
// milliseconds), and the five in one call `x_openmesh` and `x_libigl`, over OpenMesh's and libigl's
// cheapest (libigl on one thread, on its fastest layout). Also the OBJ reader
// on the icosphere, the app's picking hierarchy (its build, and one cast), and a mesh's build after
// edge flips. Run
// build/native/bin/normals_bench.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <map>
#include <sstream>

#include <glm/geometric.hpp>

#include "bench.h"
#include "normals.h"
#include "obj_io.h"
#include "plain_loop.h"
#include "random.h"
#include "ray_cast.h"
#include "shapes.h"
#include "surfaces.h"
#include "tessellation.h"

#ifdef NL_HAVE_OPENMESH
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#endif
#ifdef NL_HAVE_LIBIGL
#include <cstdlib>

#include <igl/per_face_normals.h>
#include <igl/per_vertex_normals.h>
#include <Eigen/Core>
#endif

namespace {

const ddg::SurfaceMesh& mesh(int which) {
  static const ddg::SurfaceMesh icosphere{ddg::icosphere(8)};  // 1,310,720 faces
  static const ddg::SurfaceMesh torus{
      ddg::makeShape("torus", {512, ddg::Tessellation::Regular, 1}).soup};  // 2·512² triangles
  return which == 0 ? icosphere : torus;
}

// The floor: an indexed face loop summing raw cross products into the vertices (no normalisation).
void plainLoop(const ddg::SurfaceMesh& m, std::vector<ddg::Vec3>& raw) {
  ddg::plainLoopSums(m, raw);
  benchmark::DoNotOptimize(raw.data());
}

template <class F>
double msOf(F&& fn) {
  const auto t0 = std::chrono::steady_clock::now();
  fn();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// A case to compare against, run between the iterations of the one measured (its time not counted).
struct Reference {
  const char* counter;  // reported as the measured case's median over the reference's
  std::function<void()> run;
};

// Times the loop body by hand, and after each call, with the timer paused, the plain loop and any
// other reference: `x_floor` is the ratio of their medians, over calls that alternate, so that the
// machine slowing down or speeding up for a while (a neighbour taking the memory bus or a core)
// weighs on both alike.
template <class F>
void measure(benchmark::State& state, int which, F&& body, std::vector<Reference> references = {}) {
  const auto& m = mesh(which);
  std::vector<ddg::Vec3> raw(m.nVertices());
  references.insert(references.begin(), Reference{"x_floor", [&] { plainLoop(m, raw); }});
  body();  // warm: the first call allocates (fresh pages cost more than the arithmetic)
  for (const auto& r : references) r.run();
  std::vector<double> ms;
  std::vector<std::vector<double>> referenceMs(references.size());
  for (auto _ : state) {
    ms.push_back(msOf(body));
    state.PauseTiming();
    for (std::size_t k = 0; k < references.size(); ++k) referenceMs[k].push_back(msOf(references[k].run));
    state.ResumeTiming();
  }
  for (std::size_t k = 0; k < references.size(); ++k)
    state.counters[references[k].counter] = ddg::medianOf(ms) / ddg::medianOf(referenceMs[k]);
  state.counters["faces"] = double(m.nFaces());
}

void PlainLoop(benchmark::State& state) {
  const auto& m = mesh(int(state.range(0)));
  std::vector<ddg::Vec3> raw(m.nVertices());
  measure(state, int(state.range(0)), [&] { plainLoop(m, raw); });
}

void OneScheme(benchmark::State& state) {
  const auto& m = mesh(int(state.range(0)));
  const auto s = ddg::kSchemes[std::size_t(state.range(1))];
  ddg::NormalsWorkspace workspace;  // reused, as the app does
  std::array<ddg::VertexNormals, ddg::kSchemeCount> out;
  measure(state, int(state.range(0)), [&] {
    ddg::vertexNormalsInto(m, {s}, workspace, out, unsigned(state.range(2)));
    benchmark::DoNotOptimize(out[std::size_t(s)].normal.data());
  });
  state.SetLabel(std::string(ddg::schemeId(s)));
}

#ifdef NL_HAVE_OPENMESH
struct OpenMeshTraits : OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
  VertexAttributes(OpenMesh::Attributes::Normal);
  FaceAttributes(OpenMesh::Attributes::Normal);
};
using OpenMeshTriMesh = OpenMesh::TriMesh_ArrayKernelT<OpenMeshTraits>;

OpenMeshTriMesh& openMesh(int which) {
  static std::map<int, OpenMeshTriMesh> cache;
  if (!cache.count(which)) {
    OpenMeshTriMesh& om = cache[which];
    const auto& m = mesh(which);
    std::vector<OpenMeshTriMesh::VertexHandle> vh;
    for (const ddg::Vec3& p : m.positions()) vh.push_back(om.add_vertex(OpenMeshTriMesh::Point(p.x, p.y, p.z)));
    const ddg::Index* fv = m.faceVertices().data();
    for (ddg::Index f = 0; f < m.nFaces(); ++f) om.add_face(vh[fv[3 * f]], vh[fv[3 * f + 1]], vh[fv[3 * f + 2]]);
  }
  return cache[which];
}

// calc_vertex_normal_correct: the sum of the sectors' cross products (area weighted), OpenMesh's
// cheapest vertex normal on these meshes.
void openMeshAreaWeighted(OpenMeshTriMesh& om) {
  for (auto v : om.vertices()) {
    OpenMeshTriMesh::Normal n;
    om.calc_vertex_normal_correct(v, n);
    om.set_normal(v, n);
  }
}
#endif

#ifdef NL_HAVE_LIBIGL
// libigl on its fastest layout (row-major N×3 matrices) and as its documentation calls it
// (Eigen::MatrixXd and MatrixXi), on one thread: its per_face_normals takes IGL_NUM_THREADS, read
// once, set here before any call unless the environment gives it.
[[maybe_unused]] const bool kLibiglOneThread = (setenv("IGL_NUM_THREADS", "1", 0), true);
using RowV = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
using RowF = Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>;

template <class V, class F>
struct LibiglMesh {
  V positions;
  F faces;
  V faceNormals, normals;  // preallocated: the five-argument overload fills the face normals given
};

template <class V, class F>
LibiglMesh<V, F>& libiglMesh(int which) {
  static std::map<int, LibiglMesh<V, F>> cache;
  if (!cache.count(which)) {
    const auto& m = mesh(which);
    LibiglMesh<V, F>& l = cache[which];
    l.positions.resize(m.nVertices(), 3), l.faces.resize(m.nFaces(), 3);
    for (ddg::Index v = 0; v < m.nVertices(); ++v)
      for (int k = 0; k < 3; ++k) l.positions(v, k) = m.position(v)[k];
    const ddg::Index* fv = m.faceVertices().data();
    for (ddg::Index f = 0; f < m.nFaces(); ++f)
      for (int k = 0; k < 3; ++k) l.faces(f, k) = int(fv[3 * f + k]);
    l.faceNormals.resize(m.nFaces(), 3), l.normals.resize(m.nVertices(), 3);
  }
  return cache[which];
}

constexpr igl::PerVertexNormalsWeightingType kLibiglWeightings[] = {igl::PER_VERTEX_NORMALS_WEIGHTING_TYPE_UNIFORM,
                                                                    igl::PER_VERTEX_NORMALS_WEIGHTING_TYPE_AREA,
                                                                    igl::PER_VERTEX_NORMALS_WEIGHTING_TYPE_ANGLE};

// One scheme of libigl's on the fastest layout: the face normals into the matrix given, then the
// vertex normals (the five-argument overload).
void libiglFastest(LibiglMesh<RowV, RowF>& l, igl::PerVertexNormalsWeightingType w) {
  igl::per_face_normals(l.positions, l.faces, l.faceNormals);
  igl::per_vertex_normals(l.positions, l.faces, w, l.faceNormals, l.normals);
  benchmark::DoNotOptimize(l.normals.data());
}

// Its weighting (0 uniform, 1 area, 2 angle) on row-major matrices with the face normals given (1),
// or as its documentation calls it (0): MatrixXd, four arguments, its face normals made each call.
void Libigl(benchmark::State& state) {
  const int which = int(state.range(0));
  const auto w = kLibiglWeightings[state.range(1)];
  if (state.range(2) == 1) {
    auto& l = libiglMesh<RowV, RowF>(which);
    measure(state, which, [&] { libiglFastest(l, w); });
  } else {
    auto& l = libiglMesh<Eigen::MatrixXd, Eigen::MatrixXi>(which);
    measure(state, which, [&] {
      igl::per_vertex_normals(l.positions, l.faces, w, l.normals);
      benchmark::DoNotOptimize(l.normals.data());
    });
  }
  state.SetLabel(std::string(state.range(1) == 0   ? "uniform"
                             : state.range(1) == 1 ? "area"
                                                   : "angle") +
                 (state.range(2) == 1 ? ", row-major, face normals given" : ", MatrixXd"));
}
BENCHMARK(Libigl)->ArgsProduct({{0, 1}, {0, 1, 2}, {1, 0}})->Unit(benchmark::kMillisecond);
#endif

// The five in one call; with OpenMesh, also `x_openmesh`: their time over OpenMesh's cheapest
// scheme's (area weighted, one thread), the two called in turn; with libigl, `x_libigl` over its
// cheapest (uniform, its fastest layout, one thread).
void FiveInOneCall(benchmark::State& state) {
  const auto& m = mesh(int(state.range(0)));
  using S = ddg::Scheme;
  ddg::NormalsWorkspace workspace;
  std::array<ddg::VertexNormals, ddg::kSchemeCount> out;
  std::vector<Reference> references;
#ifdef NL_HAVE_OPENMESH
  auto& om = openMesh(int(state.range(0)));
  references.push_back({"x_openmesh", [&] { openMeshAreaWeighted(om); }});
#endif
#ifdef NL_HAVE_LIBIGL
  auto& igl = libiglMesh<RowV, RowF>(int(state.range(0)));
  references.push_back({"x_libigl", [&] { libiglFastest(igl, igl::PER_VERTEX_NORMALS_WEIGHTING_TYPE_UNIFORM); }});
#endif
  measure(
      state, int(state.range(0)),
      [&] {
        ddg::vertexNormalsInto(
            m, {S::EquallyWeighted, S::AreaWeighted, S::AngleWeighted, S::MeanCurvature, S::SphereInscribed}, workspace,
            out, unsigned(state.range(1)));
        benchmark::DoNotOptimize(out[0].normal.data());
      },
      references);
}

// The five and Gauss curvature in one call: the app's recompute.
void SixInOneCall(benchmark::State& state) {
  const auto& m = mesh(int(state.range(0)));
  using S = ddg::Scheme;
  ddg::NormalsWorkspace workspace;
  std::array<ddg::VertexNormals, ddg::kSchemeCount> out;
  measure(state, int(state.range(0)), [&] {
    ddg::vertexNormalsInto(m,
                           {S::EquallyWeighted, S::AreaWeighted, S::AngleWeighted, S::MeanCurvature, S::SphereInscribed,
                            S::GaussCurvature},
                           workspace, out, unsigned(state.range(1)));
    benchmark::DoNotOptimize(out[5].normal.data());
  });
}

// The six gathered vertex by vertex (recomputeNormalsAt over every vertex, one thread: the code of
// the per-vertex functions and the local update, each corner's face computed anew, nothing
// scattered), against the pass's six (`x_pass`): a probe of the gather design (docs/speed.md).
void SixGatheredByVertex(benchmark::State& state) {
  const auto& m = mesh(int(state.range(0)));
  std::vector<ddg::Index> all(m.nVertices());
  for (ddg::Index v = 0; v < m.nVertices(); ++v) all[v] = v;
  auto gathered = ddg::allVertexNormals(m), passed = gathered;
  ddg::NormalsWorkspace workspace;
  using S = ddg::Scheme;
  measure(state, int(state.range(0)),
          [&] {
            ddg::recomputeNormalsAt(m, all, gathered);
            benchmark::DoNotOptimize(gathered[0].normal.data());
          },
          {{"x_pass", [&] {
              ddg::vertexNormalsInto(m,
                                     {S::EquallyWeighted, S::AreaWeighted, S::AngleWeighted, S::MeanCurvature,
                                      S::SphereInscribed, S::GaussCurvature},
                                     workspace, passed, 1);
            }}});
}

void LocalUpdate(benchmark::State& state) {
  ddg::SurfaceMesh m = mesh(int(state.range(0)));
  auto normals = ddg::allVertexNormals(m);
  ddg::Random rng(1);
  for (auto _ : state) {
    const ddg::Index v = ddg::Index(rng.next() % m.nVertices());
    m.setPosition(v, m.position(v) * (1.0 + 1e-3 * rng.uniform(-1.0, 1.0)));
    benchmark::DoNotOptimize(ddg::updateNormalsAround(m, v, normals).data());
  }
}

// The icosphere as OBJ text: as normals-lab writes it (17 significant digits), or with six decimals
// (what most exporters and scanners write).
const std::string& objText(int digits) {
  static std::map<int, std::string> cache;
  if (!cache.count(digits)) {
    std::ostringstream out;
    if (digits == 17) {
      ddg::writeObj(out, mesh(0));
    } else {
      char line[96];
      for (const ddg::Vec3& p : mesh(0).positions())
        out.write(line, std::snprintf(line, sizeof line, "v %.6f %.6f %.6f\n", p.x, p.y, p.z));
      const ddg::Index* fv = mesh(0).faceVertices().data();
      for (ddg::Index f = 0; f < mesh(0).nFaces(); ++f)
        out << "f " << fv[3 * f] + 1 << ' ' << fv[3 * f + 1] + 1 << ' ' << fv[3 * f + 2] + 1 << '\n';
    }
    cache[digits] = out.str();
  }
  return cache[digits];
}

// Reading the 1,310,720-face icosphere from memory: the whole reader (line index, coordinates, faces,
// connectivity), as the app does with a dropped file.
void ReadObj(benchmark::State& state) {
  const std::string& text = objText(int(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(ddg::readObjFromBuffer(text, "icosphere.obj").nFaces());
  state.counters["MB"] = double(text.size()) / 1e6;
}

// The picking hierarchy the app builds when a mesh loads.
void BuildBvh(benchmark::State& state) {
  const auto& m = mesh(int(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(ddg::TriangleBvh(m).nodeCount());
}

// The mesh after ten random edge flips (the app's "flip 10 random edges"), built anew (0) or like the
// mesh before them (1), as the app builds it. Natively the fresh memory's page faults can take most
// of the time (glibc hands large blocks back when freed, WebAssembly keeps them): with
// GLIBC_TUNABLES=glibc.malloc.mmap_threshold=33554432:glibc.malloc.trim_threshold=4000000000 set,
// memory is kept as in the page.
void BuildAfterFlips(benchmark::State& state) {
  const auto& m = mesh(int(state.range(0)));
  ddg::PolygonSoup flipped = m.soup();
  ddg::flipRandomEdges(flipped, 1, 10, &m);
  for (auto _ : state) {
    state.PauseTiming();
    ddg::PolygonSoup soup = flipped;
    state.ResumeTiming();
    benchmark::DoNotOptimize(
        (state.range(1) ? ddg::SurfaceMesh(std::move(soup), m) : ddg::SurfaceMesh(std::move(soup))).nEdges());
  }
}

// One pick: a ray from a random point in front of the mesh, roughly towards it (seeded).
void CastRay(benchmark::State& state) {
  const auto& m = mesh(int(state.range(0)));
  const ddg::TriangleBvh bvh(m);
  ddg::Random rng(3);
  for (auto _ : state) {
    const ddg::Vec3 origin(rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0), 5.0),
        direction(rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2), -1.0);
    benchmark::DoNotOptimize(bvh.cast(m, origin, direction).t);
  }
}

#ifdef NL_HAVE_OPENMESH
// update_normals: face normals, then each vertex the normalised sum of its faces' (equally weighted).
void OpenMeshUpdateNormals(benchmark::State& state) {
  auto& om = openMesh(int(state.range(0)));
  measure(state, int(state.range(0)), [&] { om.update_normals(); });
}

void OpenMeshAreaWeighted(benchmark::State& state) {
  auto& om = openMesh(int(state.range(0)));
  measure(state, int(state.range(0)), [&] { openMeshAreaWeighted(om); });
}
BENCHMARK(OpenMeshUpdateNormals)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(OpenMeshAreaWeighted)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
#endif

}  // namespace

BENCHMARK(PlainLoop)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(OneScheme)->ArgsProduct({{0, 1}, {0, 1, 2, 3, 4}, {1, 2}})->Unit(benchmark::kMillisecond);
BENCHMARK(FiveInOneCall)->ArgsProduct({{0, 1}, {1, 2}})->Unit(benchmark::kMillisecond);
BENCHMARK(SixInOneCall)->ArgsProduct({{0, 1}, {1, 2}})->Unit(benchmark::kMillisecond);
BENCHMARK(SixGatheredByVertex)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(LocalUpdate)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(ReadObj)->Arg(17)->Arg(6)->Unit(benchmark::kMillisecond);
BENCHMARK(BuildAfterFlips)->ArgsProduct({{0, 1}, {0, 1}})->Unit(benchmark::kMillisecond);
BENCHMARK(BuildBvh)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(CastRay)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
