// The five vertex normals.
#include "normals.h"

#include <algorithm>

#include <gtest/gtest.h>

#include "surfaces.h"
#include "test_util.h"

namespace ddg {
namespace {

using test::degrees;

TEST(Normals, SchemeIdsRoundTrip) {
  for (Scheme s : kSchemes) EXPECT_EQ(schemeFromId(schemeId(s)), s);
  EXPECT_FALSE(schemeFromId("gouraud").has_value());
  EXPECT_EQ(schemeId(Scheme::MeanCurvature), "mean-curvature");
}

TEST(Normals, AllSchemesAreUnitAndRadialOnAFineSphere) {
  const SurfaceMesh m{icosphere(4, 2.0)};
  const auto all = allVertexNormals(m);
  for (std::size_t s = 0; s < kSchemeCount; ++s)
    for (Index v = 0; v < m.nVertices(); ++v) {
      ASSERT_TRUE(all[s].defined[v]);
      EXPECT_NEAR(glm::length(all[s].normal[v]), 1.0, 1e-14);
      // Mean-curvature included: oriented by the area gradient, so outward here.
      EXPECT_LT(degrees(all[s].normal[v], m.position(v)), 1.0) << schemeId(kSchemes[s]) << " vertex " << v;
    }
}

TEST(Normals, PerVertexFunctionsEqualTheWholeMeshPass) {
  PolygonSoup s = cube(3, /*quads=*/false, Diagonals::Random, 2);
  test::jitter(s, 0.05, 4);
  const SurfaceMesh m{s};
  const auto all = allVertexNormals(m);
  using Fn = std::optional<Vec3> (*)(const SurfaceMesh&, Index);
  const std::array<Fn, kSchemeCount> fns = {normalEquallyWeighted, normalAreaWeighted,    normalAngleWeighted,
                                            normalMeanCurvature,   normalSphereInscribed, normalGaussCurvature};
  for (std::size_t k = 0; k < kSchemeCount; ++k) {
    const VertexNormals one = vertexNormals(m, kSchemes[k]);
    for (Index v = 0; v < m.nVertices(); ++v) {
      const auto n = fns[k](m, v);
      ASSERT_EQ(n.has_value(), bool(all[k].defined[v]));
      ASSERT_EQ(one.defined[v], all[k].defined[v]);
      if (n) {
        EXPECT_LT(glm::length(*n - all[k].normal[v]), 1e-14);
        EXPECT_EQ(one.normal[v], all[k].normal[v]);
        EXPECT_EQ(vertexNormal(m, v, kSchemes[k]), n);
      }
    }
  }
}

// Max (1999): exact when the vertex and its neighbours lie on a sphere, however irregular the triangles.
TEST(Normals, SphereInscribedIsExactOnInscribedMeshes) {
  for (auto [r, c, seed] :
       {std::tuple{1.0, Vec3(0.0), 1}, std::tuple{0.7, Vec3(3, -2, 1), 2}, std::tuple{25.0, Vec3(-40, 7, 0.5), 3}}) {
    const SurfaceMesh m{test::irregularSphere(3, r, seed, c)};
    const VertexNormals n = vertexNormals(m, Scheme::SphereInscribed);
    const VertexNormals u = vertexNormals(m, Scheme::EquallyWeighted);
    double worst = 0.0, worstEqually = 0.0;
    for (Index v = 0; v < m.nVertices(); ++v) {
      ASSERT_TRUE(n.defined[v]);
      worst = std::max(worst, degrees(n.normal[v], m.position(v) - c));
      worstEqually = std::max(worstEqually, degrees(u.normal[v], m.position(v) - c));
    }
    EXPECT_LT(worst, 1e-9) << "r = " << r;
    EXPECT_GT(worstEqually, 0.1);  // the irregularity is real: the simplest scheme is off
  }
}

// Each face meets the corner with total angle π/2, whatever its triangulation.
TEST(Normals, AngleWeightedAtACubeCornerIsTheDiagonalForAnyTriangulation) {
  const Vec3 diagonal = glm::normalize(Vec3(1, 1, 1));
  std::vector<Vec3> equally;
  for (int n : {1, 2, 3})
    for (Diagonals d : {Diagonals::Regular, Diagonals::Alternating, Diagonals::Random})
      for (std::uint64_t seed : {1, 2, 3}) {
        const SurfaceMesh m{cube(n, false, d, seed)};
        Index corner = kNone;
        for (Index v = 0; v < m.nVertices(); ++v)
          if (m.position(v) == Vec3(1, 1, 1)) corner = v;
        ASSERT_NE(corner, kNone);
        const auto a = normalAngleWeighted(m, corner);
        ASSERT_TRUE(a.has_value());
        EXPECT_LT(degrees(*a, diagonal), 1e-12);
        equally.push_back(*normalEquallyWeighted(m, corner));
      }
  double spread = 0.0;
  for (const Vec3& e : equally) spread = std::max(spread, degrees(e, equally.front()));
  EXPECT_GT(spread, 5.0);  // equally weighted depends on how many triangles meet there
}

// The star of an interior vertex has the vector area of its ring of neighbours (Exercise 2.2), so the
// area-weighted normal there stays put wherever the vertex moves (the app's panel says so); the
// others turn, and so do the neighbours' area-weighted normals.
TEST(Normals, AreaWeightedNormalOfAnInteriorVertexDoesNotDependOnWhereItIs) {
  Random rng(21);
  for (bool quads : {false, true}) {
    PolygonSoup soup = cube(3, quads);
    test::jitter(soup, 0.05, 4);  // non-planar quads too
    SurfaceMesh m{soup};
    for (Index v = 0; v < m.nVertices(); v += 7) {
      const Vec3 home = m.position(v), area0 = *normalAreaWeighted(m, v), equally0 = *normalEquallyWeighted(m, v);
      const Index neighbour = m.tipVertex(*m.cornersBegin(v));
      const Vec3 ofNeighbour0 = *normalAreaWeighted(m, neighbour);
      double equallyTurned = 0.0, neighbourTurned = 0.0;
      for (int trial = 0; trial < 5; ++trial) {
        m.setPosition(v, home + test::uniformVector(rng, -0.1, 0.1));
        const auto area = normalAreaWeighted(m, v);
        ASSERT_TRUE(area.has_value());
        EXPECT_LT(degrees(*area, area0), 1e-9) << "vertex " << v << (quads ? " (quads)" : "");
        equallyTurned = std::max(equallyTurned, degrees(*normalEquallyWeighted(m, v), equally0));
        neighbourTurned = std::max(neighbourTurned, degrees(*normalAreaWeighted(m, neighbour), ofNeighbour0));
      }
      EXPECT_GT(equallyTurned, 0.1);
      EXPECT_GT(neighbourTurned, 0.1);
      m.setPosition(v, home);
    }
  }
}

TEST(Normals, MeanCurvatureIsUndefinedOnTheInteriorOfAFlatGrid) {
  for (bool quads : {false, true}) {
    PolygonSoup s = gridPlane(6, 6, quads, Diagonals::Random, 8);
    // Move vertices within the plane only: still flat, no longer regular.
    Random rng(3);  // the same grid on every platform (std's distributions differ between libstdc++ and libc++)
    for (Vec3& p : s.positions) {
      const double dx = rng.uniform(-0.03, 0.03),
                   dy = rng.uniform(-0.03, 0.03);  // in this order (call arguments are unsequenced)
      p += Vec3(dx, dy, 0);
    }
    const SurfaceMesh m{s};
    const VertexNormals h = vertexNormals(m, Scheme::MeanCurvature);
    const VertexNormals a = vertexNormals(m, Scheme::AngleWeighted);
    for (Index v = 0; v < m.nVertices(); ++v) {
      ASSERT_TRUE(a.defined[v]);
      EXPECT_LT(degrees(a.normal[v], Vec3(0, 0, 1)), 1e-12);
      if (m.isBoundaryVertex(v)) {
        // On the boundary the area gradient is the in-plane pull of the boundary edges.
        ASSERT_TRUE(h.defined[v]);
        EXPECT_NEAR(h.normal[v].z, 0.0, 1e-12);
      } else {
        EXPECT_FALSE(h.defined[v]) << "vertex " << v;
        EXPECT_EQ(h.normal[v], Vec3(0.0));  // zero, not NaN, not an arbitrary direction
      }
    }
  }
}

TEST(Normals, PolygonMeshesUseThePolygonsVectorArea) {
  // A quad cube: at a corner three quads meet, each at angle π/2, and three edges of dihedral angle
  // π/2: every scheme gives the diagonal, by symmetry.
  const SurfaceMesh m{cube(1, /*quads=*/true)};
  const auto all = allVertexNormals(m);
  for (Index v = 0; v < m.nVertices(); ++v)
    for (std::size_t s = 0; s < kSchemeCount; ++s) {
      ASSERT_TRUE(all[s].defined[v]);
      EXPECT_LT(degrees(all[s].normal[v], m.position(v)), 1e-12) << schemeId(kSchemes[s]);
    }
  // A non-planar quad alone: its normal is its vector area's direction, at every corner.
  PolygonSoup q;
  q.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0.3), Vec3(1, 1, 0), Vec3(0, 1, 0.3)};
  q.addFace({0, 1, 2, 3});
  const SurfaceMesh quad{q};
  const Vec3 expected = glm::normalize(vectorArea(q.positions));
  for (Index v = 0; v < 4; ++v) {
    EXPECT_LT(degrees(*normalEquallyWeighted(quad, v), expected), 1e-12);
    EXPECT_LT(degrees(*normalAngleWeighted(quad, v), expected), 1e-12);
  }
}

