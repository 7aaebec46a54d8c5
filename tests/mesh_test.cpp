// Connectivity and validation of SurfaceMesh.
#include "mesh.h"

#include <array>
#include <cmath>
#include <optional>

#include <gtest/gtest.h>

#include "mesh_checks.h"
#include "random.h"
#include "shapes.h"
#include "tessellation.h"

namespace ddg {
namespace {

MeshError::Kind kindOf(const PolygonSoup& soup) {
  try {
    SurfaceMesh m{soup};
  } catch (const MeshError& e) {
    return e.kind;
  }
  ADD_FAILURE() << "no MeshError";
  return MeshError::Kind::NoFaces;
}

PolygonSoup square() {
  PolygonSoup s;
  s.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)};
  return s;
}

TEST(SurfaceMesh, ClosedIcosphereHasEveryHalfedgePairedAndEulerCharacteristicTwo) {
  const SurfaceMesh m{icosphere(2)};
  for (Index h = 0; h < m.nHalfedges(); ++h) {
    ASSERT_FALSE(m.isBoundary(h));
    EXPECT_EQ(m.twin(m.twin(h)), h);
    EXPECT_EQ(m.tailVertex(m.twin(h)), m.tipVertex(h));
    EXPECT_EQ(m.tipVertex(m.twin(h)), m.tailVertex(h));
    EXPECT_EQ(m.next(m.prev(h)), h);
  }
  EXPECT_EQ(int(m.nVertices()) - int(m.nEdges()) + int(m.nFaces()), 2);
  for (Index v = 0; v < m.nVertices(); ++v) EXPECT_FALSE(m.isBoundaryVertex(v));
}

TEST(SurfaceMesh, GridHasBoundaryLoopAndEulerCharacteristicOne) {
  const int n = 5;
  const SurfaceMesh m{gridPlane(n, n, /*quads=*/true)};
  std::size_t boundaryHalfedges = 0;
  for (Index h = 0; h < m.nHalfedges(); ++h) boundaryHalfedges += m.isBoundary(h);
  EXPECT_EQ(boundaryHalfedges, std::size_t(4 * n));
  EXPECT_EQ(int(m.nVertices()) - int(m.nEdges()) + int(m.nFaces()), 1);
  EXPECT_TRUE(m.isBoundaryVertex(0));
  EXPECT_FALSE(m.isBoundaryVertex(Index((n + 1) * 2 + 2)));  // an interior vertex
  EXPECT_FALSE(m.isTriangleMesh());
}

TEST(SurfaceMesh, HalfedgeWalkAroundAFaceReturnsToTheStart) {
  const SurfaceMesh m{cube(2, /*quads=*/true)};
  for (Index f = 0; f < m.nFaces(); ++f) {
    Index h = m.faceHalfedge(f), steps = 0;
    do {
      EXPECT_EQ(m.face(h), f);
      h = m.next(h);
      ++steps;
    } while (h != m.faceHalfedge(f));
    EXPECT_EQ(steps, m.faceDegree(f));
  }
}

TEST(SurfaceMesh, IsolatedVerticesAreTolerated) {
  PolygonSoup s = square();
  s.positions.push_back(Vec3(5, 5, 5));
  s.addFace({0, 1, 2, 3});
  const SurfaceMesh m{s};
  EXPECT_TRUE(m.isIsolated(4));
  EXPECT_EQ(m.vertexDegree(0), 1u);
}

TEST(SurfaceMesh, NonManifoldVertexIsToleratedAndReachesBothFans) {
  // Two triangles touching only at vertex 0.
  PolygonSoup s;
  s.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(-1, 0, 0), Vec3(0, -1, 0)};
  s.addFace({0, 1, 2});
  s.addFace({0, 3, 4});
  const SurfaceMesh m{s};
  EXPECT_EQ(m.vertexDegree(0), 2u);
}

TEST(SurfaceMesh, RejectsNoFaces) { EXPECT_EQ(kindOf(square()), MeshError::Kind::NoFaces); }

