// The homework's facts, checked numerically (Exercises 2.1 to 2.6 of "Normals of Discrete Surfaces").
#include <gtest/gtest.h>

#include "geometry.h"
#include "normals.h"
#include "test_util.h"

namespace ddg {
namespace {

Vec3 totalVectorArea(const SurfaceMesh& m) {
  Vec3 sum(0.0);
  for (Index f = 0; f < m.nFaces(); ++f) sum += faceVectorArea(m, f);
  return sum;
}

// Exercise 2.1: the signed areas of the triangles (q, p_i, p_{i+1}) sum to the polygon's area,
// wherever q lies in the plane, for either orientation.
TEST(Homework, Ex2_1_SignedTriangleAreasSumToPolygonArea) {
  Random rng(21);  // the same polygons on every platform (std's distributions differ between libstdc++ and libc++)
  for (int trial = 0; trial < 100; ++trial) {
    // A random star-shaped polygon (simple, possibly non-convex) in the plane z = 0.
    const int n = 3 + int(rng.next() % 10);
    std::vector<Vec3> polygon;
    for (int i = 0; i < n; ++i) {
      const double t = 2 * std::numbers::pi * (i + 0.4 * rng.uniform(-1.0, 1.0)) / n,
                   r = 1.0 + 0.5 * rng.uniform(-1.0, 1.0);
      polygon.push_back(Vec3(r * std::cos(t), r * std::sin(t), 0));
    }
    double shoelace = 0.0;  // reference area by the 2-D shoelace formula
    for (int i = 0; i < n; ++i)
      shoelace += polygon[i].x * polygon[(i + 1) % n].y - polygon[(i + 1) % n].x * polygon[i].y;
    shoelace *= 0.5;
    const Vec3 q = Vec3(5.0, 5.0, 0.0) * test::uniformVector(rng, -1.0, 1.0);  // often outside the polygon
    EXPECT_NEAR(signedArea(polygon, q, Vec3(0, 0, 1)), shoelace, 1e-12);
    std::vector<Vec3> reversed(polygon.rbegin(), polygon.rend());
    EXPECT_NEAR(signedArea(reversed, q, Vec3(0, 0, 1)), -shoelace, 1e-12);
    EXPECT_NEAR(signedArea(reversed, q, Vec3(0, 0, -1)), shoelace, 1e-12);
  }
}

// Exercise 2.2: the vector area of a surface depends only on its boundary.
TEST(Homework, Ex2_2_VectorAreaDependsOnlyOnTheBoundary) {
  const int n = 24;
  const SurfaceMesh disk{diskPatch(n, 6, [](double) { return 0.0; })};
  const SurfaceMesh dome{diskPatch(n, 6, [](double r) { return std::sqrt(1 - r * r); })};
  PolygonSoup wavySoup = diskPatch(n, 6, [](double r) { return 0.3 * std::sin(9 * r); });
  test::jitter(wavySoup, 0.05, 3);  // moves the boundary too: rebuild it on the circle below
  for (int i = 0; i < n; ++i) {
    const double t = 2 * std::numbers::pi * i / n;
    wavySoup.positions[i] = Vec3(std::cos(t), std::sin(t), 0);
  }
  const SurfaceMesh wavy{wavySoup};
  const double polygonArea = 0.5 * n * std::sin(2 * std::numbers::pi / n);
  for (const SurfaceMesh* m : {&disk, &dome, &wavy}) {
    const Vec3 a = totalVectorArea(*m);
    EXPECT_NEAR(a.x, 0.0, 1e-13);
    EXPECT_NEAR(a.y, 0.0, 1e-13);
    EXPECT_NEAR(a.z, polygonArea, 1e-13);
  }
  // The dome has more area, not more vector area.
  EXPECT_GT(totalArea(dome), 1.5 * totalArea(disk));
}

TEST(Homework, Ex2_2_VectorAreaOfClosedSurfaceAndCircularBandIsZero) {
  const SurfaceMesh sphere{test::irregularSphere(3, 2.0, 5)};
  EXPECT_LT(glm::length(totalVectorArea(sphere)), 1e-13);
  const SurfaceMesh box{cube(3, /*quads=*/true)};
  EXPECT_LT(glm::length(totalVectorArea(box)), 1e-13);
  // A band around the z axis (a cylinder without caps): its two boundary loops cancel.
  PolygonSoup band;
  const int n = 32;
  for (int k = 0; k < 2; ++k)
    for (int i = 0; i < n; ++i)
      band.positions.push_back(Vec3(std::cos(2 * std::numbers::pi * i / n), std::sin(2 * std::numbers::pi * i / n), k));
  for (int i = 0; i < n; ++i) band.addFace({Index(i), Index((i + 1) % n), Index(n + (i + 1) % n), Index(n + i)});
  const SurfaceMesh b{band};
  EXPECT_LT(glm::length(totalVectorArea(b)), 1e-13);
  EXPECT_GT(totalArea(b), 6.0);
}

// Exercises 2.3 and 2.4: the gradient of the total area is the sum of the faces' ½u⊥, which on a
// triangle mesh is the cotan formula; both agree with central finite differences.
TEST(Homework, Ex2_3_2_4_AreaGradientIsTheCotanFormulaAndMatchesFiniteDifferences) {
  SurfaceMesh m{test::irregularSphere(2, 1.3, 11)};
  for (Index v = 0; v < m.nVertices(); v += 7) {
    const Vec3 g = areaGradient(m, v);
    EXPECT_LT(test::relativeError(areaGradientCotan(m, v), g), 1e-12) << "vertex " << v;
    EXPECT_LT(test::relativeError(test::finiteDifferenceGradient(m, v, totalArea, 1e-6), g), 1e-7) << "vertex " << v;
    EXPECT_GT(glm::dot(g, m.position(v)), 0.0);  // outward on the sphere
  }
}

TEST(Homework, AreaGradientOfPolygonMeshesAndBoundariesMatchesFiniteDifferences) {
  PolygonSoup s = gridPlane(4, 4, /*quads=*/true);
  test::jitter(s, 0.08, 9);  // non-planar quads, curved boundary
  SurfaceMesh m{s};
  for (Index v = 0; v < m.nVertices(); ++v)
    EXPECT_LT(test::relativeError(test::finiteDifferenceGradient(m, v, totalArea, 1e-6), areaGradient(m, v)), 1e-6)
        << "vertex " << v;
  PolygonSoup t = gridPlane(4, 4, /*quads=*/false, Diagonals::Random, 4);
  test::jitter(t, 0.08, 10);
  SurfaceMesh tri{t};
  for (Index v = 0; v < tri.nVertices(); ++v)
    EXPECT_LT(test::relativeError(areaGradientCotan(tri, v), areaGradient(tri, v)), 1e-11);
}

// Exercise 2.5: the cotan Laplacian of the position, Δf = ½ Σ (cot α + cot β)(p_j − p) = −∇A,
// divided by the vertex's circumcentric dual area, tends to 2HN: length 2/r on a sphere of radius r,
// pointing inward (along −p). The error halves with each refinement (first order) on icospheres.
// (Divided by the barycentric area instead it does not converge pointwise: it stalls near 15% here.)
TEST(Homework, Ex2_5_CotanLaplacianTendsToTwiceMeanCurvatureTimesNormal) {
  for (double r : {0.5, 1.0, 3.0}) {
    double previous = INFINITY;
    for (int level = 2; level <= 5; ++level) {
      const SurfaceMesh m{icosphere(level, r)};
      double worst = 0.0;
      for (Index v = 0; v < m.nVertices(); ++v) {
        const Vec3 laplacian = -areaGradientCotan(m, v);
        const Vec3 expected = -(2.0 / r) * glm::normalize(m.position(v));
        worst = std::max(worst, test::relativeError(laplacian / circumcentricDualArea(m, v), expected));
      }
      EXPECT_LT(worst, 0.6 * previous) << "r = " << r << ", level " << level;
      previous = worst;
    }
    EXPECT_LT(previous, 0.005) << "r = " << r;
  }
}

// Exercise 2.6: the volume gradient is ⅓ Σ A_f N_f, parallel to the area-weighted normal.
TEST(Homework, Ex2_6_VolumeGradientMatchesFiniteDifferencesAndIsParallelToAreaWeightedNormal) {
  SurfaceMesh m{test::irregularSphere(2, 1.0, 13)};
  EXPECT_NEAR(enclosedVolume(m, Vec3(0.0)), enclosedVolume(m, Vec3(3, -1, 2)), 1e-12);
  auto volume = [](const SurfaceMesh& mesh) { return enclosedVolume(mesh); };
  for (Index v = 0; v < m.nVertices(); v += 5) {
    const Vec3 g = volumeGradient(m, v);
    EXPECT_LT(test::relativeError(test::finiteDifferenceGradient(m, v, volume, 1e-6), g), 1e-7) << "vertex " << v;
    const auto n = normalAreaWeighted(m, v);
    ASSERT_TRUE(n.has_value());
    EXPECT_LT(test::degrees(g, *n), 1e-10);
  }
  // The volume of the inscribed polyhedron approaches the ball's from below, at second order.
  const double ball = 4.0 / 3.0 * std::numbers::pi;
  double previous = INFINITY;
  for (int level = 2; level <= 5; ++level) {
    const double error = ball - enclosedVolume(SurfaceMesh{icosphere(level, 1.0)});
    EXPECT_GT(error, 0.0);
    EXPECT_LT(error, previous / 3.0) << "level " << level;
    previous = error;
  }
}

}  // namespace
}  // namespace ddg