TEST(Normals, BoundaryVerticesOfAFlatPatchPointUp) {
  const SurfaceMesh m{gridPlane(3, 3, false, Diagonals::Alternating)};
  for (Scheme s : {Scheme::EquallyWeighted, Scheme::AreaWeighted, Scheme::AngleWeighted, Scheme::SphereInscribed})
    for (Index v = 0; v < m.nVertices(); ++v) {
      const auto n = vertexNormal(m, v, s);
      ASSERT_TRUE(n.has_value()) << schemeId(s);
      EXPECT_LT(degrees(*n, Vec3(0, 0, 1)), 1e-12);
    }
}

TEST(Normals, ANonManifoldVertexTakesItsNormalsOverAllItsFaces) {
  // Two fans touching only at vertex 0, one flat (normal +z), one tilted: the vertex's normal is the
  // weighted sum over both, as if they were one fan.
  PolygonSoup s;
  s.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(-1, 0, 0), Vec3(0, -1, 1)};
  s.addFace({0, 1, 2});
  s.addFace({0, 3, 4});
  const SurfaceMesh m{s};
  const Vec3 n0 = *faceNormal(m, 0), n1 = *faceNormal(m, 1);
  EXPECT_LT(degrees(*normalEquallyWeighted(m, 0), n0 + n1), 1e-12);
  EXPECT_LT(degrees(*normalAreaWeighted(m, 0), faceVectorArea(m, 0) + faceVectorArea(m, 1)), 1e-12);
}

