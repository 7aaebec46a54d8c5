// The speed report of `normals-lab bench` and the app's normalsLab.bench().
#include "bench.h"

#include <gtest/gtest.h>

#include "shapes.h"
#include "test_util.h"

namespace ddg {
namespace {

TEST(Bench, ReportsEveryCaseAndLeavesTheMeshAndItsNormalsAsTheyWere) {
  // The app times the mesh on show with its own normals: the local update's moves must all be put
  // back, bit for bit, or the picture and the picking hierarchy would no longer match the mesh.
  PolygonSoup s = icosphere(3);
  test::jitter(s, 0.01, 7);
  SurfaceMesh m{s};
  NormalsWorkspace ws;
  std::array<VertexNormals, kSchemeCount> normals = allVertexNormals(m);
  const auto positions = m.positions();
  const auto before = normals;
  const std::string json = benchJson(m, 1, 2, ws, normals);
  EXPECT_EQ(m.positions(), positions);
  for (std::size_t k = 0; k < kSchemeCount; ++k) {
    EXPECT_EQ(normals[k].normal, before[k].normal) << schemeId(kSchemes[k]);
    EXPECT_EQ(normals[k].defined, before[k].defined) << schemeId(kSchemes[k]);
  }
  EXPECT_EQ(json.rfind("{\"vertices\":642,\"faces\":1280,\"threads\":1,\"ms\":{\"plain-loop\":", 0), 0u) << json;
  for (const char* key : {"equally-weighted", "area-weighted", "angle-weighted", "mean-curvature", "sphere-inscribed",
                          "all", "six", "local-update"})
    EXPECT_NE(json.find(std::string("\"") + key + "\":"), std::string::npos) << key << " in " << json;
  EXPECT_EQ(json.find("nan"), std::string::npos) << json;
  EXPECT_EQ(json.back(), '}');
}

}  // namespace
}  // namespace ddg
