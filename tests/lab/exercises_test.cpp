// The exercise scenes' numbers: what the panel says of them holds.

#include "exercises.h"

#include <cmath>

#include "surfaces.h"

#include <gtest/gtest.h>

#include "random.h"

namespace lab {
namespace {

TEST(Exercises, EverySceneBuildsAndIsFoundByItsId) {
  for (const Scene& scene : kScenes) {
    EXPECT_EQ(findScene(scene.id), &scene);
    const ddg::SurfaceMesh m{scene.build()};
    EXPECT_GT(m.nFaces(), 0u) << scene.id;
  }
  EXPECT_EQ(findScene("nope"), nullptr);
}

TEST(Exercises, TheSignedAreasFromAnyQSumToThePolygonsArea) {
  const ddg::SurfaceMesh polygon{findScene("polygon")->build()};
  ddg::Random rng(5);
  for (int i = 0; i < 200; ++i) {
    const Vec3 q(rng.uniform(-3, 5), rng.uniform(-3, 5), 0.0);
    const SignedAreas a = signedAreas(polygon, q);
    EXPECT_NEAR(a.sum, a.area, 1e-12 * a.area);
    EXPECT_NEAR(a.area, 3.0, 1e-12);  // the L of three unit squares
  }
  const auto overlay = sceneOverlay(*findScene("polygon"), polygon, Vec3(5, 5, 0), {});
  EXPECT_EQ(overlay.size(), 18u);  // three sides of each of the six triangles from q
}

TEST(Exercises, TheDragsGradientsAgreeWithFiniteDifferences) {
  const ddg::SurfaceMesh ring{findScene("one-ring")->build()};
  const DragGradients g = dragGradients(ring, 0, 1.0);
  EXPECT_LT(ddg::angleBetween(g.area, g.areaFD), 1e-6);
  EXPECT_NEAR(glm::length(g.areaFD) / glm::length(g.area), 1.0, 1e-6);
  const auto arrows = dragArrows(ring, 0, g, 1.0, Vec3(0, 0, 1));
  EXPECT_EQ(arrows.size(), 1 + ring.vertexDegree(0) + 2);  // the total, one per face, volume, normal
  double sumOfWeights = 0.0;
  for (const EdgeWeight& w : cotanWeightsAround(ring, 0)) sumOfWeights += w.weight;
  EXPECT_GT(sumOfWeights, 0.0);
}

// ⅓ Σ A_f N_f is the volume gradient where the panel says so, and it says so only there: inside a
// closed triangle mesh it equals the finite differences; at the dome's rim and beside its quads not.
TEST(Exercises, TheVolumeIdentityIsSaidToHoldExactlyWhereItHolds) {
  auto apart = [](const DragGradients& g) { return ddg::angleBetween(g.volume, g.volumeFD) * 180.0 / M_PI; };
  const ddg::SurfaceMesh sphere{ddg::makeShape("icosphere", {2, ddg::Tessellation::Jitter, 3}).soup};
  const DragGradients inside = dragGradients(sphere, 7, 0.1);
  EXPECT_EQ(inside.identity, VolumeIdentity::Holds);
  EXPECT_LT(apart(inside), 1e-4);
  EXPECT_NEAR(glm::length(inside.volumeFD) / glm::length(inside.volume), 1.0, 1e-6);
  const ddg::SurfaceMesh dome{findScene("patch")->build()};  // quads, a rim, and a fan of triangles at its apex
  int polygons = 0, rim = 0;
  for (Index v = 0; v < dome.nVertices(); ++v) {
    const DragGradients g = dragGradients(dome, v, 0.1);
    polygons += g.identity == VolumeIdentity::BesidePolygons, rim += g.identity == VolumeIdentity::AtBoundary;
    if (g.identity == VolumeIdentity::Holds) EXPECT_LT(apart(g), 1e-4) << v;  // the apex, amid triangles
  }
  EXPECT_EQ(polygons + rim, int(dome.nVertices()) - 1);
  EXPECT_GT(polygons, 0);
  EXPECT_GT(rim, 0);
  // Beside the dome's quads the two differ by degrees (its vertices' quads are not planar).
  const DragGradients beside = dragGradients(dome, 20, 0.1);
  ASSERT_EQ(beside.identity, VolumeIdentity::BesidePolygons);
  EXPECT_GT(apart(beside), 0.1);
}

TEST(Exercises, TheSignedTrianglesAreFilledInTwoColoursAndSumToThePolygonsArea) {
  const ddg::SurfaceMesh polygon{findScene("polygon")->build()};
  for (const Vec3& q : {Vec3(0.5, 0.5, 0), Vec3(4, -1, 0)}) {  // inside, then outside the L
    const auto fills = sceneFills(*findScene("polygon"), polygon, q);
    ASSERT_EQ(fills.size(), 6u);
    double sum = 0.0;
    int negative = 0;
    for (const auto& f : fills) {
      sum += f.signedArea, negative += f.signedArea < 0.0;
      EXPECT_EQ(f.colour, f.signedArea >= 0.0 ? kBlue : kVermillion);
    }
    EXPECT_NEAR(sum, 3.0, 1e-12);                       // the L's area, wherever q is
    EXPECT_EQ(negative > 0, q.x > 2.0) << "q " << q.x;  // inside a star-shaped spot, every triangle turns one way
  }
  EXPECT_TRUE(sceneFills(*findScene("triangle"), polygon, Vec3(0.0)).empty());
}

}  // namespace
}  // namespace lab