TEST(Normals, LocalUpdatesAfterRandomMovesEqualAFullRecompute) {
  for (const char* which : {"sphere", "quads"}) {
    PolygonSoup s = std::string(which) == "sphere" ? test::irregularSphere(2, 1.0, 23) : cube(3, /*quads=*/true);
    SurfaceMesh m{s};
    auto normals = allVertexNormals(m);
    Random rng(29);
    for (int move = 0; move < 200; ++move) {
      const Index v = Index(rng.next() % m.nVertices());
      m.setPosition(v, m.position(v) + Vec3(rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1)));
      const auto affected = updateNormalsAround(m, v, normals);
      EXPECT_GE(affected.size(), m.vertexDegree(v) + 1);
    }
    const auto full = allVertexNormals(m);
    for (std::size_t k = 0; k < kSchemeCount; ++k)
      for (Index v = 0; v < m.nVertices(); ++v) {
        ASSERT_EQ(normals[k].defined[v], full[k].defined[v])
            << which << " " << schemeId(kSchemes[k]) << " vertex " << v;
        EXPECT_LT(glm::length(normals[k].normal[v] - full[k].normal[v]), 1e-14)
            << which << " " << schemeId(kSchemes[k]);
      }
  }
}

TEST(Normals, LocalUpdatesOnATriangleMeshAreBitExact) {
  // The triangle kernel's per-vertex code adds each vertex's corner terms in the order the pass does.
  SurfaceMesh m{test::irregularSphere(3, 1.0, 31)};
  auto normals = allVertexNormals(m);
  Random rng(37);
  for (int move = 0; move < 100; ++move) {
    const Index v = Index(rng.next() % m.nVertices());
    m.setPosition(v, m.position(v) * (1.0 + rng.uniform(-0.2, 0.2)));
    updateNormalsAround(m, v, normals);
  }
  const auto full = allVertexNormals(m);
  for (std::size_t k = 0; k < kSchemeCount; ++k) {
    EXPECT_EQ(normals[k].defined, full[k].defined) << schemeId(kSchemes[k]);
    EXPECT_EQ(normals[k].normal, full[k].normal) << schemeId(kSchemes[k]);
  }
}

// How many threads the pass starts when asked for `threads` on a large enough mesh: the WebAssembly
// build without pthreads (core_tests_wasm), one; with them (core_tests_wasm_threads), up to its
// workers and the calling thread.
unsigned threadsStarted([[maybe_unused]] unsigned threads) {
#if defined(__EMSCRIPTEN__) && !defined(__EMSCRIPTEN_PTHREADS__)
  return 1u;
#elif defined(__EMSCRIPTEN_PTHREADS__)
  return std::min(threads, unsigned(NL_WASM_THREADS));
#else
  return threads;
#endif
}

