// The lab's model natively: shapes opened, edits made and replayed, moves undone; each edit's
// normals equal to the mesh's built anew.

#include "edits.h"

#include <gtest/gtest.h>

#include <functional>
#include <memory>

#include "normals.h"

namespace lab {
namespace {

// The document's normals and totals are those of its mesh built anew from its soup.
void expectLikeABuildAnew(const Document& doc) {
  const ddg::SurfaceMesh fresh{doc.mesh().soup()};
  const auto full = ddg::allVertexNormals(fresh);
  for (std::size_t s = 0; s < ddg::kSchemeCount; ++s) {
    EXPECT_EQ(doc.normals()[s].normal, full[s].normal) << ddg::schemeId(ddg::kSchemes[s]);
    EXPECT_EQ(doc.normals()[s].defined, full[s].defined) << ddg::schemeId(ddg::kSchemes[s]);
  }
  const ddg::MeshTotals t = ddg::meshTotals(fresh);
  EXPECT_NEAR(doc.totals().area, t.area, 1e-12 * t.area);
  EXPECT_NEAR(doc.totals().volume, t.volume, 1e-12 * std::max(1.0, std::abs(t.volume)));
}

Editor opened(const std::string& id) {
  Editor e;
  Change change;
  EXPECT_TRUE(e.open(id, change)) << e.messages.error;
  EXPECT_TRUE(change.mesh);
  return e;
}

TEST(Editor, OpensAShapeWithItsIdAndExactNormals) {
  Editor e = opened("torus:8");
  EXPECT_EQ(formatMeshId(e.document().id()), "torus:8:regular:1");
  EXPECT_TRUE(e.document().exact());
  EXPECT_EQ(e.messages.error, "");
  expectLikeABuildAnew(e.document());
}

TEST(Editor, ANameOfNoMeshSaysSoAndKeepsTheMeshShown) {
  Editor e = opened("icosphere:1");
  Change change;
  for (const char* id : {"blob:3", "scene:nope", "+++", "file:bunny.obj"}) {
    EXPECT_FALSE(e.open(id, change)) << id;
    EXPECT_EQ(e.messages.error.rfind(std::string("no mesh is called '") + id + "'", 0), 0u) << e.messages.error;
    EXPECT_EQ(formatMeshId(e.document().id()), "icosphere:1:regular:1");
  }
  EXPECT_FALSE(change.any());
}

TEST(Editor, RandomFlipsChangeTheTrianglesAndTheIdAndMoveNoVertex) {
  Editor e = opened("torus:12");
  const auto positions = e.document().mesh().positions();
  std::size_t flipped = 0;
  const Change change = e.flipRandomEdges(3, 20, flipped);
  EXPECT_GT(flipped, 0u);
  EXPECT_TRUE(change.triangles);
  EXPECT_FALSE(change.vertices.empty());
  EXPECT_EQ(e.document().mesh().positions(), positions);
  EXPECT_EQ(formatMeshId(e.document().id()), "torus:12:regular:1+flips:3:20");
  expectLikeABuildAnew(e.document());
  EXPECT_NE(e.moved.text.find("no vertex moved"), std::string::npos);
  EXPECT_GT(e.moved.max[std::size_t(ddg::Scheme::EquallyWeighted)], 0.0);
}

TEST(Editor, AFlipOfNoEdgeOrNoFlipSaysWhyAndChangesNothing) {
  Editor e = opened("torus:12");
  std::size_t flipped = 0;
  EXPECT_FALSE(e.flipRandomEdges(3, 0, flipped).any());
  EXPECT_EQ(e.messages.error, "no edge to flip: the count is 0");
  EXPECT_FALSE(e.flipEdge(0, 0).any());
  EXPECT_NE(e.messages.error.find("edge 1-1 cannot flip"), std::string::npos);
  Editor q = opened("cube:2:regular:1:quads");
  EXPECT_FALSE(q.flipRandomEdges(1, 5, flipped).any());
  EXPECT_EQ(q.messages.error, "edge flips need a triangle mesh");
  EXPECT_EQ(formatMeshId(e.document().id()), "torus:12:regular:1");
}

TEST(Editor, ALinksEditsReplayToTheSameMeshAsMadeOneByOne) {
  Editor e = opened("cylinder:10");
  std::size_t flipped = 0;
  ddg::RegionReport report;
  e.flipRandomEdges(5, 8, flipped);
  const auto& m = e.document().mesh();
  const ddg::Index h = m.faceStart()[3];
  e.flipEdge(m.tailVertex(h), m.tipVertex(h));
  e.retriangulateRegion(7, 2, ddg::RegionTriangulation::Random, 9, report);
  e.move(4, e.document().mesh().position(4) + Vec3(0.01, 0.02, -0.03));
  const std::string id = formatMeshId(e.document().id());
  Editor again = opened(id);
  EXPECT_EQ(formatMeshId(again.document().id()), id);
  EXPECT_EQ(again.messages.error, "");
  EXPECT_EQ(again.document().mesh().faceVertices(), e.document().mesh().faceVertices());
  EXPECT_EQ(again.document().mesh().positions(), e.document().mesh().positions());
  for (std::size_t s = 0; s < ddg::kSchemeCount; ++s)
    EXPECT_EQ(again.document().normals()[s].normal, e.document().normals()[s].normal);
  expectLikeABuildAnew(again.document());
}

TEST(Editor, AReplayStopsAtTheFirstEditThatDoesNotApplyAndSaysWhich) {
  Editor e;
  Change change;
  ASSERT_TRUE(e.open("torus:8+flips:1:3+move:99999:0:0:0+flips:2:3", change));
  EXPECT_EQ(formatMeshId(e.document().id()), "torus:8:regular:1+flips:1:3");
  EXPECT_EQ(e.messages.error, "the link's edit 'move:99999:0:0:0' does not apply to this mesh");
  e.messages.error.clear();  // an earlier error stands until it is dismissed or replaced
  ASSERT_TRUE(e.open("torus:8+flips:1:3+garbage", change));
  EXPECT_EQ(e.messages.error, "the link's edit 'garbage' does not apply to this mesh");
}

TEST(Editor, UndoTakesAMoveBackToTheSameIdAndNormalsAndRedoMakesItAgain) {
  Editor e = opened("icosphere:2");
  const std::string id = formatMeshId(e.document().id());
  const auto normals = e.document().normals();
  const Vec3 p = e.document().mesh().position(10);
  EXPECT_TRUE(e.move(10, p * 1.1).any());
  EXPECT_NE(formatMeshId(e.document().id()), id);
  Change change;
  EXPECT_TRUE(e.undo(change));
  EXPECT_EQ(change.moved, std::vector<Index>{10});
  EXPECT_EQ(formatMeshId(e.document().id()), id);
  EXPECT_EQ(e.document().mesh().position(10), p);
  for (std::size_t s = 0; s < ddg::kSchemeCount; ++s) EXPECT_EQ(e.document().normals()[s].normal, normals[s].normal);
  EXPECT_FALSE(e.undo(change));
  EXPECT_TRUE(e.redo(change));
  EXPECT_EQ(e.document().mesh().position(10), p * 1.1);
  EXPECT_EQ(formatMeshId(e.document().id()), id + "+" + formatEdit(MoveEdit{10, p * 1.1}));
  EXPECT_FALSE(e.redo(change));
}

TEST(Editor, ADragIsOneMoveInTheIdAndADragBackToWhereItWasIsNone) {
  Editor e = opened("icosphere:2");
  const Vec3 p = e.document().mesh().position(3);
  ASSERT_TRUE(e.beginDrag(3));
  for (int k = 1; k <= 5; ++k) e.dragTo(3, p * (1.0 + 0.01 * k));
  e.endDrag();
  EXPECT_EQ(e.document().id().edits.size(), 1u);
  expectLikeABuildAnew(e.document());
  ASSERT_TRUE(e.beginDrag(3));
  e.dragTo(3, p * 1.2);
  e.dragTo(3, p * 1.05);
  e.endDrag();  // back where this drag started
  EXPECT_EQ(e.document().id().edits.size(), 1u);
  EXPECT_FALSE(e.dragTo(3, Vec3(NAN, 0, 0)).any());
  EXPECT_NE(e.messages.error.find("non-finite"), std::string::npos) << e.messages.error;
}

TEST(Editor, AnOBJLoadsWithItsFingerprintAndABadOneSaysWhereAndKeepsTheMesh) {
  Editor e = opened("icosphere:1");
  const std::string quads = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\nf 1 2 3 4\nf 2 5 6 3\n";
  Change change;
  bool released = false;
  ASSERT_TRUE(e.loadObj(
      quads, "two quads.obj", false, [&] { released = true; }, change));
  EXPECT_TRUE(released);
  EXPECT_EQ(formatBase(e.document().id().base), formatBase(openedFileOf(quads, "two quads.obj")));
  EXPECT_FALSE(e.loadObj("v 0 0 0\nf 1 2 3\n", "bad.obj", false, {}, change));
  EXPECT_EQ(e.messages.error.rfind("bad.obj:2:", 0), 0u) << e.messages.error;
  EXPECT_EQ(e.document().mesh().nFaces(), 2u);
}

TEST(Editor, AFileLoadedInStepsPassesEachStageInTurnAndShowsWhatLoadObjShows) {
  std::string text;  // a grid of 200 × 200 quads, 1.1 MB: two steps of lines
  for (int j = 0; j <= 200; ++j)
    for (int i = 0; i <= 200; ++i) text += "v " + std::to_string(i) + " " + std::to_string(j) + " 0\n";
  for (int j = 0; j < 200; ++j)
    for (int i = 0; i < 200; ++i) {
      const int a = j * 201 + i + 1;
      text += "f " + std::to_string(a) + " " + std::to_string(a + 1) + " " + std::to_string(a + 202) + " " +
              std::to_string(a + 201) + "\n";
    }
  Editor once = opened("icosphere:1"), stepped = opened("icosphere:1");
  Change change;
  ASSERT_TRUE(once.loadObj(text, "grid.obj", false, {}, change));
  int released = 0;
  std::unique_ptr<FileLoad> load = stepped.beginLoad(text, "grid.obj", false, [&] { ++released; });
  ASSERT_TRUE(load);
  const auto shownBefore = stepped.document().mesh().nFaces();
  std::vector<FileLoad::Stage> stages;
  LoadStep step = LoadStep::More;
  while (step == LoadStep::More) {
    if (stages.empty() || stages.back() != load->stage()) stages.push_back(load->stage());
    EXPECT_EQ(stepped.document().mesh().nFaces(), shownBefore);            // the icosphere, until the last step
    EXPECT_EQ(released, load->stage() == FileLoad::Stage::Lines ? 0 : 1);  // the bytes go once read
    step = stepped.stepLoad(*load, change);
  }
  EXPECT_EQ(step, LoadStep::Shown);
  using S = FileLoad::Stage;
  EXPECT_EQ(stages, (std::vector<S>{S::Lines, S::Faces, S::Mesh, S::SetUp}));
  EXPECT_EQ(formatMeshId(stepped.document().id()), formatMeshId(once.document().id()));
  EXPECT_EQ(stepped.document().mesh().faceVertices(), once.document().mesh().faceVertices());
  EXPECT_EQ(released, 1);
  // Dropped unfinished, a load frees its bytes; one that fails says where and keeps the mesh.
  load = stepped.beginLoad(text, "other.obj", false, [&] { ++released; });
  load.reset();
  EXPECT_EQ(released, 2);
  load = stepped.beginLoad("v 0 0 0\nf 1 2 3\n", "bad.obj", false, {});
  while ((step = stepped.stepLoad(*load, change)) == LoadStep::More) {}
  EXPECT_EQ(step, LoadStep::Failed);
  EXPECT_EQ(stepped.messages.error.rfind("bad.obj:2:", 0), 0u) << stepped.messages.error;
  EXPECT_EQ(formatMeshId(stepped.document().id()), formatMeshId(once.document().id()));
}

TEST(Editor, ALinksFileIsWaitedForThenItsEditsReplayedOnThatFileAlone) {
  Editor e = opened("icosphere:1");
  const std::string grid = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\nf 1 2 3\nf 1 3 4\nf 2 5 6\nf 2 6 3\n";
  const std::string link = formatBase(openedFileOf(grid, "grid.obj")) + "+flip:1-3";
  ASSERT_TRUE(e.await(link));
  EXPECT_EQ(e.awaited->editCount, 1u);
  Change change;
  ASSERT_TRUE(e.loadObj(grid + "\n", "grid.obj", false, {}, change));  // other bytes: not replayed
  EXPECT_NE(e.messages.warning.find("is not the file the link was made with"), std::string::npos);
  ASSERT_TRUE(e.await(link));
  ASSERT_TRUE(e.loadObj(grid, "grid.obj", false, {}, change));
  EXPECT_EQ(formatMeshId(e.document().id()), link);
  EXPECT_FALSE(e.awaited);
  EXPECT_FALSE(e.await("obj:"));
}

TEST(Editor, AnotherTessellationOfTheSameVerticesKeepsTheViewAndReports) {
  Editor e = opened("cylinder:12:regular:1");
  const Change change = e.openProcedural(std::get<ProceduralBase>(parseMeshId("cylinder:12:alternating:1")->id.base));
  EXPECT_TRUE(change.mesh);
  EXPECT_FALSE(change.viewRadius);
  EXPECT_EQ(e.moved.text.rfind("tessellation now alternating", 0), 0u);
}

TEST(Editor, AScenesIdOpensItAndAnyOtherMeshClosesIt) {
  Editor e = opened("scene:polygon");
  ASSERT_TRUE(e.scene());
  EXPECT_EQ(e.scene()->kind, SceneKind::SignedAreas);
  Change change;
  e.open("torus:4", change);
  EXPECT_FALSE(e.scene());
}

TEST(Editor, AnotherLevelOfTheSceneShownKeepsTheView) {
  Editor e = opened("scene:laplacian:1");
  const Scene& scene = *e.scene();
  EXPECT_EQ(e.document().mesh().nVertices(), 42u);
  const Change finer = e.openScene(scene, 2);
  EXPECT_TRUE(finer.mesh);
  EXPECT_FALSE(finer.viewRadius);
  EXPECT_EQ(formatMeshId(e.document().id()), "scene:laplacian:2");
  EXPECT_EQ(e.document().mesh().nVertices(), 162u);
  EXPECT_EQ(e.scene(), &scene);
  Editor other = opened("scene:polygon");
  EXPECT_TRUE(other.openScene(scene, 99).viewRadius);                   // from another scene: a view of its own
  EXPECT_EQ(formatMeshId(other.document().id()), "scene:laplacian:5");  // the level kept within 0..5
}

}  // namespace
}  // namespace lab

