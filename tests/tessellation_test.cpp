// Edge flips: other triangles, the same vertices.
#include "tessellation.h"

#include <gtest/gtest.h>

#include <numbers>

#include "fingerprint.h"
#include "geometry.h"
#include "mesh_checks.h"
#include "normals.h"
#include "random.h"
#include "shapes.h"
#include "surfaces.h"
#include "test_util.h"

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

TEST(Tessellation, FlipsGivenTheMeshAlreadyBuiltAreTheFlipsOfTheSoupAlone) {
  // The app hands over the mesh it shows instead of having the soup's connectivity built again.
  PolygonSoup torus = makeShape("torus", {24, Tessellation::RandomFlips, 2}).soup;
  Random rng(3);
  for (Vec3& p : torus.positions)
    p += Vec3(rng.uniform(-0.01, 0.01), rng.uniform(-0.01, 0.01), rng.uniform(-0.01, 0.01));  // not Delaunay everywhere
  const SurfaceMesh mesh{torus};
  PolygonSoup alone = torus, given = torus;
  EXPECT_EQ(flipRandomEdges(alone, 11, 150), flipRandomEdges(given, 11, 150, &mesh));
  EXPECT_EQ(alone.faceVertices, given.faceVertices);
  alone = torus, given = torus;
  const Index a = mesh.tailVertex(40), b = mesh.tipVertex(40);
  ASSERT_TRUE(flipEdge(alone, a, b));
  ASSERT_TRUE(flipEdge(given, a, b, &mesh));
  EXPECT_EQ(alone.faceVertices, given.faceVertices);
  EXPECT_NE(alone.faceVertices, torus.faceVertices);
  for (const RegionTriangulation how : {RegionTriangulation::Delaunay, RegionTriangulation::Random}) {
    alone = torus, given = torus;
    const std::vector<Index> region = faceRegion(mesh, 100, 3);
    const RegionReport r = retriangulateRegion(alone, region, how, 5),
                       q = retriangulateRegion(given, region, how, 5, &mesh);
    EXPECT_EQ(r.flips, q.flips);
    EXPECT_GT(r.flips, 0u);
    EXPECT_EQ(alone.faceVertices, given.faceVertices);
  }
  // Quads split first: the soup's faces change, and the mesh given no longer describes them.
  const PolygonSoup quads = gridPlane(6, 6, true);
  const SurfaceMesh quadMesh{quads};
  PolygonSoup qa = quads, qg = quads;
  const std::vector<Index> region = faceRegion(quadMesh, 14, 1);
  EXPECT_EQ(retriangulateRegion(qa, region, RegionTriangulation::Random, 7).flips,
            retriangulateRegion(qg, region, RegionTriangulation::Random, 7, &quadMesh).flips);
  EXPECT_EQ(qa.faceVertices, qg.faceVertices);
  EXPECT_EQ(qa.faceStart, qg.faceStart);
}

// The faces of a soup, as one fingerprint (their vertex lists and where each begins).
std::uint64_t facesFingerprint(const PolygonSoup& s) {
  auto bytes = [](const std::vector<Index>& v) {
    return std::string_view(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(Index));
  };
  return fingerprint(bytes(s.faceVertices)) ^ fingerprint(bytes(s.faceStart));
}

TEST(Tessellation, ASeedFlipsTheEdgesItFlippedWhenLinksFirstRecordedIt) {
  // A link records its flips by seed (+flips:SEED:COUNT, +region:…:random:SEED): links made by
  // earlier builds, in any browser, must replay the same triangles. These are the faces the code of
  // 6cce329 gave, before its edge bookkeeping and region copy were rewritten.
  const PolygonSoup torus = makeShape("torus", {64, Tessellation::RandomFlips, 1}).soup;
  PolygonSoup flipped = torus;
  EXPECT_EQ(flipRandomEdges(flipped, 7, 200), 200u);
  EXPECT_EQ(facesFingerprint(flipped), 0xc415e7408f5801b1ull);
  PolygonSoup region = torus;
  const RegionReport report =
      retriangulateRegion(region, faceRegion(SurfaceMesh{torus}, 5, 3), RegionTriangulation::Random, 3);
  EXPECT_EQ(report.flips, 60u);
  EXPECT_EQ(facesFingerprint(region), 0x9bbafe851e60dab0ull);
}

}  // namespace
}  // namespace ddg