// The soup with its vertices numbered at random (vertex v becomes to[v]) and `isolated` more vertices
// at (7, 7, 7) that no face uses.
PolygonSoup renumbered(const PolygonSoup& s, std::uint64_t seed, Index isolated, std::vector<Index>& to) {
  Random rng(seed);
  to.resize(s.positions.size() + isolated);
  for (Index v = 0; v < to.size(); ++v) to[v] = v;
  for (Index v = Index(to.size()) - 1; v > 0; --v) std::swap(to[v], to[rng.next() % (v + 1)]);
  PolygonSoup out;
  out.positions.resize(to.size(), Vec3(7.0));
  for (Index v = 0; v < s.positions.size(); ++v) out.positions[to[v]] = s.positions[v];
  out.faceStart = s.faceStart;
  for (Index i : s.faceVertices) out.faceVertices.push_back(to[i]);
  return out;
}

// The pass on `threads` threads of the five, of a subset without code of its own (computed with
// all schemes), and of each cheap scheme alone: to the bit the reference's.
void expectThePassesAnswer(const SurfaceMesh& m, const std::array<VertexNormals, kSchemeCount>& reference,
                           NormalsWorkspace& ws, unsigned threads, const std::string& how) {
  using S = Scheme;
  std::array<VertexNormals, kSchemeCount> out;
  // The five of the homework, then a subset without code of its own (computed with all schemes).
  vertexNormalsInto(m, {S::EquallyWeighted, S::AreaWeighted, S::AngleWeighted, S::MeanCurvature, S::SphereInscribed},
                    ws, out, threads);
  ASSERT_EQ(ws.threads, threadsStarted(threads));  // the threads did start
  for (std::size_t k = 0; k < 5; ++k) {
    ASSERT_EQ(out[k].defined, reference[k].defined) << how << schemeId(kSchemes[k]);
    ASSERT_EQ(out[k].normal, reference[k].normal) << how << schemeId(kSchemes[k]);
  }
  std::array<VertexNormals, kSchemeCount> pair;
  vertexNormalsInto(m, {S::AngleWeighted, S::GaussCurvature}, ws, pair, threads);
  EXPECT_TRUE(pair[0].normal.empty());  // not asked, not written
  for (std::size_t k : {std::size_t(2), std::size_t(5)}) {
    ASSERT_EQ(pair[k].defined, reference[k].defined);
    ASSERT_EQ(pair[k].normal, reference[k].normal) << how << schemeId(kSchemes[k]);
  }
  for (std::size_t k : {std::size_t(0), std::size_t(1),
                        std::size_t(4)}) {  // one cheap scheme alone (area and sphere face by face in WebAssembly)
    std::array<VertexNormals, kSchemeCount> one;
    vertexNormalsInto(m, {kSchemes[k]}, ws, one, threads);
    ASSERT_EQ(one[k].normal, reference[k].normal) << how << schemeId(kSchemes[k]);
  }
}

TEST(Normals, ThreadsAndSchemeSubsetsGiveThePassesAnswerToTheBit) {
  // Large enough (81,920 faces) for the pass to start two threads (32,768 faces each at least);
  // jittered so that the vertices' sums differ in every digit. Faces with corners of both threads'
  // vertices are computed by both, each adding only its own vertices' corners.
  PolygonSoup s = icosphere(6);
  test::jitter(s, 0.002, 41);
  const SurfaceMesh m{s};
  const auto reference = allVertexNormals(m);
  using S = Scheme;
  NormalsWorkspace ws;
  std::array<VertexNormals, kSchemeCount> out;
  // And with the normals written past the caches (non-temporal stores, x86-64 with AVX2: large
  // meshes' normals of several schemes), forced here: the same normals.
  const std::size_t streamAbove = ws.streamNormalsAbove;
  for (unsigned run = 0; run < 4; ++run) {
    const unsigned threads = 1 + run % 2;
    ws.streamNormalsAbove = run < 2 ? streamAbove : 0;
    const std::string how = std::to_string(threads) + (run < 2 ? " threads, " : " threads, streamed, ");
    expectThePassesAnswer(m, reference, ws, threads, how);
  }
  ws.streamNormalsAbove = streamAbove;
  // Vertices numbered at random, and two isolated ones: most faces now have corners of both threads'
  // vertices, and are computed by both.
  std::vector<Index> to;
  const PolygonSoup shuffled = renumbered(s, 43, 2, to);
  // Each pass leaves its sums zero for the next (which does not clear them): the calls above changed
  // the stride and the thread count between them, and the one below has more vertices.
  EXPECT_TRUE(ws.sumsZero);
  EXPECT_EQ(std::count(ws.triangleSums.begin(), ws.triangleSums.end(), 0.0), std::ptrdiff_t(ws.triangleSums.size()));
  const SurfaceMesh mixed{shuffled};
  const auto mixedReference = allVertexNormals(mixed);
  vertexNormalsInto(
      mixed, {S::EquallyWeighted, S::AreaWeighted, S::AngleWeighted, S::MeanCurvature, S::SphereInscribed}, ws, out, 2);
  ASSERT_EQ(ws.threads, threadsStarted(2));
  for (std::size_t k = 0; k < 5; ++k) {
    ASSERT_EQ(out[k].defined, mixedReference[k].defined);
    ASSERT_EQ(out[k].normal, mixedReference[k].normal) << schemeId(kSchemes[k]);
    EXPECT_EQ(out[k].countUndefined(), 2u);
    for (Index v = 0; v < s.positions.size(); v += 997) EXPECT_EQ(out[k].normal[to[v]], reference[k].normal[v]);
  }
  // A pass cut short leaves sums behind (sumsZero false): the next clears them first.
  std::fill(ws.triangleSums.begin(), ws.triangleSums.end(), 1.0);
  ws.sumsZero = false;
  vertexNormalsInto(m, {S::AngleWeighted}, ws, out, 1);
  ASSERT_EQ(out[2].normal, reference[2].normal);
}

