// Google Benchmark suite: the plain-loop floor, each scheme, the five in one call, a local update,
// on a 1,310,720-face icosphere and a 1,048,576-face torus. Run build/native/bin/normals_bench.
#include <benchmark/benchmark.h>

#include <glm/geometric.hpp>

#include "normals.h"
#include "random.h"
#include "shapes.h"
#include "surfaces.h"

namespace {

const ddg::SurfaceMesh& mesh(int which) {
  static const ddg::SurfaceMesh icosphere{ddg::icosphere(8)};                                      // 1,310,720 faces
  static const ddg::SurfaceMesh torus{ddg::makeShape("torus", {512, ddg::Tessellation::Regular, 1}).soup};  // 2·512² quads → 1,048,576 triangles
  return which == 0 ? icosphere : torus;
}

void PlainLoop(benchmark::State& state) {
  const auto& m = mesh(int(state.range(0)));
  std::vector<ddg::Vec3> raw(m.nVertices());
  const auto& P = m.positions();
  const ddg::Index* fv = m.faceVertices().data();
  for (auto _ : state) {
    std::fill(raw.begin(), raw.end(), ddg::Vec3(0.0));
    for (ddg::Index f = 0; f < m.nFaces(); ++f) {
      const ddg::Index a = fv[3 * f], b = fv[3 * f + 1], c = fv[3 * f + 2];
      const ddg::Vec3 n = glm::cross(P[b] - P[a], P[c] - P[a]);
      raw[a] += n, raw[b] += n, raw[c] += n;
    }
    benchmark::DoNotOptimize(raw.data());
  }
  state.counters["faces"] = double(m.nFaces());
}

void OneScheme(benchmark::State& state) {
  const auto& m = mesh(int(state.range(0)));
  const auto s = ddg::kSchemes[std::size_t(state.range(1))];
  ddg::NormalsWorkspace workspace;  // reused, as the app does
  std::array<ddg::VertexNormals, ddg::kSchemeCount> out;
  for (auto _ : state) {
    ddg::vertexNormalsInto(m, {s}, workspace, out);
    benchmark::DoNotOptimize(out[0].normal.data());
  }
  state.SetLabel(std::string(ddg::schemeId(s)));
}

void FiveInOneCall(benchmark::State& state) {
  const auto& m = mesh(int(state.range(0)));
  using S = ddg::Scheme;
  ddg::NormalsWorkspace workspace;
  std::array<ddg::VertexNormals, ddg::kSchemeCount> out;
  for (auto _ : state) {
    ddg::vertexNormalsInto(m, {S::EquallyWeighted, S::AreaWeighted, S::AngleWeighted, S::MeanCurvature, S::SphereInscribed}, workspace, out);
    benchmark::DoNotOptimize(out[0].normal.data());
  }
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

}  // namespace

BENCHMARK(PlainLoop)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(OneScheme)->ArgsProduct({{0, 1}, {0, 1, 2, 3, 4}})->Unit(benchmark::kMillisecond);
BENCHMARK(FiveInOneCall)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(LocalUpdate)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
