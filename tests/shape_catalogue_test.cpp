// Every generated shape × tessellation, resolutions 4 to 128 and seeds 1 to 50 (where the seed
// counts): no face folded over (its normal against the exact normal at one of its corners) and no
// corner over 150° (a sliver). Natively only: some ten thousand meshes.

#include <gtest/gtest.h>

#include <bit>
#include <map>
#include <numbers>
#include <string>

#include "geometry.h"
#include "surfaces.h"

namespace ddg {
namespace {

// The first fault of a generated mesh, or "": a folded face, or a corner over 150°.
std::string faultOf(const ShapeMesh& m) {
  const PolygonSoup& s = m.soup;
  for (Index f = 0; f < s.nFaces(); ++f) {
    const Index b = s.faceStart[f], n = s.faceStart[f + 1] - b;
    std::vector<Vec3> polygon;
    for (Index k = 0; k < n; ++k) polygon.push_back(s.positions[s.faceVertices[b + k]]);
    const Vec3 area = vectorArea(polygon);
    for (Index k = 0; k < n; ++k) {
      const Index v = s.faceVertices[b + k];
      if (glm::dot(area, m.exact.normal[v]) <= 0.0)
        return "face " + std::to_string(f) + " folded at vertex " + std::to_string(v);
      const Vec3 &p = polygon[k], &next = polygon[(k + 1) % n], &prev = polygon[(k + n - 1) % n];
      const double degrees = angleBetween(next - p, prev - p) * 180.0 / std::numbers::pi;
      if (degrees > 150.0) return "face " + std::to_string(f) + " has a corner of " + std::to_string(degrees) + "°";
    }
  }
  return "";
}

TEST(ShapeCatalogue, NoGeneratedMeshHasAFoldedFaceOrASliver) {
  const char* shapes[] = {"uv-sphere",     "icosphere", "ellipsoid", "torus", "cylinder",       "saddle",
                          "monkey-saddle", "bump",      "plane",     "cube",  "schwarz-lantern"};
  int meshes = 0;
  std::map<std::string, std::pair<int, std::string>> faulty;  // shape:tessellation → count, the first
  for (const char* shape : shapes)
    for (Tessellation t : tessellationsOf(shape)) {
      const bool seeded = t == Tessellation::Jitter || t == Tessellation::RandomFlips;
      for (int n : {4, 8, 16, 32, 64, 128}) {
        const int resolution = std::string(shape) == "icosphere" ? std::countr_zero(unsigned(n)) - 1 : n;  // levels 1-6
        for (std::uint64_t seed = 1; seed <= (seeded ? 50u : 1u); ++seed) {
          const std::string fault = faultOf(makeShape(shape, {resolution, t, seed, false}));
          ++meshes;
          if (fault.empty()) continue;
          auto& [count, first] = faulty[std::string(shape) + ":" + std::string(tessellationId(t))];
          if (count++ == 0) first = std::to_string(resolution) + ":" + std::to_string(seed) + ": " + fault;
        }
      }
    }
  std::string listed;
  for (const auto& [which, found] : faulty)
    listed += which + ": " + std::to_string(found.first) + " meshes, the first " + found.second + "\n";
  EXPECT_EQ(listed, "");
  EXPECT_GT(meshes, 5000);
}

}  // namespace
}  // namespace ddg