TEST(Normals, TwoThreadsOnATorusLookOnlyAtTheFacesOfTheirVertices) {
  // A torus's last band of faces closes onto its first, so the first thread's vertices have faces
  // at both ends: it looks at those two runs and skips the middle, and the normals stay the pass's.
  PolygonSoup s = makeShape("torus", {192, Tessellation::Regular, 1}).soup;  // 147,456 faces: two threads
  test::jitter(s, 0.001, 59);
  const SurfaceMesh m{s};
  const auto reference = allVertexNormals(m);
  NormalsWorkspace ws;
  std::array<VertexNormals, kSchemeCount> out;
  using S = Scheme;
  vertexNormalsInto(m, {S::EquallyWeighted, S::AreaWeighted, S::AngleWeighted, S::MeanCurvature, S::SphereInscribed},
                    ws, out, 2);
  ASSERT_EQ(ws.threads, threadsStarted(2));
  for (std::size_t k = 0; k < 5; ++k) ASSERT_EQ(out[k].normal, reference[k].normal) << schemeId(kSchemes[k]);
  if (ws.threads < 2) return;  // one thread looks at every face
  ASSERT_EQ(ws.faceSpans.size(), 2u);
  const auto& first = ws.faceSpans[0];
  ASSERT_GE(first.size(), 2u);
  EXPECT_EQ(first.front().first, 0u);
  EXPECT_EQ(first.back().last, m.nFaces());
  Index looked = 0, shared = 0;
  for (const auto& span : first) looked += span.last - span.first, shared += span.allMine ? 0 : span.last - span.first;
  EXPECT_LT(looked, 2 * m.nFaces() / 3) << "the first thread looks at the middle faces too";
  // Only the bands where the threads' vertices meet ask whose each corner is.
  EXPECT_GT(shared, 0u);
  EXPECT_LT(shared, looked / 20);
}

TEST(Normals, AWorkspaceKeepsWhoOwnsWhichVerticesPerMeshNotPerSize) {
  // The threads' shares of the vertices are found once per connectivity: two meshes of the same size
  // whose vertices are numbered differently need their own, and a moved vertex or a copy keeps them.
  PolygonSoup s = icosphere(6);
  test::jitter(s, 0.002, 47);
  std::vector<Index> to;
  SurfaceMesh m{s};
  const SurfaceMesh other{renumbered(s, 53, 0, to)};
  using S = Scheme;
  NormalsWorkspace ws;
  std::array<VertexNormals, kSchemeCount> out;
  auto expectThePass = [&](const SurfaceMesh& mesh, const char* what) {
    const auto reference = allVertexNormals(mesh);
    vertexNormalsInto(mesh,
                      {S::EquallyWeighted, S::AreaWeighted, S::AngleWeighted, S::MeanCurvature, S::SphereInscribed}, ws,
                      out, 2);
    ASSERT_EQ(ws.threads, threadsStarted(2));
    for (std::size_t k = 0; k < 5; ++k) {
      ASSERT_EQ(out[k].defined, reference[k].defined) << what << ", " << schemeId(kSchemes[k]);
      ASSERT_EQ(out[k].normal, reference[k].normal) << what << ", " << schemeId(kSchemes[k]);
    }
  };
  expectThePass(m, "first mesh");
  expectThePass(other, "renumbered, same size");
  expectThePass(m, "first mesh again");
  m.setPosition(to[0], m.position(to[0]) * 1.01);
  expectThePass(m, "a vertex moved");
  const SurfaceMesh copy = m;
  EXPECT_EQ(copy.connectivityId(), m.connectivityId());
  EXPECT_NE(other.connectivityId(), m.connectivityId());
  expectThePass(copy, "a copy");
}