namespace lab {
namespace {

// The tessellation-dependence lesson as it is: flips that keep the surface (only the cut of flat
// quads changes) leave angle weighting, mean curvature and Gauss curvature where they were, and move
// the schemes that count triangles.
TEST(Editor, FlipsThatKeepTheSurfaceMoveOnlyTheSchemesThatCountTriangles) {
  auto max = [](const Editor& e, ddg::Scheme s) { return e.moved.max[std::size_t(s)]; };
  for (const char* shape : {"cylinder:16:regular:1", "torus:16:regular:1", "cube:3:regular:1", "plane:8:regular:1"}) {
    Editor e = opened(shape);
    const auto positions = e.document().mesh().positions();
    std::size_t flipped = 0;
    const Change change = e.flipRandomEdges(1, 10, flipped, FlipMode::KeepSurface);
    EXPECT_EQ(flipped, 10u) << shape;
    EXPECT_TRUE(change.triangles) << shape;
    EXPECT_EQ(formatMeshId(e.document().id()), std::string(shape) + "+pflips:1:10");
    EXPECT_EQ(e.document().mesh().positions(), positions) << shape;
    for (ddg::Scheme s : {ddg::Scheme::AngleWeighted, ddg::Scheme::MeanCurvature, ddg::Scheme::GaussCurvature})
      EXPECT_LT(max(e, s), 1e-9) << shape << " " << ddg::schemeId(s);
    if (std::string(shape).rfind("plane", 0) == 0) continue;  // in a plane no normal can move
    EXPECT_GT(max(e, ddg::Scheme::EquallyWeighted), 0.1) << shape;
    if (std::string(shape).rfind("cube", 0) != 0) EXPECT_GT(max(e, ddg::Scheme::AreaWeighted), 0.01) << shape;
    // Max's terms of a quad whose corners lie on one circle sum the same for either diagonal (inverted
    // about p, the other three corners fall on a line): the torus's flat quads are isosceles
    // trapezoids; on the cylinder and the cube, flips also pair triangles of neighbouring flat quads.
    if (std::string(shape).rfind("torus", 0) == 0) EXPECT_LT(max(e, ddg::Scheme::SphereInscribed), 1e-9);
    else
      EXPECT_GT(max(e, ddg::Scheme::SphereInscribed), 0.01) << shape;
    EXPECT_NE(e.moved.text.find("The surface is the same"), std::string::npos) << e.moved.text;
    expectLikeABuildAnew(e.document());
  }
}

TEST(Editor, AMeshWithNoFlatQuadSaysWhereFlipsKeepTheSurface) {
  Editor e = opened("icosphere:2");
  std::size_t flipped = 0;
  EXPECT_FALSE(e.flipRandomEdges(1, 10, flipped, FlipMode::KeepSurface).any());
  EXPECT_EQ(flipped, 0u);
  EXPECT_NE(e.messages.error.find("no edge can flip keeping the surface"), std::string::npos) << e.messages.error;
  EXPECT_NE(e.messages.error.find("cylinder"), std::string::npos);
  EXPECT_EQ(formatMeshId(e.document().id()), "icosphere:2:regular:1");
  EXPECT_GT(e.flipRandomEdges(1, 10, flipped, FlipMode::AnyEdge).any(), 0);  // any edge: the surface changes
}

TEST(Editor, ALinksFlipsThatKeepTheSurfaceReplayToTheSameTriangles) {
  Editor e = opened("torus:12");
  std::size_t flipped = 0;
  e.flipRandomEdges(4, 15, flipped, FlipMode::KeepSurface);
  e.flipRandomEdges(5, 3, flipped, FlipMode::AnyEdge);
  const std::string id = formatMeshId(e.document().id());
  EXPECT_EQ(id, "torus:12:regular:1+pflips:4:15+flips:5:3");
  Editor again = opened(id);
  EXPECT_EQ(again.document().mesh().faceVertices(), e.document().mesh().faceVertices());
}

}  // namespace
}  // namespace lab