namespace ddg {
namespace {

// The faces' vertex lists, one vector per face.
std::vector<std::vector<Index>> facesOf(const PolygonSoup& s) {
  std::vector<std::vector<Index>> faces;
  for (Index f = 0; f < s.nFaces(); ++f)
    faces.emplace_back(s.faceVertices.begin() + s.faceStart[f], s.faceVertices.begin() + s.faceStart[f + 1]);
  return faces;
}

TEST(Tessellation, DelaunayRetriangulationOfARegionLeavesEveryInteriorEdgeDelaunay) {
  // A grid with diagonals at random and its points moved at random in the plane (by up to 0.35 of
  // the spacing): no four points cocircular, many edges not Delaunay.
  PolygonSoup s = gridPlane(12, 12, false, Diagonals::Random, 3);
  Random rng(9);
  for (Vec3& p : s.positions) p += Vec3(rng.uniform(-0.03, 0.03), rng.uniform(-0.03, 0.03), 0.0);
  const SurfaceMesh before{s};
  const std::vector<Index> region = faceRegion(before, 130, 2);
  ASSERT_GT(region.size(), 20u);
  PolygonSoup t = s;
  const RegionReport r = retriangulateRegion(t, region, RegionTriangulation::Delaunay);
  EXPECT_GT(r.flips, 0u);
  EXPECT_EQ(r.polygonsSplit, 0u);
  EXPECT_EQ(t.positions, s.positions);  // no vertex moved
  const SurfaceMesh after{t};           // still a valid mesh
  std::vector<std::uint8_t> in(after.nFaces(), 0);
  for (Index f : region) in[f] = 1;  // triangles keep their ids through flips
  std::size_t checked = 0;
  for (Index h = 0; h < after.nHalfedges(); ++h) {
    if (after.isBoundary(h) || !in[after.face(h)] || !in[after.face(after.twin(h))]) continue;
    const Vec3 &a = after.position(after.tailVertex(h)), &b = after.position(after.tipVertex(h));
    const Vec3 &c = after.position(after.tailVertex(after.prev(h))),
               &d = after.position(after.tailVertex(after.prev(after.twin(h))));
    EXPECT_LE(angleBetween(a - c, b - c) + angleBetween(a - d, b - d), std::numbers::pi + 1e-9);
    ++checked;
  }
  EXPECT_GT(checked, 20u);
  // Outside the region, every face is as it was.
  const auto fs = facesOf(s), ft = facesOf(t);
  for (Index f = 0; f < s.nFaces(); ++f)
    if (!in[f]) EXPECT_EQ(fs[f], ft[f]) << "face " << f;
}

TEST(Tessellation, RetriangulatingARegionOfQuadsSplitsOnlyItsPolygons) {
  PolygonSoup s = gridPlane(6, 6, true);
  const std::vector<Index> region = faceRegion(SurfaceMesh{s}, 14, 1);  // a 3 × 3 block of quads
  EXPECT_EQ(region.size(), 9u);
  PolygonSoup t = s;
  const RegionReport r = retriangulateRegion(t, region, RegionTriangulation::Random, 7);
  EXPECT_EQ(r.polygonsSplit, 9u);
  EXPECT_EQ(t.nFaces(), s.nFaces() + 9);  // each quad became two triangles
  const SurfaceMesh m{t};
  std::size_t triangles = 0, quads = 0;
  for (Index f = 0; f < m.nFaces(); ++f) (m.faceDegree(f) == 3 ? triangles : quads) += 1;
  EXPECT_EQ(triangles, 18u);
  EXPECT_EQ(quads, 27u);
  // The same seed gives the same triangles; another seed (almost surely) others.
  PolygonSoup again = s, other = s;
  retriangulateRegion(again, region, RegionTriangulation::Random, 7);
  retriangulateRegion(other, region, RegionTriangulation::Random, 8);
  EXPECT_EQ(again.faceVertices, t.faceVertices);
  EXPECT_NE(other.faceVertices, t.faceVertices);
}

// The app recomputes after flips only the normals of the changed faces' vertices: every scheme's
// normals, Gauss curvature's too, are then those of a full recompute, to the bit.
TEST(Tessellation, AfterFlipsOnlyTheChangedFacesVerticesHaveOtherNormals) {
  PolygonSoup soup = icosphere(3);
  test::jitter(soup, 0.02, 8);  // irregular triangles: the flips change every scheme
  const SurfaceMesh m0{soup};
  const auto normals0 = allVertexNormals(m0);
  for (const std::size_t count : {1, 5, 60}) {
    PolygonSoup flipped = m0.soup();
    ASSERT_EQ(flipRandomEdges(flipped, count, count, &m0), count);
    const SurfaceMesh m1{flipped};
    const auto change = changedTriangles(m0, m1);
    ASSERT_TRUE(change.has_value());
    const auto* changed = &change->vertices;
    EXPECT_TRUE(std::is_sorted(changed->begin(), changed->end()));
    EXPECT_LE(changed->size(), 4 * count);  // a flip changes the two faces of one edge: four vertices
    EXPECT_EQ(change->faces.size(), 2 * count);
    for (Index f = 0, k = 0; f < m1.nFaces(); ++f) {  // the faces listed are those with other vertices
      const bool listed = k < change->faces.size() && change->faces[k] == f;
      k += listed;
      EXPECT_EQ(listed, facePolygon(m0, f) != facePolygon(m1, f)) << "face " << f;
    }
    auto normals = normals0;
    recomputeNormalsAt(m1, *changed, normals);
    const auto full = allVertexNormals(m1);
    std::size_t moved = 0;
    for (std::size_t s = 0; s < kSchemeCount; ++s) {
      EXPECT_EQ(normals[s].normal, full[s].normal) << schemeId(kSchemes[s]) << " after " << count << " flips";
      EXPECT_EQ(normals[s].defined, full[s].defined);
      for (Index v = 0; v < m1.nVertices(); ++v) moved += normals0[s].normal[v] != full[s].normal[v];
    }
    EXPECT_GE(moved, kSchemeCount * count);  // the flips did change normals
  }
  // Nothing to say where the vertices moved, or the faces are others in number or size.
  PolygonSoup moved = m0.soup();
  moved.positions[7].x += 1e-9;
  EXPECT_FALSE(changedTriangles(m0, SurfaceMesh{moved}).has_value());
  EXPECT_FALSE(changedTriangles(m0, SurfaceMesh{icosphere(2)}).has_value());
  const SurfaceMesh quads{cube(2, true)};
  PolygonSoup split = quads.soup();
  retriangulateRegion(split, {0}, RegionTriangulation::Delaunay);
  EXPECT_FALSE(changedTriangles(quads, SurfaceMesh{split}).has_value());
  EXPECT_TRUE(changedTriangles(m0, m0).value().faces.empty());
  EXPECT_TRUE(changedTriangles(m0, m0).value().vertices.empty());
}

// Applies the edit from `before` to `after` to the slots and the lines (rewritten where update says
// alone); false where update declines.
bool applyEdit(const SurfaceMesh& before, const SurfaceMesh& after, EdgeSlots& slots, std::vector<Index>& lines,
               std::size_t& rewritten) {
  const auto change = changedTriangles(before, after);
  EXPECT_TRUE(change.has_value());
  const auto written = slots.update(before, after, *change);
  if (!written) return false;
  EXPECT_TRUE(std::is_sorted(written->begin(), written->end()));
  EXPECT_LE(written->size(), 9 * change->faces.size());
  test::writeLines(after, slots, *written, lines);
  rewritten += written->size();
  return true;
}

// The wireframe after edge flips and region retriangulations is rewritten at the slots of the edges
// the edit changed alone, and lists every edge of the new mesh once.
TEST(Tessellation, EdgeSlotsKeepALineListOfTheEdgesThroughFlipsAndRegions) {
  for (PolygonSoup soup : {icosphere(3), gridPlane(9, 7, false, Diagonals::Random, 3)}) {
    test::jitter(soup, 0.02, 5);
    SurfaceMesh mesh{soup};
    EdgeSlots slots(mesh);
    std::vector<Index> lines = edgeEnds(mesh);
    ASSERT_EQ(test::lineListDifference(mesh, slots, lines), "") << "at first";
    std::size_t rewritten = 0, faces = 0;
    for (int step = 1; step <= 40; ++step) {
      PolygonSoup edited = mesh.soup();
      if (step % 10 == 0)
        retriangulateRegion(edited, faceRegion(mesh, Index(step), 1), RegionTriangulation::Random, std::uint64_t(step),
                            &mesh);
      else
        flipRandomEdges(edited, std::uint64_t(step), std::size_t(1 + step % 7), &mesh);
      SurfaceMesh next{edited, mesh};
      faces += changedTriangles(mesh, next)->faces.size();
      ASSERT_TRUE(applyEdit(mesh, next, slots, lines, rewritten)) << "step " << step;
      mesh = std::move(next);
      ASSERT_EQ(test::lineListDifference(mesh, slots, lines), "") << "after step " << step;
    }
    EXPECT_GT(faces, 100u);
    EXPECT_LE(rewritten, 9 * faces);  // a few slots a changed face, not the mesh's
  }
}

// Any triangle in place of one of a grid's (a boundary edge may gain its twin, or an edge lose one),
// edit after edit: where the edges are as many, the lines rewritten at the slots given are the new
// mesh's edges; where not, update declines and the slots still list the mesh before (and the edges
// are then listed anew, as the app does).
TEST(Tessellation, EdgeSlotsFollowAnyEditOfTheTrianglesOrDecline) {
  const PolygonSoup grid = gridPlane(4, 3, false, Diagonals::Random, 2);
  SurfaceMesh mesh{grid};
  EdgeSlots slots(mesh);
  std::vector<Index> lines = edgeEnds(mesh);
  Random rng(12);
  std::size_t applied = 0, declined = 0, rewritten = 0, unpaired = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    PolygonSoup soup = mesh.soup();
    const Index f = Index(rng.next() % soup.nFaces());
    for (Index j = 0; j < 3; ++j) soup.faceVertices[3 * f + j] = Index(rng.next() % soup.positions.size());
    std::optional<SurfaceMesh> next;
    try {
      next.emplace(soup);
    } catch (const MeshError&) {
      continue;
    }
    if (next->nEdges() != mesh.nEdges()) {
      const EdgeSlots kept = slots;
      ASSERT_FALSE(applyEdit(mesh, *next, slots, lines, rewritten)) << "trial " << trial;
      for (Index h = 0; h < mesh.nHalfedges(); ++h) ASSERT_EQ(slots.slot(h), kept.slot(h)) << "trial " << trial;
      ++declined;
      mesh = std::move(*next), slots = EdgeSlots(mesh), lines = edgeEnds(mesh);  // as the app then lists the edges anew
      continue;
    }
    // An edge of an unchanged face that loses its twin in the edited face: found only through the
    // twins before the edit.
    for (Index h = 0; h < mesh.nHalfedges(); ++h)
      unpaired += h / 3 != f && !mesh.isBoundary(h) && mesh.twin(h) / 3 == f && next->isBoundary(h);
    ASSERT_TRUE(applyEdit(mesh, *next, slots, lines, rewritten)) << "trial " << trial;
    mesh = std::move(*next);
    ASSERT_EQ(test::lineListDifference(mesh, slots, lines), "") << "trial " << trial;
    ++applied;
  }
  EXPECT_GT(applied, 1000u);
  EXPECT_GT(declined, 1000u);
  EXPECT_GT(unpaired, 100u);
}

}  // namespace
}  // namespace ddg
