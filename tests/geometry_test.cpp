// Geometry of single faces and corners.
#include "geometry.h"
#include "tessellation.h"

#include <gtest/gtest.h>

#include "test_util.h"

namespace ddg {
namespace {

TEST(Geometry, VectorAreaOfUnitSquareInAnyPlane) {
  const std::vector<Vec3> square = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)};
  EXPECT_NEAR(glm::length(vectorArea(square) - Vec3(0, 0, 1)), 0.0, 1e-15);
  std::vector<Vec3> reversed(square.rbegin(), square.rend());
  EXPECT_NEAR(glm::length(vectorArea(reversed) - Vec3(0, 0, -1)), 0.0, 1e-15);
}

TEST(Geometry, VectorAreaOfNonPlanarQuadIsItsProjectedAreaAndIndependentOfTranslation) {
  // A skew quad whose projection onto z = 0 is the unit square: the z component of its vector area
  // is that projected area, 1, and its normal tilts toward the lifted corners.
  std::vector<Vec3> quad = {Vec3(0, 0, 0), Vec3(1, 0, 0.5), Vec3(1, 1, 0), Vec3(0, 1, 0.5)};
  const Vec3 a = vectorArea(quad);
  EXPECT_NEAR(a.z, 1.0, 1e-15);
  // Same polygon far from the origin: the same vector (no cancellation of large coordinates).
  for (Vec3& p : quad) p += Vec3(1e6, -2e6, 3e6);
  EXPECT_LT(glm::length(vectorArea(quad) - a), 1e-9);
}

TEST(Geometry, SignedAreaFromAnyPointEqualsPolygonArea) {
  const std::vector<Vec3> l = {Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(2, 1, 0),
                               Vec3(1, 1, 0), Vec3(1, 2, 0), Vec3(0, 2, 0)};  // an L, area 3
  for (const Vec3& q : {Vec3(0.5, 0.5, 0), Vec3(1.5, 1.5, 0), Vec3(-7, 3, 0), Vec3(0.5, 0.5, 4)})
    EXPECT_NEAR(signedArea(l, q, Vec3(0, 0, 1)), 3.0, 1e-12);
}

TEST(Geometry, TipAngleIsAccurateNearZeroAndReflexPastPi) {
  const Vec3 n(0, 0, 1), p(0, 0, 0);
  EXPECT_NEAR(tipAngle(p, Vec3(1, 0, 0), Vec3(0, 1, 0), n), std::numbers::pi / 2, 1e-15);
  // A sliver of 1e-9 rad: acos(cos) would return 0 or 1.49e-8 here; atan2 keeps every digit.
  const double tiny = 1e-9;
  EXPECT_NEAR(tipAngle(p, Vec3(1, 0, 0), Vec3(std::cos(tiny), std::sin(tiny), 0), n) / tiny, 1.0, 1e-12);
  // Seen from below the same corner is reflex.
  EXPECT_NEAR(tipAngle(p, Vec3(1, 0, 0), Vec3(0, 1, 0), -n), 1.5 * std::numbers::pi, 1e-15);
}

TEST(Geometry, TipAnglesOfAPlanarPolygonSumToTheirKnownTotal) {
  // The L-shaped hexagon has one reflex corner: angles sum to (6 − 2)π.
  PolygonSoup s;
  s.positions = {Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(2, 1, 0), Vec3(1, 1, 0), Vec3(1, 2, 0), Vec3(0, 2, 0)};
  s.addFace({0, 1, 2, 3, 4, 5});
  const SurfaceMesh m{s};
  double sum = 0.0;
  for (Index h = 0; h < 6; ++h) sum += cornerAngle(m, h);
  EXPECT_NEAR(sum, 4 * std::numbers::pi, 1e-13);
  EXPECT_NEAR(cornerAngle(m, 3), 1.5 * std::numbers::pi, 1e-14);
}

TEST(Geometry, CotanOppositeAHalfedge) {
  // Right isosceles triangle: the angle opposite the hypotenuse is π/2 (cot 0), the others π/4 (cot 1).
  PolygonSoup s;
  s.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  s.addFace({0, 1, 2});
  const SurfaceMesh m{s};
  EXPECT_NEAR(cotanOpposite(m, 1), 0.0, 1e-15);  // halfedge 1→2, opposite vertex 0
  EXPECT_NEAR(cotanOpposite(m, 0), 1.0, 1e-15);  // halfedge 0→1, opposite vertex 2
  EXPECT_NEAR(cotan(Vec3(1, 0, 0), Vec3(1, std::sqrt(3.0), 0)), 1 / std::sqrt(3.0), 1e-15);
}

