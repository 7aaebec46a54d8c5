// What the core leaves behind when memory runs out: every allocation of this program goes through
// the operator new below, which can be told to fail from the n-th one on (a program of its own, so
// that no other test shares it, and the sanitizers' own allocator checks stay on elsewhere).
#include <cstdlib>
#include <new>

#include <gtest/gtest.h>

#include "bench.h"
#include "shapes.h"
#include "test_util.h"

namespace {
long allocationsLeft = -1;  // -1: no limit
}

void* operator new(std::size_t size) {
  if (allocationsLeft == 0) throw std::bad_alloc();
  if (allocationsLeft > 0) --allocationsLeft;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace ddg {
namespace {

TEST(OutOfMemory, TheBenchLeavesTheMeshAndItsNormalsAsTheyWere) {
  // The app times the mesh on show; out of memory at any allocation of the timing (the local
  // update moves vertices), it must keep that mesh and its normals bit for bit.
  PolygonSoup s = icosphere(2);
  test::jitter(s, 0.01, 11);
  SurfaceMesh m{s};
  const auto positions = m.positions();
  const auto reference = allVertexNormals(m);
  int failed = 0;
  for (long n = 0;; ++n) {
    NormalsWorkspace ws;
    auto normals = reference;
    allocationsLeft = n;
    bool threw = false;
    try {
      benchJson(m, 1, 1, ws, normals);
    } catch (const std::bad_alloc&) {
      threw = true;
    }
    allocationsLeft = -1;
    ASSERT_TRUE(m.positions() == positions) << "a vertex left moved, out of memory at allocation " << n;
    for (std::size_t k = 0; k < kSchemeCount; ++k)
      ASSERT_TRUE(normals[k].normal == reference[k].normal && normals[k].defined == reference[k].defined)
          << schemeId(kSchemes[k]) << " normals changed, out of memory at allocation " << n;
    if (!threw) break;
    ++failed;
  }
  EXPECT_GT(failed, 200) << "the local update's 100 moves allocate: most of the failures are there";
}

}  // namespace
}  // namespace ddg
