// Ray casts: the hierarchy gives the brute force's answer, before and after vertices move.
#include "ray_cast.h"

#include <gtest/gtest.h>

#include "random.h"
#include "shapes.h"
#include "tessellation.h"
#include "test_util.h"

namespace ddg {
namespace {

// Rays from random points around the mesh toward random points near its middle.
void expectSameHits(const SurfaceMesh& m, const TriangleBvh& bvh, std::uint64_t seed, int rays) {
  Random rng(seed);
  int hits = 0;
  for (int i = 0; i < rays; ++i) {
    const Vec3 o(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-3, 3));
    const Vec3 target(rng.uniform(-0.8, 0.8), rng.uniform(-0.8, 0.8), rng.uniform(-0.8, 0.8));
    const Vec3 d = glm::normalize(target - o);
    const RayHit a = castRayBruteForce(m, o, d), b = bvh.cast(m, o, d);
    ASSERT_EQ(a.face, b.face) << "ray " << i;
    if (a.face == kNone) continue;
    ++hits;
    EXPECT_EQ(a.t, b.t);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(a.triangle[k], b.triangle[k]);
  }
  EXPECT_GT(hits, rays / 4);  // the rays meet the mesh, not only miss it
}

TEST(RayCast, TheHierarchyFindsTheBruteForcesHit) {
  PolygonSoup s = icosphere(3);
  test::jitter(s, 0.02, 3);
  const SurfaceMesh m{s};
  const TriangleBvh bvh(m);
  EXPECT_GT(bvh.nodeCount(), 100u);
  expectSameHits(m, bvh, 1, 2000);
  // Polygon faces are cast as their fans.
  const SurfaceMesh quads{cube(4, /*quads=*/true)};
  expectSameHits(quads, TriangleBvh(quads), 2, 1000);
}

TEST(RayCast, TrianglesSharingOneMortonCellStillFindTheHit) {
  // A far isolated vertex stretches the box the centroids are quantised in: every triangle of the
  // sphere falls in the same few cells (equal codes), and runs of equal codes are halved instead.
  PolygonSoup s = icosphere(3);
  test::jitter(s, 0.02, 7);
  s.positions.push_back(Vec3(1e6, -1e6, 1e6));
  const SurfaceMesh m{s};
  const TriangleBvh bvh(m);
  EXPECT_GT(bvh.nodeCount(), 100u);
  expectSameHits(m, bvh, 8, 1000);
}

TEST(RayCast, RefittingAfterMovesKeepsTheHitsExact) {
  SurfaceMesh m{icosphere(3)};
  TriangleBvh bvh(m);
  Random rng(5);
  for (int move = 0; move < 60; ++move) {
    const Index v = Index(rng.next() % m.nVertices());
    m.setPosition(v, m.position(v) * 1.6);  // far out: a stale box would miss the spike
    bvh.refitAround(m, v);
  }
  expectSameHits(m, bvh, 6, 2000);
}

TEST(RayCast, RefittingToFlippedTrianglesKeepsTheHitsExact) {
  // Edge flips keep the faces (as many, each a triangle) but give them other vertices: the
  // hierarchy refitted to the flipped mesh gives its brute force's hits; built on other face sizes,
  // it refuses, unchanged.
  PolygonSoup s = icosphere(3);
  test::jitter(s, 0.02, 11);
  const SurfaceMesh before{s};
  TriangleBvh bvh(before);
  ASSERT_EQ(flipRandomEdges(s, 4, 300), 300u);
  const SurfaceMesh flipped{s};
  ASSERT_TRUE(bvh.refit(flipped));
  expectSameHits(flipped, bvh, 12, 2000);
  const SurfaceMesh quads{cube(4, /*quads=*/true)};
  EXPECT_FALSE(bvh.refit(quads));
  expectSameHits(flipped, bvh, 13, 500);
}

TEST(RayCast, RefittingOnlyTheFlippedFacesKeepsTheHitsExact) {
  // The app refits only the faces that flips changed: their triangles and the boxes above them.
  PolygonSoup s = icosphere(3);
  test::jitter(s, 0.08, 12);
  const SurfaceMesh before{s};
  TriangleBvh bvh(before);
  ASSERT_EQ(flipRandomEdges(s, 5, 200, &before), 200u);
  const SurfaceMesh flipped{s};
  const auto change = changedTriangles(before, flipped);
  ASSERT_TRUE(change && change->faces.size() == 400u);
  ASSERT_TRUE(bvh.refitFaces(flipped, change->faces));
  expectSameHits(flipped, bvh, 14, 4000);
  const SurfaceMesh quads{cube(4, /*quads=*/true)};
  EXPECT_FALSE(bvh.refitFaces(quads, {0}));
  expectSameHits(flipped, bvh, 15, 500);
}

TEST(RayCast, AMissIsReportedAsNoFace) {
  const SurfaceMesh m{icosphere(1)};
  const RayHit hit = TriangleBvh(m).cast(m, Vec3(5, 5, 5), Vec3(1, 0, 0));
  EXPECT_EQ(hit.face, kNone);
  EXPECT_EQ(hit.t, INFINITY);
}

}  // namespace
}  // namespace ddg