TEST(Geometry, TriangleAreaGradientIsHalfTheRotatedOppositeEdge) {
  Random rng(7);  // the same triangles on every platform (std's distributions differ between libstdc++ and libc++)
  for (int trial = 0; trial < 50; ++trial) {
    const Vec3 p = test::uniformVector(rng, -1.0, 1.0), a = test::uniformVector(rng, -1.0, 1.0),
               b = test::uniformVector(rng, -1.0, 1.0);
    const Vec3 g = triangleAreaGradient(p, a, b);
    // Perpendicular to the opposite edge, in the plane, pointing toward p, of length |ab| / 2.
    const Vec3 n = glm::normalize(glm::cross(a - p, b - p));
    EXPECT_NEAR(glm::dot(g, b - a), 0.0, 1e-14);
    EXPECT_NEAR(glm::dot(g, n), 0.0, 1e-14);
    EXPECT_GT(glm::dot(g, p - a), 0.0);
    EXPECT_NEAR(glm::length(g), 0.5 * glm::length(b - a), 1e-14);
    // And it is the gradient: central finite differences of the area.
    auto area = [&](const Vec3& q) { return 0.5 * glm::length(glm::cross(a - q, b - q)); };
    Vec3 fd(0.0);
    for (int k = 0; k < 3; ++k) {
      Vec3 d(0.0);
      d[k] = 1e-6;
      fd[k] = (area(p + d) - area(p - d)) / 2e-6;
    }
    EXPECT_LT(test::relativeError(fd, g), 1e-7);
  }
}

TEST(Geometry, TheTotalsAfterFlipsAreTheOldOnesLessTheChangedFacesOldAndPlusTheirNew) {
  PolygonSoup s = test::irregularSphere(3, 1.0, 41);
  const SurfaceMesh before{s};
  const MeshTotals total = meshTotals(before);
  EXPECT_NEAR(total.area, totalArea(before), 1e-12);
  EXPECT_NEAR(total.volume, enclosedVolume(before), 1e-12);
  double halfedges = 0.0;
  for (Index h = 0; h < before.nHalfedges(); ++h)
    halfedges += glm::length(before.position(before.tipVertex(h)) - before.position(before.tailVertex(h)));
  EXPECT_NEAR(total.halfedgeLength, halfedges, 1e-10);
  EXPECT_LT(glm::length(total.vectorArea), 1e-13);  // closed
  ASSERT_EQ(flipRandomEdges(s, 2, 80, &before), 80u);
  const SurfaceMesh after{s};
  const auto change = changedTriangles(before, after);
  ASSERT_TRUE(change);
  MeshTotals updated = total;
  for (Index f : change->faces) updated.add(before, f, -1.0), updated.add(after, f);
  const MeshTotals anew = meshTotals(after);
  EXPECT_NEAR(updated.area, anew.area, 1e-12);
  EXPECT_NEAR(updated.volume, anew.volume, 1e-12);
  EXPECT_NEAR(updated.halfedgeLength, anew.halfedgeLength, 1e-10);
  EXPECT_LT(glm::length(updated.vectorArea - anew.vectorArea), 1e-13);
  // The flips changed them: the check can tell.
  EXPECT_GT(std::abs(anew.area - total.area), 1e-6);
  EXPECT_GT(std::abs(anew.volume - total.volume), 1e-6);
  EXPECT_GT(std::abs(anew.halfedgeLength - total.halfedgeLength), 1e-4);
}

TEST(Geometry, LocalAreaAndVolumeCarryAllOfTheChangeAndTheirFiniteDifferencesMatchTheGradients) {
  PolygonSoup s = test::irregularSphere(2, 1.0, 31);
  SurfaceMesh m{s};
  Random rng(37);
  for (int trial = 0; trial < 20; ++trial) {
    const Index v = Index(rng.next() % m.nVertices());
    const Vec3 p = m.position(v), q = p + test::uniformVector(rng, -0.05, 0.05);
    const double area = totalArea(m), volume = enclosedVolume(m);
    const double dArea = areaAround(m, v, q) - areaAround(m, v, p),
                 dVolume = volumeAround(m, v, q) - volumeAround(m, v, p);
    m.setPosition(v, q);
    EXPECT_NEAR(totalArea(m), area + dArea, 1e-13);
    EXPECT_NEAR(enclosedVolume(m), volume + dVolume, 1e-13);
    EXPECT_LT(test::relativeError(areaGradientFiniteDifference(m, v, 1e-6), areaGradient(m, v)), 1e-7);
    EXPECT_LT(test::relativeError(volumeGradientFiniteDifference(m, v, 1e-6), volumeGradient(m, v)), 1e-7);
  }
}

TEST(Geometry, DegenerateFacesHaveNoNormal) {
  PolygonSoup s;
  s.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0), Vec3(0, 1, 0)};
  s.addFace({0, 1, 2});  // collinear: zero area
  s.addFace({0, 3, 1});
  const SurfaceMesh m{s};
  EXPECT_TRUE(isDegenerateFace(m, 0));
  EXPECT_FALSE(faceNormal(m, 0).has_value());
  ASSERT_TRUE(faceNormal(m, 1).has_value());
  EXPECT_NEAR(glm::length(*faceNormal(m, 1) - Vec3(0, 0, -1)), 0.0, 1e-15);
  EXPECT_EQ(triangleAreaGradient(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0)), Vec3(0.0));
}

