// What the core leaves behind when memory runs out: every allocation of this program goes through
// allocation_failure.h's operator new, told to fail from the n-th one on, every one after (a
// program of its own, so that no other test shares it, and the sanitizers' new/delete checks stay
// on elsewhere).
#include <new>
#include <system_error>

#include <gtest/gtest.h>

#include "allocation_failure.h"
#include "bench.h"
#include "ray_cast.h"
#include "shapes.h"
#include "tessellation.h"
#include "test_util.h"

namespace ddg {
namespace {

// A jittered icosphere (triangles) or cube of quads: the two ways the core computes normals.
SurfaceMesh jittered(bool quads) {
  PolygonSoup s = quads ? cube(4, /*quads=*/true) : icosphere(2);
  test::jitter(s, 0.01, 11);
  return SurfaceMesh{s};
}

TEST(OutOfMemory, AVertexMovesAllocatingNothingOnceItsNeighboursAreListed) {
  // The drag demo lists the vertices sharing a face with the one it moves, then moves it: its
  // normals' recompute and the picking boxes' refit must not run short after that.
  for (bool quads : {false, true}) {
    SurfaceMesh m = jittered(quads);
    TriangleBvh bvh(m);
    auto normals = allVertexNormals(m);
    const Index v = 17;
    const auto around = verticesSharingAFace(m, v);
    ASSERT_GT(around.size(), 4u);
    m.setPosition(v, m.position(v) * 1.05);
    bool threw = false;
    failAllocations(0, -1);  // every allocation from here on fails
    try {
      recomputeNormalsAt(m, around, normals);
      bvh.refitAround(m, v);
    } catch (const std::bad_alloc&) {
      threw = true;
    }
    failAllocations(-1);
    EXPECT_FALSE(threw) << (quads ? "quads" : "triangles");
    const RayHit hit = bvh.cast(m, 3.0 * m.position(v), -m.position(v));  // from outside, straight at v
    EXPECT_NE(hit.face, kNone);
    EXPECT_NEAR(hit.t, 2.0, 1e-9) << "a stale box";
    const auto full = allVertexNormals(m);
    for (std::size_t k = 0; k < kSchemeCount; ++k)
      EXPECT_TRUE(normals[k].normal == full[k].normal && normals[k].defined == full[k].defined)
          << schemeId(kSchemes[k]) << (quads ? " quads" : " triangles");
  }
}

TEST(OutOfMemory, AfterFlipsThePickingBoxesRefitAllocatingNothing) {
  // The app refits the hierarchy to the flipped faces once nothing else can run short.
  const SurfaceMesh before = jittered(false);
  TriangleBvh bvh(before);
  PolygonSoup s = before.soup();
  ASSERT_EQ(flipRandomEdges(s, 3, 20, &before), 20u);
  const SurfaceMesh flipped(s, before);
  const auto change = changedTriangles(before, flipped);
  ASSERT_TRUE(change);
  bool refitted = false, threw = false;
  failAllocations(0, -1);
  try {
    refitted = bvh.refitFaces(flipped, change->faces);
  } catch (const std::bad_alloc&) {
    threw = true;
  }
  failAllocations(-1);
  EXPECT_TRUE(refitted);
  EXPECT_FALSE(threw);
}

TEST(OutOfMemory, EdgeSlotsShortOfMemoryAtAnyAllocationOfAnEditMoveNoSlot) {
  // The app's wireframe follows an edit through EdgeSlots::update; out of memory, the mesh shown
  // stays, so its slots must too.
  const SurfaceMesh before = jittered(false);
  PolygonSoup s = before.soup();
  ASSERT_EQ(flipRandomEdges(s, 4, 20, &before), 20u);
  const SurfaceMesh flipped(s, before);
  const auto change = changedTriangles(before, flipped);
  ASSERT_TRUE(change);
  const EdgeSlots listed(before);
  int failed = 0;
  for (long n = 0;; ++n) {
    EdgeSlots slots = listed;
    failAllocations(n, -1);
    bool threw = false;
    std::optional<std::vector<Index>> written;
    try {
      written = slots.update(before, flipped, *change);
    } catch (const std::bad_alloc&) {
      threw = true;
    }
    failAllocations(-1);
    if (!threw) {
      ASSERT_TRUE(written.has_value());
      EXPECT_FALSE(written->empty());
      break;
    }
    ++failed;
    for (Index h = 0; h < before.nHalfedges(); ++h)
      ASSERT_EQ(slots.slot(h), listed.slot(h)) << "allocation " << n << ", halfedge " << h;
  }
  EXPECT_GE(failed, 3);  // its lists: the halfedges around the edit, the slots freed, the halfedges written
}

TEST(OutOfMemory, TheBenchLeavesTheMeshAndItsNormalsAsTheyWere) {
  // The app times the mesh on show; out of memory at any allocation of the timing (the local
  // update moves vertices), it must keep that mesh and its normals bit for bit.
  for (bool quads : {false, true}) {
    SurfaceMesh m = jittered(quads);
    const auto positions = m.positions();
    const auto reference = allVertexNormals(m);
    int failed = 0;
    for (long n = 0;; ++n) {
      NormalsWorkspace ws;
      auto normals = reference;
      failAllocations(n, -1);
      bool threw = false;
      try {
        benchJson(m, 1, 1, ws, normals);
      } catch (const std::bad_alloc&) {
        threw = true;
      }
      failAllocations(-1);
      ASSERT_TRUE(m.positions() == positions)
          << "a vertex left moved, out of memory at allocation " << n << (quads ? " (quads)" : "");
      for (std::size_t k = 0; k < kSchemeCount; ++k)
        ASSERT_TRUE(normals[k].normal == reference[k].normal && normals[k].defined == reference[k].defined)
            << schemeId(kSchemes[k]) << " normals changed, out of memory at allocation " << n
            << (quads ? " (quads)" : "");
      if (!threw) break;
      ++failed;
    }
    EXPECT_GT(failed, 200) << "the local update's 100 moves allocate: most of the failures are there";
  }
}

TEST(OutOfMemory, APassCutShortOnThreeThreadsLeavesTheNextOneRight) {
  // Out of memory anywhere in a pass on three threads (its arrays growing, a thread starting, the
  // threads finding their faces): it throws, no thread is left running, and the next pass on the
  // same workspace (whose sums the first may have left half added) gives the normals exactly.
  PolygonSoup s = icosphere(7);  // 327,680 faces: three threads
  test::jitter(s, 0.0005, 13);
  const SurfaceMesh m{s};
  const auto reference = allVertexNormals(m);
  using S = Scheme;
  int failed = 0;
  for (long n = 0;; ++n) {
    NormalsWorkspace ws;
    std::array<VertexNormals, kSchemeCount> out;
    failAllocations(n, -1);
    bool threw = false;
    try {
      vertexNormalsInto(
          m, {S::EquallyWeighted, S::AreaWeighted, S::AngleWeighted, S::MeanCurvature, S::SphereInscribed}, ws, out, 3);
    } catch (const std::bad_alloc&) {
      threw = true;
    } catch (const std::system_error&) {  // a thread that could not start
      threw = true;
    }
    failAllocations(-1);
    vertexNormalsInto(m, {S::EquallyWeighted, S::AreaWeighted, S::AngleWeighted, S::MeanCurvature, S::SphereInscribed},
                      ws, out, 3);
    ASSERT_EQ(ws.threads, 3u);
    for (std::size_t k = 0; k < 5; ++k)
      ASSERT_TRUE(out[k].normal == reference[k].normal && out[k].defined == reference[k].defined)
          << schemeId(kSchemes[k]) << " normals wrong after a pass out of memory at allocation " << n;
    if (!threw) break;
    ++failed;
  }
  EXPECT_GT(failed, 10) << "the pass allocates its arrays, its threads and their faces";
}

}  // namespace
}  // namespace ddg
