#include "bench.h"

#include <algorithm>
#include <chrono>
#include <functional>
#include <vector>

#include "json.h"
#include "plain_loop.h"
#include "random.h"

namespace ddg {

double medianOf(std::vector<double> sample) {
  std::nth_element(sample.begin(), sample.begin() + std::ptrdiff_t(sample.size() / 2), sample.end());
  return sample[sample.size() / 2];
}

namespace {
double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// Median wall time of each case over `repeat` rounds, after one warm-up call each.
std::vector<double> interleavedMedianMs(int repeat, const std::vector<std::function<void()>>& cases) {
  for (const auto& fn : cases) fn();
  std::vector<std::vector<double>> ms(cases.size());
  for (int r = 0; r < repeat; ++r)
    for (std::size_t c = 0; c < cases.size(); ++c) {
      const auto t0 = std::chrono::steady_clock::now();
      cases[c]();
      ms[c].push_back(msSince(t0));
    }
  std::vector<double> medians;
  for (const auto& m : ms) medians.push_back(medianOf(m));
  return medians;
}
}  // namespace

std::string benchJson(SurfaceMesh& mesh, unsigned threads, int repeat, NormalsWorkspace& workspace,
                      std::array<VertexNormals, kSchemeCount>& normals) {
  using S = Scheme;
  constexpr std::array<S, 5> five = {S::EquallyWeighted, S::AreaWeighted, S::AngleWeighted, S::MeanCurvature,
                                     S::SphereInscribed};
  // Every scheme's normals exist before the local update, which recomputes them all.
  const auto six = {five[0], five[1], five[2], five[3], five[4], S::GaussCurvature};
  vertexNormalsInto(mesh, six, workspace, normals, threads);
  volatile double sink = 0.0;  // keeps the results alive
  std::vector<std::function<void()>> cases;
  std::vector<Vec3> raw(mesh.nVertices());
  cases.push_back([&] {
    plainLoopSums(mesh, raw);
    sink = sink + raw[0].x;
  });
  for (S s : five)
    cases.push_back([&, s] {
      vertexNormalsInto(mesh, {s}, workspace, normals, threads);
      sink = sink + normals[std::size_t(s)].normal[0].x;
    });
  cases.push_back([&] {
    vertexNormalsInto(mesh, {five[0], five[1], five[2], five[3], five[4]}, workspace, normals, threads);
    sink = sink + normals[0].normal[0].x;
  });
  cases.push_back([&] {  // the app's recompute
    vertexNormalsInto(mesh, six, workspace, normals, threads);
    sink = sink + normals[5].normal[0].x;
  });
  const std::vector<double> ms = interleavedMedianMs(repeat, cases);
  // One vertex moved (seeded), its normals updated: the median over many moves, each put back after.
  Random rng(1);
  std::vector<double> local;
  local.reserve(std::size_t(100 * repeat));  // nothing allocates while a vertex is moved
  for (int r = 0; r < 100 * repeat; ++r) {
    const Index v = Index(rng.next() % mesh.nVertices());
    const Vec3 was = mesh.position(v);
    const auto t0 = std::chrono::steady_clock::now();
    // Listed before the move, the only allocation: out of memory, nothing has changed.
    const std::vector<Index> around = verticesSharingAFace(mesh, v);
    mesh.setPosition(v, was * (1.0 + 1e-3 * rng.uniform(-1.0, 1.0)));
    recomputeNormalsAt(mesh, around, normals);
    local.push_back(msSince(t0));
    sink = sink + double(around.size());
    mesh.setPosition(v, was);
    recomputeNormalsAt(mesh, around, normals);
  }
  // The medians as measured (they read back to the same doubles), in the order of the cases.
  JsonWriter json;
  json.beginObject().field("vertices", mesh.nVertices()).field("faces", mesh.nFaces()).field("threads", threads);
  json.key("ms").beginObject().field("plain-loop", ms[0]);
  for (std::size_t k = 0; k < five.size(); ++k) json.field(schemeId(five[k]), ms[1 + k]);
  json.field("all", ms[ms.size() - 2]).field("six", ms.back()).field("local-update", medianOf(local));
  return json.endObject().endObject().text();
}

}  // namespace ddg