TEST(Geometry, TheTriangleFrameIsThePolygonFrameToTheBit) {
  // faceFrame takes triangleFrame for triangles: it must give what the polygon sums give, signed
  // zeros too (coordinates from {−1, −0, 0, 1, 2} make many), on random and axis-aligned triangles.
  Random rng(5);
  const double grid[] = {-1.0, -0.0, 0.0, 1.0, 2.0};
  auto bits = [](const Vec3& v) {
    return std::array<bool, 3>{std::signbit(v.x), std::signbit(v.y), std::signbit(v.z)};
  };
  for (int trial = 0; trial < 4000; ++trial) {
    std::array<Vec3, 3> p;
    for (Vec3& q : p)
      for (int k = 0; k < 3; ++k)
        q[k] = trial % 2 ? grid[rng.next() % 5]
                         : rng.uniform(-1.0, 1.0) * std::pow(10.0, double(int(rng.next() % 40)) - 20.0);
    const FaceFrame t = triangleFrame(p[0], p[1], p[2]);
    const Vec3 sum = vectorArea(p);
    ASSERT_EQ(t.vectorArea, sum) << trial;
    ASSERT_EQ(bits(t.vectorArea), bits(sum)) << trial;
    const double perimeter2 =
        (glm::dot(p[1] - p[0], p[1] - p[0]) + glm::dot(p[2] - p[1], p[2] - p[1])) + glm::dot(p[0] - p[2], p[0] - p[2]);
    ASSERT_EQ(t.area, glm::length(sum)) << trial;
    ASSERT_EQ(t.degenerate, !(t.area > kDegenerateFaceRatio * perimeter2)) << trial;
    if (!t.degenerate) ASSERT_EQ(t.normal, sum / t.area) << trial;
    else
      ASSERT_EQ(t.normal, Vec3(0.0)) << trial;
  }
}

TEST(Geometry, AFaceDegenerateOnlyBecauseItIsSmallIsToldFromAThinOne) {
  // A right triangle with legs `size` and a needle as thin as 1e-12 of its length, at every scale
  // from 1 down to 1e-200: the square of the triangle's area underflows below edges of about 1e-80.
  for (int exponent = 0; exponent >= -200; exponent -= 5) {
    const double size = std::pow(10.0, exponent);
    PolygonSoup s;
    s.positions = {Vec3(0, 0, 0), Vec3(size, 0, 0), Vec3(0, size, 0), Vec3(size, 1e-12 * size, 0)};
    s.addFace({0, 1, 2});
    s.addFace({0, 3, 1});  // the needle
    const SurfaceMesh m{s};
    SCOPED_TRACE(exponent);
    EXPECT_TRUE(isDegenerateFace(m, 1));
    EXPECT_FALSE(degenerateOnlyAtItsSize(m, 1).has_value());  // thin at any size
    if (exponent >= -75) EXPECT_FALSE(isDegenerateFace(m, 0));
    if (exponent <= -85) EXPECT_TRUE(isDegenerateFace(m, 0));  // between, the square is subnormal
    // Degenerate only where it is small, and then said so, with its longest edge, the hypotenuse.
    ASSERT_EQ(degenerateOnlyAtItsSize(m, 0).has_value(), isDegenerateFace(m, 0));
    if (isDegenerateFace(m, 0)) EXPECT_NEAR(*degenerateOnlyAtItsSize(m, 0) / size, std::sqrt(2.0), 1e-12);
  }
  // Down among the subnormal numbers too (their scale capped at 2^1000: 2^1024 overflows).
  for (const double size : {1e-300, 1e-308, 1e-310, 1e-315}) {
    PolygonSoup s;
    s.positions = {Vec3(0, 0, 0), Vec3(size, 0, 0), Vec3(0, size, 0)};
    s.addFace({0, 1, 2});
    const SurfaceMesh m{s};
    SCOPED_TRACE(size);
    EXPECT_TRUE(isDegenerateFace(m, 0));
    ASSERT_TRUE(degenerateOnlyAtItsSize(m, 0).has_value());
    EXPECT_NEAR(*degenerateOnlyAtItsSize(m, 0) / (std::sqrt(2.0) * size), 1.0, 1e-3);  // 1e-315 holds 13 bits
  }
  // A zero face, and a face of zero area at a tiny size, are degenerate at any size.
  PolygonSoup s;
  s.positions = {Vec3(0.0), Vec3(0.0), Vec3(0.0), Vec3(1e-100, 0, 0), Vec3(2e-100, 0, 0)};
  s.addFace({0, 1, 2});
  s.addFace({0, 3, 4});
  const SurfaceMesh m{s};
  EXPECT_FALSE(degenerateOnlyAtItsSize(m, 0).has_value());
  EXPECT_FALSE(degenerateOnlyAtItsSize(m, 1).has_value());
}

}  // namespace
}  // namespace ddg
