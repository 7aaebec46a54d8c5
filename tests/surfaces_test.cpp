// The procedural surfaces: valid meshes whose exact normals and curvatures are right.
#include "surfaces.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "geometry.h"
#include "test_util.h"

namespace ddg {
namespace {

TEST(Surfaces, EveryShapeAndTessellationBuildsAValidMeshWithUnitExactNormals) {
  for (std::string_view shape : kShapeIds)
    for (Tessellation t : tessellationsOf(shape)) {
      const ShapeMesh m = makeShape(shape, {0, t, 3});
      SCOPED_TRACE(std::string(shape) + " " + std::string(tessellationId(t)));
      const SurfaceMesh mesh{m.soup};  // throws on any invalid connectivity
      ASSERT_EQ(m.exact.normal.size(), mesh.nVertices());
      for (Index v = 0; v < mesh.nVertices(); ++v) EXPECT_NEAR(glm::length(m.exact.normal[v]), 1.0, 1e-12);
      // Faces turn around the exact normal: each face normal within 60° of its first vertex's.
      for (Index f = 0; f < mesh.nFaces(); ++f)
        EXPECT_LT(test::degrees(*faceNormal(mesh, f), m.exact.normal[mesh.tailVertex(mesh.faceHalfedge(f))]), 60.0)
            << "face " << f;
    }
}

TEST(Surfaces, UnknownShapesAndUnsupportedTessellationsAreRefused) {
  EXPECT_THROW(makeShape("klein-bottle"), std::invalid_argument);
  EXPECT_THROW(makeShape("icosphere", {0, Tessellation::Fans, 1}), std::invalid_argument);
  EXPECT_THROW(makeShape("uv-sphere", {100000, std::nullopt, 1}), std::invalid_argument);
  EXPECT_EQ(tessellationsOf("cube").front(), Tessellation::RandomFlips);  // the cube's default
  for (Tessellation t : kTessellations) EXPECT_EQ(tessellationFromId(tessellationId(t)), t);
}

TEST(Surfaces, ClosedShapesEncloseTheirVolumeAndObeyGaussBonnet) {
  // ∫ K dA = 2πχ, summed with barycentric vertex areas; the volume against the exact solid's.
  struct Case {
    const char* shape;
    double volume, totalK;
  };
  const double pi = std::numbers::pi;
  for (const Case& c :
       {Case{"uv-sphere", 4.0 / 3.0 * pi, 4 * pi}, Case{"ellipsoid", 4.0 / 3.0 * pi * 1.5 * 0.75, 4 * pi},
        Case{"torus", 2 * pi * pi * 1.0 * 0.4 * 0.4, 0.0}, Case{"icosphere", 4.0 / 3.0 * pi, 4 * pi}}) {
    const ShapeMesh m = makeShape(c.shape, {std::string_view(c.shape) == "icosphere" ? 5 : 128, std::nullopt, 1});
    const SurfaceMesh mesh{m.soup};
    EXPECT_NEAR(enclosedVolume(mesh) / c.volume, 1.0, 2e-3) << c.shape;
    double totalK = 0.0;
    for (Index v = 0; v < mesh.nVertices(); ++v) {
      double area = 0.0;
      for (const Index* h = mesh.cornersBegin(v); h != mesh.cornersEnd(v); ++h)
        area += faceArea(mesh, mesh.face(*h)) / 3.0;
      totalK += m.gaussCurvature[v] * area;
    }
    EXPECT_NEAR(totalK, c.totalK, 0.01 * 4 * pi) << c.shape;
  }
}

TEST(Surfaces, MeanCurvatureOfTheSurfacesMatchesTheCotanFormula) {
  // Where the mesh is fine and regular, |∇A| / dual area ≈ 2|H|: a check on every closed-form H.
  for (const char* shape : {"torus", "ellipsoid", "uv-sphere"}) {
    const ShapeMesh m = makeShape(shape, {64, Tessellation::Regular, 1});
    const SurfaceMesh mesh{m.soup};
    double worst = 0.0;
    for (Index v = 0; v < mesh.nVertices(); v += 97) {
      if (mesh.vertexDegree(v) != 6) continue;  // not the uv-sphere's poles
      const double h = glm::length(areaGradientCotan(mesh, v)) / (2.0 * circumcentricDualArea(mesh, v));
      worst = std::max(worst, std::abs(h - std::abs(m.meanCurvature[v])) / std::max(std::abs(m.meanCurvature[v]), 0.2));
    }
    EXPECT_LT(worst, 0.02) << shape;
  }
}

TEST(Surfaces, SameGeometryDifferentTriangulation) {
  // The tessellations of a shape (other than jitter and anisotropic) share every vertex position.
  const ShapeMesh a = makeShape("cylinder", {8, Tessellation::Regular, 1});
  for (Tessellation t : {Tessellation::Alternating, Tessellation::RandomFlips, Tessellation::Fans}) {
    const ShapeMesh b = makeShape("cylinder", {8, t, 5});
    EXPECT_EQ(b.soup.positions, a.soup.positions) << tessellationId(t);
    EXPECT_NE(b.soup.faceVertices, a.soup.faceVertices) << tessellationId(t);
  }
}

TEST(Surfaces, KeepsVerticesSaysWhichTessellationsHaveTheRegularOnesVertices) {
  for (std::string_view shape : kShapeIds)
    for (Tessellation t : tessellationsOf(shape))
      for (int n : {3, 4}) {
        const auto regular = makeShape(shape, {n, Tessellation::Regular, 1});
        const auto other = makeShape(shape, {n, t, 2});
        EXPECT_EQ(keepsVertices(shape, t, n), other.soup.positions == regular.soup.positions)
            << shape << ":" << n << ":" << tessellationId(t);
      }
}

}  // namespace
}  // namespace ddg