namespace lab {
namespace {

TEST(Editor, ARegionThatChangesNothingAddsNoEditAndSaysSo) {
  Editor e = opened("plane:6:regular:1");
  ddg::RegionReport report;
  // A regular grid's right triangles: every edge is Delaunay (its opposite angles sum to π at most).
  EXPECT_FALSE(e.retriangulateRegion(10, 2, ddg::RegionTriangulation::Delaunay, 1, report).any());
  EXPECT_EQ(formatMeshId(e.document().id()), "plane:6:regular:1");
  EXPECT_NE(e.messages.error.find("Delaunay already"), std::string::npos) << e.messages.error;
  EXPECT_TRUE(e.retriangulateRegion(10, 2, ddg::RegionTriangulation::Random, 1, report).any());
}

}  // namespace
}  // namespace lab

namespace lab {
namespace {

// What undo must bring back: the id's text, the triangles and the positions.
struct Snapshot {
  std::string id;
  std::vector<Index> faceVertices, faceStart;
  std::vector<Vec3> positions;
  explicit Snapshot(const Editor& e)
      : id(formatMeshId(e.document().id())),
        faceVertices(e.document().mesh().faceVertices()),
        faceStart(e.document().mesh().faceStart()),
        positions(e.document().mesh().positions()) {}
  void expectShownBy(const Editor& e, const std::string& step) const {
    EXPECT_EQ(formatMeshId(e.document().id()), id) << step;
    EXPECT_EQ(e.document().mesh().faceVertices(), faceVertices) << step;
    EXPECT_EQ(e.document().mesh().faceStart(), faceStart) << step;
    EXPECT_EQ(e.document().mesh().positions(), positions) << step;
    expectLikeABuildAnew(e.document());
  }
};

// One edit of any kind is one step back and one step forward, to the identical id and mesh.
TEST(Editor, UndoAndRedoWalkEveryKindOfEditToTheIdenticalMesh) {
  Editor e = opened("cylinder:10:regular:1");
  std::vector<Snapshot> states{Snapshot(e)};
  std::size_t flipped = 0;
  ddg::RegionReport report;
  const std::vector<std::function<void()>> edits = {
      [&] { e.flipRandomEdges(5, 8, flipped, FlipMode::AnyEdge); },
      [&] { e.flipRandomEdges(2, 6, flipped, FlipMode::KeepSurface); },
      [&] {
        const auto& m = e.document().mesh();
        e.flipEdge(m.tailVertex(m.faceStart()[3]), m.tipVertex(m.faceStart()[3]));
      },
      [&] { e.retriangulateRegion(7, 2, ddg::RegionTriangulation::Random, 9, report); },
      [&] { e.move(4, e.document().mesh().position(4) + Vec3(0.01, 0.02, -0.03)); },
      [&] {
        ASSERT_TRUE(e.beginDrag(6));
        e.dragTo(6, e.document().mesh().position(6) * 1.05);
        e.endDrag();
      }};
  for (const auto& edit : edits) {
    edit();
    states.emplace_back(e);
    EXPECT_NE(states.back().id, states[states.size() - 2].id) << e.messages.error;
  }
  EXPECT_EQ(e.undoSteps(), edits.size());
  Change change;
  for (std::size_t k = edits.size(); k-- > 0;) {
    ASSERT_TRUE(e.undo(change)) << k << ": " << e.messages.error;
    states[k].expectShownBy(e, "undone to " + std::to_string(k));
  }
  EXPECT_FALSE(e.undo(change));
  for (std::size_t k = 1; k <= edits.size(); ++k) {
    ASSERT_TRUE(e.redo(change)) << k << ": " << e.messages.error;
    states[k].expectShownBy(e, "redone to " + std::to_string(k));
  }
  EXPECT_FALSE(e.redo(change));
  // A new edit after an undo ends what there was to redo.
  ASSERT_TRUE(e.undo(change));
  e.flipRandomEdges(11, 3, flipped, FlipMode::AnyEdge);
  EXPECT_EQ(e.redoSteps(), 0u);
  EXPECT_FALSE(e.redo(change));
}

TEST(Editor, UndoOfARegionThatSplitPolygonsBringsThePolygonsBack) {
  Editor e = opened("cube:2:regular:1:quads");
  const Snapshot quads(e);
  ddg::RegionReport report;
  ASSERT_TRUE(e.retriangulateRegion(0, 1, ddg::RegionTriangulation::Delaunay, 1, report).any()) << e.messages.error;
  EXPECT_GT(report.polygonsSplit, 0u);
  const Snapshot split(e);
  Change change;
  ASSERT_TRUE(e.undo(change));
  quads.expectShownBy(e, "undone");
  ASSERT_TRUE(e.redo(change));
  split.expectShownBy(e, "redone");
}

TEST(Editor, AScenesEditUndoneShowsTheSceneAgain) {
  Editor e = opened("scene:band");
  ASSERT_TRUE(e.scene());
  std::size_t flipped = 0;
  if (!e.flipRandomEdges(1, 2, flipped, FlipMode::AnyEdge).any()) GTEST_SKIP() << e.messages.error;
  EXPECT_FALSE(e.scene());
  Change change;
  ASSERT_TRUE(e.undo(change));
  EXPECT_TRUE(e.scene());
}

TEST(Editor, ALinksEditsAreStepsToUndoBackToItsShape) {
  Editor e = opened("torus:8+flips:1:3+move:3:0.1:0.2:0.3+flip:3-4");
  EXPECT_EQ(e.document().id().edits.size(), 3u);
  EXPECT_EQ(e.undoSteps(), 3u);
  Change change;
  while (e.undo(change)) {}
  Snapshot(opened("torus:8")).expectShownBy(e, "every edit of the link undone");
  while (e.redo(change)) {}
  Snapshot(opened("torus:8+flips:1:3+move:3:0.1:0.2:0.3+flip:3-4")).expectShownBy(e, "and redone");
}

// Two triangles of a flat quad (a, d, b, c) whose flip of edge ab would make (a, d, c) with c, d as given.
Editor quadOf(const char* c, const char* d) {
  Editor e;
  Change change;
  const std::string obj = std::string("v 0 0 0\nv 4 0 0\nv ") + c + "\nv " + d + "\nf 1 2 3\nf 2 1 4\n";
  EXPECT_TRUE(e.loadObj(obj, "quad.obj", false, {}, change)) << e.messages.error;
  return e;
}

TEST(Editor, AFlipThatWouldFoldOrDegenerateATriangleIsRefusedSayingWhy) {
  Editor folding = quadOf("-1 1 0", "-1 -1 0");  // the other diagonal lies outside the quad
  EXPECT_FALSE(folding.flipEdge(0, 1).any());
  EXPECT_NE(folding.messages.error.find("is refused: it would fold the triangle of vertices 1, 4 and 3 over: its "
                                        "normal 180.0° from vertex 1's"),
            std::string::npos)
      << folding.messages.error;
  EXPECT_EQ(folding.document().id().edits.size(), 0u);
  EXPECT_EQ(folding.undoSteps(), 0u);
  Editor collinear = quadOf("-1 1 0", "1 -1 0");  // vertex 1 on the other diagonal
  EXPECT_FALSE(collinear.flipEdge(0, 1).any());
  EXPECT_NE(collinear.messages.error.find("it would make the triangle of vertices 1, 4 and 3 degenerate"),
            std::string::npos)
      << collinear.messages.error;
  // Random flips of any edge pass such an edge by: here it is the only one, so none flips.
  std::size_t flipped = 0;
  EXPECT_FALSE(folding.flipRandomEdges(1, 1, flipped, FlipMode::AnyEdge).any());
  EXPECT_EQ(flipped, 0u);
  Editor convex = quadOf("1 1 0", "2 -1 0");
  EXPECT_TRUE(convex.flipEdge(0, 1).any()) << convex.messages.error;
}

// Random flips of any edge on a cube's corners could flip an edge whose quad's diagonal passes
// through a vertex: a triangle of three collinear corners. They pass such edges by.
TEST(Editor, RandomFlipsOfAnyEdgeMakeNoFaultyTriangle) {
  int faultyUnchecked = 0;  // seeds whose flips, unchecked, make a faulty triangle
  for (std::uint64_t seed = 1; seed <= 15; ++seed) {
    Editor e = opened("cube:3:regular:1");
    const ddg::SurfaceMesh before = e.document().mesh();
    const ddg::VertexNormals angle = e.document().normals(ddg::Scheme::AngleWeighted);
    ddg::PolygonSoup unchecked = before.soup();
    ddg::flipRandomEdges(unchecked, seed, 10, &before);
    const bool uncheckedFaults = ddg::firstFaultOfEdit(before, ddg::SurfaceMesh(unchecked), angle).has_value();
    faultyUnchecked += uncheckedFaults;
    std::size_t flipped = 0;
    e.flipRandomEdges(seed, 10, flipped, FlipMode::AnyEdge);
    EXPECT_EQ(flipped, 10u) << seed;
    EXPECT_FALSE(ddg::firstFaultOfEdit(before, e.document().mesh(), angle)) << seed;
    if (!uncheckedFaults) EXPECT_EQ(e.document().mesh().faceVertices(), ddg::SurfaceMesh(unchecked).faceVertices());
  }
  EXPECT_GT(faultyUnchecked, 0);
}

}  // namespace
}  // namespace lab
