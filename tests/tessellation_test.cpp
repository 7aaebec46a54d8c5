// Edge flips: other triangles, the same vertices.
#include "tessellation.h"

#include <gtest/gtest.h>

#include "shapes.h"

namespace ddg {
namespace {

bool hasEdge(const SurfaceMesh& m, Index a, Index b) {
  for (Index h = 0; h < m.nHalfedges(); ++h)
    if ((m.tailVertex(h) == a && m.tipVertex(h) == b) || (m.tailVertex(h) == b && m.tipVertex(h) == a)) return true;
  return false;
}

TEST(Tessellation, FlipEdgeTurnsTheDiagonalOfAQuad) {
  PolygonSoup s;
  s.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)};
  s.addFace({0, 1, 2});
  s.addFace({0, 2, 3});
  const auto positions = s.positions;
  ASSERT_TRUE(flipEdge(s, 0, 2));
  const SurfaceMesh m{s};  // still a valid, consistently oriented mesh
  EXPECT_TRUE(hasEdge(m, 1, 3));
  EXPECT_FALSE(hasEdge(m, 0, 2));
  EXPECT_EQ(s.positions, positions);
  EXPECT_FALSE(flipEdge(s, 0, 1));  // a boundary edge
  EXPECT_FALSE(flipEdge(s, 0, 2));  // no longer an edge
}

TEST(Tessellation, FlipEdgeRefusesWhenTheOtherDiagonalIsAnEdgeOrAFaceIsNoTriangle) {
  // A tetrahedron: the other diagonal of every edge is an edge already.
  PolygonSoup t;
  t.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
  t.addFace({0, 2, 1});
  t.addFace({0, 1, 3});
  t.addFace({1, 2, 3});
  t.addFace({0, 3, 2});
  const auto faces = t.faceVertices;
  EXPECT_FALSE(flipEdge(t, 0, 1));
  EXPECT_EQ(t.faceVertices, faces);
  PolygonSoup q = cube(1, /*quads=*/true);
  EXPECT_FALSE(flipEdge(q, q.faceVertices[0], q.faceVertices[1]));
}

TEST(Tessellation, RandomFlipsKeepAValidMeshAndEveryVertex) {
  PolygonSoup s = icosphere(2);
  const auto positions = s.positions;
  const std::size_t flipped = flipRandomEdges(s, 5, 40);
  EXPECT_EQ(flipped, 40u);
  EXPECT_NO_THROW(SurfaceMesh{s});
  EXPECT_EQ(s.positions, positions);
  PolygonSoup same = icosphere(2);
  flipRandomEdges(same, 5, 40);
  EXPECT_EQ(same.faceVertices, s.faceVertices);  // the seed names the result
}

}  // namespace
}  // namespace ddg
