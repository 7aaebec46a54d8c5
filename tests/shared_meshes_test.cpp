// Real meshes (../shared/meshes, beside the project; not part of it) load and give sane normals.
#include <cctype>
#include <cmath>
#include <filesystem>

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include "normals.h"
#include "obj_io.h"

namespace ddg {
namespace {

class SharedMesh : public ::testing::TestWithParam<const char*> {};

TEST_P(SharedMesh, LoadsAndEveryDefinedNormalIsFiniteAndUnit) {
  const std::string path = std::string(NL_SHARED_MESHES) + "/" + GetParam();
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is not here (the shared meshes sit beside the project)";
  ObjReadReport report;
  const SurfaceMesh m = readObj(path, &report);
  EXPECT_GT(m.nFaces(), 0u);
  const auto all = allVertexNormals(m);
  for (std::size_t s = 0; s < kSchemeCount; ++s) {
    std::size_t defined = 0;
    for (Index v = 0; v < m.nVertices(); ++v) {
      if (!all[s].defined[v]) {
        EXPECT_EQ(all[s].normal[v], Vec3(0.0));
        continue;
      }
      ++defined;
      const Vec3& n = all[s].normal[v];
      ASSERT_TRUE(std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z));
      EXPECT_NEAR(glm::length(n), 1.0, 1e-12);
    }
    // On these surfaces every scheme is defined almost everywhere (mean curvature not on flats).
    EXPECT_GT(defined, m.nVertices() / 2) << schemeId(kSchemes[s]);
  }
}

INSTANTIATE_TEST_SUITE_P(Real, SharedMesh,
                         ::testing::Values("bunny.obj", "fandisk.obj", "fandisk_quads.obj", "hole_capsule.obj",
                                           "chamfer-cube.obj", "suzanne.obj"),
                         [](const auto& info) {
                           std::string name = info.param;
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

TEST(SharedMeshes, SuzanneWarnsAboutItsMissingMaterialLibrary) {
  const std::string path = std::string(NL_SHARED_MESHES) + "/suzanne.obj";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is not here";
  ObjReadReport report;
  const SurfaceMesh m = readObj(path, &report);
  ASSERT_EQ(report.warnings.size(), 1u);
  EXPECT_NE(report.warnings[0].find("suzanne.obj:3: material library 'affe.mtl' not found"), std::string::npos)
      << report.warnings[0];
  EXPECT_EQ(m.nVertices(), 507u);
  EXPECT_EQ(m.nFaces(), 500u);
}

}  // namespace
}  // namespace ddg
