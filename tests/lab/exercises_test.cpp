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
    const ddg::SurfaceMesh m{scene.build(scene.defaultLevel)};
    EXPECT_GT(m.nFaces(), 0u) << scene.id;
  }
  EXPECT_EQ(findScene("nope"), nullptr);
}

TEST(Exercises, TheSignedAreasFromAnyQSumToThePolygonsArea) {
  const ddg::SurfaceMesh polygon{findScene("polygon")->build(0)};
  ddg::Random rng(5);
  for (int i = 0; i < 200; ++i) {
    const Vec3 q(rng.uniform(-3, 5), rng.uniform(-3, 5), 0.0);
    const SignedAreas a = signedAreas(polygon, q);
    EXPECT_NEAR(a.sum, a.area, 1e-12 * a.area);
    EXPECT_NEAR(a.area, 3.0, 1e-12);  // the L of three unit squares
  }
  const auto overlay = sceneOverlay(*findScene("polygon"), polygon, Vec3(5, 5, 0), {}, 1.0);
  EXPECT_EQ(overlay.size(), 18u);  // three sides of each of the six triangles from q
}

TEST(Exercises, TheDragsGradientsAgreeWithFiniteDifferences) {
  const ddg::SurfaceMesh ring{findScene("one-ring")->build(0)};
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
  const ddg::SurfaceMesh dome{findScene("patch")->build(0)};  // quads, a rim, and a fan of triangles at its apex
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
  const ddg::SurfaceMesh polygon{findScene("polygon")->build(0)};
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

// Exercise 2.5 as its scene says: along p the circumcentric quotient is exact on any mesh with its
// vertices on the sphere; its worst error halves with each level from 2 on; the barycentric one's
// stays above 13% there, at a vertex with five neighbours.
TEST(Exercises, TheCotanLaplacianOverTheCircumcentricAreaConvergesAndOverTheBarycentricOneDoesNot) {
  const Scene& scene = *findScene("laplacian");
  const auto& table = laplacianTable();
  ASSERT_EQ(table.size(), std::size_t(scene.maxLevel + 1));
  EXPECT_LT(table[1].circumcentric, 1e-12);  // every vertex symmetric: Δp is along p
  for (int level = 2; level <= scene.maxLevel; ++level) {
    const ddg::SurfaceMesh m{scene.build(level)};
    const LaplacianErrors e = laplacianErrors(m);
    EXPECT_EQ(e.vertices, table[std::size_t(level)].vertices);
    EXPECT_EQ(e.circumcentric, table[std::size_t(level)].circumcentric);
    if (level > 2) EXPECT_LT(e.circumcentric, 0.55 * table[std::size_t(level - 1)].circumcentric) << level;
    EXPECT_GT(e.barycentric, 0.13) << level;
    EXPECT_EQ(m.vertexDegree(e.worstBarycentric), 5u) << level;
  }
  EXPECT_LT(table.back().circumcentric, 0.003);
  // Along p: exact wherever the vertices lie on the sphere (here moved at random and put back on it).
  const ddg::SurfaceMesh irregular{ddg::makeShape("icosphere", {3, ddg::Tessellation::Jitter, 7}).soup};
  for (Index v = 0; v < irregular.nVertices(); ++v) {
    const Vec3 p = irregular.position(v);
    ASSERT_NEAR(glm::length(p), 1.0, 1e-12);
    const Vec3 quotient = -ddg::areaGradientCotan(irregular, v) / ddg::circumcentricDualArea(irregular, v);
    EXPECT_NEAR(glm::dot(quotient, p), -2.0, 1e-9) << v;
  }
  // Both quotients drawn at every vertex.
  const ddg::SurfaceMesh shown{scene.build(2)};
  EXPECT_EQ(sceneOverlay(scene, shown, Vec3(0.0), {}, 0.1).size(), 2 * std::size_t(shown.nVertices()));
}

// Exercise 2.6: wherever q is, the tetrahedra's signed volumes sum to the enclosed volume; on a
// vertex p, p's tetrahedra are flat and the arrows there are ⅓ Σ A_i N_i beside Σ A_i N_i.
TEST(Exercises, TheTetrahedraFromAnyQSumToTheEnclosedVolume) {
  const Scene& scene = *findScene("tetrahedra");
  const ddg::SurfaceMesh torus{scene.build(0)};
  ddg::Random rng(9);
  std::size_t mixed = 0;
  for (int i = 0; i < 200; ++i) {
    const Vec3 q(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-3, 3));
    const Tetrahedra t = tetrahedraFrom(torus, q);
    EXPECT_NEAR(t.sum, t.enclosed, 1e-12 * t.enclosed);
    EXPECT_EQ(t.positive + t.negative + t.flat, torus.nFaces());
    mixed += t.positive > 0 && t.negative > 0;
  }
  EXPECT_EQ(mixed, 200u);  // a torus: from anywhere some triangles face q, some turn away
  EXPECT_GT(tetrahedraFrom(torus, startingQ(scene)).enclosed, 0.0);
  EXPECT_FALSE(vertexAtPoint(torus, startingQ(scene)));
  for (Index p = 0; p < torus.nVertices(); p += 11) {
    const Vec3 q = torus.position(p);
    ASSERT_EQ(vertexAtPoint(torus, q), p);
    const Tetrahedra t = tetrahedraFrom(torus, q);
    EXPECT_GE(t.flat, torus.vertexDegree(p));  // and any other face whose plane holds q
    for (const Index* c = torus.cornersBegin(p); c != torus.cornersEnd(p); ++c)
      EXPECT_EQ(ddg::faceVolume(torus, torus.face(*c), q), 0.0);
    EXPECT_NEAR(t.sum, t.enclosed, 1e-12 * t.enclosed);
    EXPECT_EQ(sceneFills(scene, torus, q).size(), torus.nFaces() - t.flat);
    const auto arrows = sceneOverlay(scene, torus, q, {}, 0.3);
    ASSERT_EQ(arrows.size(), torus.nVertices() + 2u);  // an edge to every vertex, the two arrows
    const Vec3 vectorArea = arrows[arrows.size() - 2].to - q, gradient = arrows.back().to - q;
    EXPECT_LT(ddg::angleBetween(vectorArea, gradient), 1e-12);
    EXPECT_NEAR(glm::length(gradient) / glm::length(vectorArea), 1.0 / 3.0, 1e-12);
    // The gradient drawn is the enclosed volume's, by finite differences.
    const Vec3 fd = ddg::volumeGradientFiniteDifference(torus, p, 1e-6);
    EXPECT_LT(ddg::angleBetween(ddg::volumeGradient(torus, p), fd), 1e-6);
  }
}

}  // namespace
}  // namespace lab