TEST(Normals, TheFiveInOneCallStayWithinTwiceTheMeshAndItsNormals) {
  // The speed issue's memory bound: what the pass holds (its sums and the normals it writes) is at
  // most twice the positions, the faces and one normal array per scheme, on one thread or two.
  const SurfaceMesh m{icosphere(6)};
  using S = Scheme;
  for (unsigned threads : {1u, 2u}) {
    NormalsWorkspace ws;
    std::array<VertexNormals, kSchemeCount> out;
    vertexNormalsInto(m, {S::EquallyWeighted, S::AreaWeighted, S::AngleWeighted, S::MeanCurvature, S::SphereInscribed},
                      ws, out, threads);
    ASSERT_EQ(ws.threads, threadsStarted(threads));
    std::size_t normals = 0;
    const std::size_t held =
        ws.triangleSums.capacity() * sizeof(double) + ws.owner.capacity() + ws.faceNormals.capacity() * sizeof(Vec3);
    for (std::size_t k = 0; k < 5; ++k) normals += out[k].normal.capacity() * sizeof(Vec3) + out[k].defined.capacity();
    const std::size_t mesh = m.positions().size() * sizeof(Vec3) + m.faceVertices().size() * sizeof(Index);
    EXPECT_GT(held, 0u);
    EXPECT_LE(held + normals, 2 * (mesh + normals))
        << threads << " threads: " << held << " bytes of sums, " << normals << " of normals, " << mesh << " of mesh";
  }
}

TEST(Normals, StraightCornerHasNoSphereInscribedNormal) {
  // Vertex 1 sits on the straight side of a pentagon and in no other face: e_next × e_prev = 0.
  PolygonSoup s;
  s.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0), Vec3(2, 1, 0), Vec3(0, 1, 0)};
  s.addFace({0, 1, 2, 3, 4});
  const SurfaceMesh m{s};
  EXPECT_FALSE(normalSphereInscribed(m, 1).has_value());
  ASSERT_TRUE(normalEquallyWeighted(m, 1).has_value());
  EXPECT_TRUE(normalSphereInscribed(m, 0).has_value());
  // The area gradient there is the in-plane pull (its straight neighbours cancel along the side).
  ASSERT_TRUE(normalMeanCurvature(m, 1).has_value());
  EXPECT_LT(degrees(*normalMeanCurvature(m, 1), Vec3(0, -1, 0)), 1e-12);
}

TEST(Normals, DegenerateFacesContributeNothingAndIsolatedVerticesAreUndefined) {
  PolygonSoup s = icosphere(2);
  const SurfaceMesh clean{s};
  // Add a collinear sliver hanging off vertex 0 through two new vertices, and an isolated vertex.
  const Index a = Index(s.positions.size());
  s.positions.push_back(s.positions[0] * 2.0);
  s.positions.push_back(s.positions[0] * 3.0);
  s.positions.push_back(Vec3(9, 9, 9));
  s.addFace({0, a, a + 1});
  const SurfaceMesh m{s};
  EXPECT_TRUE(isDegenerateFace(m, m.nFaces() - 1));
  const auto before = allVertexNormals(clean);
  const auto after = allVertexNormals(m);
  for (std::size_t k = 0; k < kSchemeCount; ++k) {
    EXPECT_EQ(after[k].normal[0], before[k].normal[0]) << schemeId(kSchemes[k]);
    for (Index v = a; v < a + 3; ++v) {
      EXPECT_FALSE(after[k].defined[v]);
      EXPECT_EQ(after[k].normal[v], Vec3(0.0));
    }
    EXPECT_EQ(after[k].countUndefined(), 3u);
  }
}

