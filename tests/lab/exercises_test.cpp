// The exercise scenes' numbers: what the panel says of them holds.

#include "exercises.h"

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

}  // namespace
}  // namespace lab