TEST(SurfaceMesh, RejectsFaceWithTwoVertices) {
  PolygonSoup s = square();
  s.addFace({0, 1});
  EXPECT_EQ(kindOf(s), MeshError::Kind::FaceTooSmall);
}

TEST(SurfaceMesh, RejectsIndexOutOfRange) {
  PolygonSoup s = square();
  s.addFace({0, 1, 4});
  EXPECT_EQ(kindOf(s), MeshError::Kind::IndexOutOfRange);
}

TEST(SurfaceMesh, RejectsFaceRepeatingAVertex) {
  PolygonSoup s = square();
  s.addFace({0, 1, 2, 1});
  EXPECT_EQ(kindOf(s), MeshError::Kind::RepeatedVertex);
  // Large faces take the sorting path.
  PolygonSoup big;
  std::vector<Index> loop;
  for (Index i = 0; i < 40; ++i) {
    big.positions.push_back(Vec3(std::cos(i * 0.1), std::sin(i * 0.1), 0));
    loop.push_back(i);
  }
  loop[30] = 7;
  big.addFace(loop);
  EXPECT_EQ(kindOf(big), MeshError::Kind::RepeatedVertex);
}

TEST(SurfaceMesh, RejectsEdgeSharedByThreeFaces) {
  PolygonSoup s;
  s.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, -1, 0), Vec3(0, 0, 1)};
  s.addFace({0, 1, 2});
  s.addFace({1, 0, 3});
  s.addFace({0, 1, 4});
  try {
    SurfaceMesh m{s};
    FAIL();
  } catch (const MeshError& e) {
    EXPECT_EQ(e.kind, MeshError::Kind::NonManifoldEdge);
    EXPECT_NE(std::string(e.what()).find("shared by 3 faces"), std::string::npos) << e.what();
  }
}

TEST(SurfaceMesh, RejectsInconsistentOrientation) {
  PolygonSoup s = square();
  s.addFace({0, 1, 2});
  s.addFace({0, 2, 3});
  EXPECT_NO_THROW(SurfaceMesh{s});
  PolygonSoup flipped = square();
  flipped.addFace({0, 1, 2});
  flipped.addFace({0, 3, 2});  // runs through 2→0, as the first face does
  EXPECT_EQ(kindOf(flipped), MeshError::Kind::InconsistentOrientation);
}

TEST(SurfaceMesh, RejectsDuplicatedFace) {
  PolygonSoup s = square();
  s.addFace({0, 1, 2});
  s.addFace({0, 1, 2});
  EXPECT_EQ(kindOf(s), MeshError::Kind::InconsistentOrientation);
}

TEST(SurfaceMesh, RejectsNonFiniteCoordinates) {
  PolygonSoup s = square();
  s.addFace({0, 1, 2, 3});
  s.positions[2].y = std::nan("");
  EXPECT_EQ(kindOf(s), MeshError::Kind::NonFiniteCoordinate);
  s.positions[2].y = INFINITY;
  EXPECT_EQ(kindOf(s), MeshError::Kind::NonFiniteCoordinate);
  s.positions[2].y = 2e75;
  EXPECT_EQ(kindOf(s), MeshError::Kind::CoordinateTooLarge);
  s.positions[2].y = 1;
  SurfaceMesh m{s};
  EXPECT_THROW(m.setPosition(1, Vec3(0, 0, -1e76)), MeshError);
  EXPECT_THROW(m.setPosition(1, Vec3(0, NAN, 0)), MeshError);
  EXPECT_EQ(m.position(1), Vec3(1, 0, 0));
}

