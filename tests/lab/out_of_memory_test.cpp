// The lab's model out of memory: every allocation of an edit failing in turn, the document is whole
// after each (as it was, or as the edit made it: its normals its mesh's, its id reopening to it).

#include <functional>

#include <gtest/gtest.h>

#include "allocation_failure.h"
#include "document_checks.h"

namespace lab {
namespace {

// Runs `edit` on a fresh editor made by `make` with its n-th allocation failing, for n = 0, 1, …
// until one run fails none; after each, the document is whole. Returns how many runs ran short.
int failEachAllocation(const std::function<void(Editor&)>& make, const std::function<void(Editor&)>& edit,
                       const char* what) {
  for (int n = 0; n < 100000; ++n) {
    Editor e;
    make(e);
    const std::string before = formatMeshId(e.document().id());
    e.messages.error.clear();
    ddg::failAllocations(n, 1);
    bool threw = false;
    try {
      edit(e);
    } catch (const std::bad_alloc&) {
      threw = true;  // the app's own guard says so; the document must still be whole
    }
    ddg::failAllocations(-1);
    const std::string difference = test::documentDifference(e.document());
    EXPECT_EQ(difference, "") << what << ", allocation " << n << ", from " << before << " to "
                              << formatMeshId(e.document().id());
    if (!difference.empty()) return n;
    if (!threw && e.messages.error.find("not enough memory") == std::string::npos) return n;  // ran through
  }
  ADD_FAILURE() << what << ": never ran through";
  return 0;
}

void open(Editor& e, const char* id) {
  Change change;
  ASSERT_TRUE(e.open(id, change)) << e.messages.error;
}

TEST(LabOutOfMemory, OpeningAShapeWithEditsLeavesAWholeDocument) {
  const int runs = failEachAllocation([](Editor& e) { open(e, "icosphere:1"); },
                                      [](Editor& e) {
                                        Change change;
                                        e.open("torus:8+flips:3:9+region:5:2:random:4+move:7:0.5:0.25:0.125", change);
                                      },
                                      "open");
  EXPECT_GT(runs, 50);
}

TEST(LabOutOfMemory, FlipsRegionsMovesUndoAndRedoLeaveAWholeDocument) {
  auto torus = [](Editor& e) { open(e, "torus:8"); };
  std::size_t flipped = 0;
  EXPECT_GT(failEachAllocation(
                torus, [&](Editor& e) { e.flipRandomEdges(3, 12, flipped); }, "flips"),
            20);
  ddg::RegionReport report;
  EXPECT_GT(failEachAllocation(
                torus, [&](Editor& e) { e.retriangulateRegion(4, 2, ddg::RegionTriangulation::Delaunay, 1, report); },
                "region"),
            20);
  EXPECT_GT(failEachAllocation(
                torus, [](Editor& e) { e.move(11, Vec3(0.3, 0.2, 0.1)); }, "move"),
            2);
  EXPECT_GT(failEachAllocation([](Editor& e) { open(e, "torus:8+move:11:0.3:0.2:0.1"); },
                               [](Editor& e) {
                                 e.move(12, Vec3(0.1, 0.2, 0.3));
                                 Change change;
                                 e.undo(change);
                                 e.redo(change);
                               },
                               "undo a move"),
            2);
  EXPECT_GT(failEachAllocation(torus,
                               [&](Editor& e) {
                                 e.flipRandomEdges(3, 12, flipped);
                                 Change change;
                                 e.undo(change);
                                 e.redo(change);
                               },
                               "undo a flip"),
            20);
}

TEST(LabOutOfMemory, LoadingAFileLeavesAWholeDocument) {
  const std::string grid = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\nf 1 2 3 4\nf 2 5 6 3\n";
  EXPECT_GT(failEachAllocation([](Editor& e) { open(e, "cube:2"); },
                               [&](Editor& e) {
                                 Change change;
                                 e.loadObj(grid, "grid.obj", false, {}, change);
                               },
                               "load"),
            20);
}

}  // namespace
}  // namespace lab