// Area weighting alone keeps a bound of its terms' lengths, not the lengths (natively: no square
// root a face); which sums cancel, and which faces are degenerate, must still come out as the
// per-vertex functions decide them.
TEST(Normals, AreaWeightingAloneTellsCancellationAndDegenerateFacesAsThePerVertexFunctions) {
  // Two faces at p folded onto each other: vector areas 0.5 N and −0.5 N + (ε/2) e, so |Σ| = ε/2
  // against Σ A = 1. Tilted so that N = (1, 1, 1)/√3, whose 1-norm is √3 times its length.
  const Vec3 e3 = glm::normalize(Vec3(1, 1, 1)), e1 = glm::normalize(Vec3(1, -1, 0)), e2 = glm::cross(e3, e1);
  auto R = [&](double x, double y, double z) { return x * e1 + y * e2 + z * e3; };
  PolygonSoup s;
  for (double ratio : {1.3e-9, 0.8e-9}) {  // |Σ| / Σ A: above kCancellation (by less than √3), and below
    const Index p = Index(s.positions.size());
    for (const Vec3& q : {R(0, 0, 0), R(1, 0, 0), R(0, 1, 0), R(1, 0, 2 * ratio)})
      s.positions.push_back(q + Vec3(3.0 * p, 0, 0));
    s.addFace({p, p + 1, p + 2});
    s.addFace({p, p + 2, p + 3});
  }
  // Slivers (x, 0, 5), (x + 1, 0, 5), (x + ½, h, 5) with h within 1e-13 of where area =
  // kDegenerateFaceRatio · Σ ℓ²: the squares alone cannot tell them. Their first vertex has a large
  // face too, whose sum shows to the bit whether the sliver was added; the third has only the sliver.
  const double h0 = 3e-10 * (1.0 + 2.0 * 9e-20 / 1.5);  // ½ h = 1e-10 (1.5 + 2h²)
  std::vector<Index> sliverFace;
  for (int k = -40; k <= 40; ++k) {
    const Index a = Index(s.positions.size());
    const double h = h0 * (1.0 + k * 2.5e-15), x = 2.0 * k;  // integer x and y = 0: the edges exact
    for (const Vec3& q : {Vec3(x, 0, 5), Vec3(x + 1, 0, 5), Vec3(x + 0.5, h, 5), Vec3(x, -1, 6), Vec3(x - 1, -1, 5)})
      s.positions.push_back(q);
    sliverFace.push_back(s.nFaces());
    s.addFace({a, a + 1, a + 2});
    s.addFace({a, a + 3, a + 4});
  }
  const SurfaceMesh m{s};
  NormalsWorkspace ws;
  std::array<VertexNormals, kSchemeCount> alone;
  vertexNormalsInto(m, {Scheme::AreaWeighted}, ws, alone);
  const auto& area = alone[std::size_t(Scheme::AreaWeighted)];
  EXPECT_TRUE(area.defined[0]);   // 1.3e-9 of Σ A left: defined
  EXPECT_FALSE(area.defined[4]);  // 0.8e-9: cancels
  EXPECT_NEAR(glm::dot(area.normal[0], e1), 1.0, 1e-6);
  const auto all = allVertexNormals(m);
  for (Index v = 0; v < m.nVertices(); ++v) {
    ASSERT_EQ(area.at(v), normalAreaWeighted(m, v)) << "vertex " << v;
    ASSERT_EQ(area.at(v), all[1].at(v)) << "vertex " << v;
  }
  int degenerate = 0;
  for (Index f : sliverFace) {
    EXPECT_EQ(bool(area.defined[m.faceVertices()[3 * f + 2]]), !isDegenerateFace(m, f)) << "sliver " << f;
    degenerate += isDegenerateFace(m, f);
  }
  EXPECT_GT(degenerate, 0);  // both kinds among the slivers
  EXPECT_LT(degenerate, 81);
}

// Area weighting alone settles most faces' degenerate test from the vector area's 1-norm and the
// largest coordinate of two edges, leaving the others to the squares: needles whose area ratio
// sweeps across both the bound's edge and the test's own, in many orientations, and at sizes where
// the bound's guard against underflow decides, must come out as the per-vertex functions
// decide them.
TEST(Normals, AreaWeightingAloneTellsNeedlesAtEverySizeAsThePerVertexFunctions) {
  std::vector<std::array<Vec3, 2>> frames;  // the needle's direction and its height's
  Random rng(11);  // the same needles on every platform (std's distributions differ between libstdc++ and libc++)
  for (int k = 0; k < 6; ++k) {
    const Vec3 u = glm::normalize(test::uniformVector(rng, -1.0, 1.0)),
               w = glm::normalize(glm::cross(u, test::uniformVector(rng, -1.0, 1.0)));
    frames.push_back({u, w});
  }
  frames.push_back({Vec3(1, 0, 0), Vec3(0, 1, 0)});  // on the axes: the 1-norms are the lengths
  // The needle along (1, 1, 1), whose largest coordinate is 1/√3 of its length, its normal along
  // (1, 1, −2), whose 1-norm is 1.63 times its length: the bound closest to its edge.
  frames.push_back({glm::normalize(Vec3(1, 1, 1)), glm::normalize(Vec3(1, -1, 0))});
  PolygonSoup s;
  auto add = [&s](const Vec3& a, const Vec3& b, const Vec3& c) {
    const Index p = Index(s.positions.size());
    s.positions.insert(s.positions.end(), {a, b, c});
    s.addFace({p, p + 1, p + 2});
  };
  for (double size : {1e-160, 1e-75, 1e-71, 1e-70, 1e-69, 1e-20, 1.0, 1e20, 1e60, 1e74}) {  // coordinates within ±1e75
    const Vec3 a = size * Vec3(0.5, 0.25, -0.75);
    for (const auto& [along, up] : frames) {
      // |A| = q size². Σ ℓ² is about 2 size² with a at the needle's end (degenerate below q = 2r),
      // 6 size² with a in its middle (below 6r; there Σ ℓ² meets the bound's 18 m²). The bound
      // settles the needles from q = 6.5r to 32r, by orientation.
      for (double q = 0.5 * kDegenerateFaceRatio; q < 120.0 * kDegenerateFaceRatio; q *= 1.13) {
        add(a, a + size * along, a + size * (0.3 * along + 2.0 * q * up));
        add(a, a + size * along, a + size * (2.0 * q * up - along));
      }
    }
  }
  // Well-shaped triangles around the size where |A|² underflows (|A| near 1e-162), which then are
  // degenerate only because they are small. (Whether one is added cannot show in the normals: every
  // sum it could change is shorter than 1e-140, and the normalisation recomputes those exactly.)
  for (double size = 1e-90; size < 1e-60; size *= 1.5)
    add(size * Vec3(1, 2, 3), size * Vec3(2, 2, 3), size * Vec3(1, 3, 4));
  const SurfaceMesh m{s};
  NormalsWorkspace ws;
  std::array<VertexNormals, kSchemeCount> alone;
  vertexNormalsInto(m, {Scheme::AreaWeighted}, ws, alone);
  const auto& area = alone[std::size_t(Scheme::AreaWeighted)];
  std::size_t degenerate = 0;
  for (Index f = 0; f < m.nFaces(); ++f) degenerate += isDegenerateFace(m, f);
  EXPECT_GT(degenerate, m.nFaces() / 10);  // both kinds
  EXPECT_LT(degenerate, m.nFaces() / 2);
  for (Index v = 0; v < m.nVertices(); ++v)
    ASSERT_EQ(area.at(v), normalAreaWeighted(m, v)) << "vertex " << v << " of face " << v / 3;
}