TEST(SurfaceMesh, BuiltLikeAnotherMeshAfterFlipsItIsTheMeshBuiltAnew) {
  for (const PolygonSoup& shape : {icosphere(3), gridPlane(9, 7, false, Diagonals::Random, 3)}) {
    const SurfaceMesh like{shape};
    for (std::size_t flips : {1, 5, 40, 2000}) {  // 2000: more faces changed than the local pairing takes
      PolygonSoup soup = shape;
      ASSERT_GT(flipRandomEdges(soup, flips, flips, &like), 0u);
      const SurfaceMesh anew{soup}, fromLike{soup, like};
      EXPECT_EQ(test::connectivityDifference(fromLike, anew), "");
      EXPECT_NE(fromLike.connectivityId(), like.connectivityId());
      EXPECT_EQ(fromLike.positions(), anew.positions());
    }
    PolygonSoup region = shape;
    retriangulateRegion(region, faceRegion(like, 7, 2), RegionTriangulation::Random, 4, &like);
    EXPECT_EQ(test::connectivityDifference(SurfaceMesh(region, like), SurfaceMesh{region}), "");
  }
}

// Any triangle in place of one of a grid's: the same mesh as built anew, or the same error.
TEST(SurfaceMesh, BuiltLikeAnotherMeshAfterAnyEditItHasTheSameMeshOrTheSameError) {
  const PolygonSoup grid = gridPlane(4, 3, false, Diagonals::Random, 2);
  const SurfaceMesh like{grid};
  Random rng(11);
  std::size_t valid = 0, boundaryPaired = 0;
  std::array<std::size_t, 8> errors{};
  for (int trial = 0; trial < 3000; ++trial) {
    PolygonSoup soup = grid;
    const int edits = 1 + int(rng.next() % 2);
    for (int k = 0; k < edits; ++k) {
      const Index f = Index(rng.next() % grid.nFaces());
      for (Index j = 0; j < 3; ++j)
        soup.faceVertices[3 * f + j] = Index(rng.next() % (grid.positions.size() + 1));  // one past: out of range
    }
    std::optional<SurfaceMesh> anew;
    std::optional<MeshError> anewError, likeError;
    try {
      anew.emplace(soup);
    } catch (const MeshError& e) {
      anewError = e;
    }
    try {
      const SurfaceMesh fromLike(soup, like);
      ASSERT_TRUE(anew) << "trial " << trial << ": built like the grid, but anew: " << anewError->what();
      EXPECT_EQ(test::connectivityDifference(fromLike, *anew), "");
      ++valid;
      for (Index h = 0; h < like.nHalfedges(); ++h)
        boundaryPaired += like.isBoundary(h) && !fromLike.isBoundary(h) && like.face(h) == fromLike.face(h) &&
                          soup.faceVertices[h] == grid.faceVertices[h];
    } catch (const MeshError& e) {
      likeError = e;
    }
    if (likeError) {
      ASSERT_TRUE(anewError) << "trial " << trial << ": " << likeError->what();
      EXPECT_EQ(likeError->kind, anewError->kind);
      EXPECT_EQ(std::string(likeError->what()), anewError->what());
      EXPECT_EQ(likeError->face, anewError->face);
      EXPECT_EQ(likeError->vertex, anewError->vertex);
      EXPECT_EQ(likeError->faces, anewError->faces);
      ++errors[std::size_t(likeError->kind)];
    }
  }
  // Each way out was taken: valid meshes (some with a boundary edge of the grid's paired now), and
  // each error a triangle in place of another can make.
  EXPECT_GT(valid, 100u);
  EXPECT_GT(boundaryPaired, 0u);
  for (auto kind : {MeshError::Kind::IndexOutOfRange, MeshError::Kind::RepeatedVertex, MeshError::Kind::NonManifoldEdge,
                    MeshError::Kind::InconsistentOrientation})
    EXPECT_GT(errors[std::size_t(kind)], 0u) << int(kind);
}

TEST(SurfaceMesh, BuiltLikeAnotherMeshItChecksThePositionsToo) {
  const PolygonSoup sphere = icosphere(1);
  const SurfaceMesh like{sphere};
  PolygonSoup soup = sphere;
  soup.positions[5].z = NAN;
  try {
    SurfaceMesh m(soup, like);
    FAIL();
  } catch (const MeshError& e) {
    EXPECT_EQ(e.kind, MeshError::Kind::NonFiniteCoordinate);
    EXPECT_EQ(e.vertex, 5);
  }
}

}  // namespace
}  // namespace ddg