// The Gauss-curvature normal is the gradient of the total mean curvature Σ ½ ℓ_e φ_e (Schläfli: the
// dihedral angles' own derivatives cancel), which points outward where K > 0.
TEST(Normals, GaussCurvatureNormalIsTheGradientOfTotalMeanCurvature) {
  auto totalMeanCurvature = [](const SurfaceMesh& m) {
    double sum = 0.0;
    for (Index h = 0; h < m.nHalfedges(); ++h) {
      if (m.isBoundary(h) || !m.isEdgeRepresentative(h)) continue;
      const Vec3 n1 = *faceNormal(m, m.face(h)), n2 = *faceNormal(m, m.face(m.twin(h)));
      const Vec3 e = m.position(m.tipVertex(h)) - m.position(m.tailVertex(h));
      sum += 0.5 * glm::length(e) * std::atan2(glm::dot(glm::normalize(e), glm::cross(n1, n2)), glm::dot(n1, n2));
    }
    return sum;
  };
  SurfaceMesh m{test::irregularSphere(2, 1.0, 17)};
  for (Index v = 0; v < m.nVertices(); v += 9) {
    // Sum of the raw terms (not normalized) against finite differences of the total mean curvature.
    Vec3 raw(0.0);
    for (const Index* c = m.cornersBegin(v); c != m.cornersEnd(v); ++c)
      raw += cornerTerms(m, *c)[std::size_t(Scheme::GaussCurvature)];
    const Vec3 fd = test::finiteDifferenceGradient(m, v, totalMeanCurvature, 1e-6);
    EXPECT_LT(test::relativeError(raw, fd), 1e-6) << "vertex " << v;
    EXPECT_GT(glm::dot(*normalGaussCurvature(m, v), m.position(v)), 0.0);  // outward on the convex sphere
  }
}

TEST(Normals, GaussCurvatureNormalIsUndefinedOnFlatsAndFlipsOnSaddles) {
  const SurfaceMesh flat{gridPlane(4, 4, false, Diagonals::Random, 3)};
  for (Index v = 0; v < flat.nVertices(); ++v) EXPECT_FALSE(normalGaussCurvature(flat, v).has_value());
  // The saddle z = x² − y² has K < 0 at the origin: the normal points down there (against +z).
  PolygonSoup s = gridPlane(8, 8, false, Diagonals::Alternating);
  for (Vec3& p : s.positions) {
    p = 2.0 * p - Vec3(1, 1, 0);
    p.z = 0.5 * (p.x * p.x - p.y * p.y);
  }
  const SurfaceMesh saddle{s};
  const Index centre = 4 * 9 + 4;
  ASSERT_EQ(saddle.position(centre), Vec3(0, 0, 0));
  ASSERT_TRUE(normalGaussCurvature(saddle, centre).has_value());
  EXPECT_LT(degrees(*normalGaussCurvature(saddle, centre), Vec3(0, 0, -1)), 1e-9);
}

}  // namespace
}  // namespace ddg
