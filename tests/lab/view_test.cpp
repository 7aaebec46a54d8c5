// Links opened: every link of the corpus opens to the state the app showed for it before the lab
// was split out of it (recorded in the browser: tools/record_links.mjs), and reopens to itself.

#include "view.h"

#include "screen.h"

#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace lab {
namespace {

struct Opened {
  Editor editor;
  View view;
  LinkOutcome outcome;
  explicit Opened(const std::string& link) : outcome(openLink(link, editor, view)) {}
  std::string cam() const {
    const std::string h = formatLink(linkOf(editor, view));
    const std::size_t at = h.find("cam=") + 4;
    return h.substr(at, h.find('&', at) - at);
  }
};

nlohmann::json stateOf(const Opened& o) {
  const Document& d = o.editor.document();
  const auto& a = o.editor.awaited;
  return {{"link", ""},
          {"mesh", formatMeshId(d.id())},
          {"vertices", d.mesh().nVertices()},
          {"faces", d.mesh().nFaces()},
          {"error", o.editor.messages.error},
          {"awaiting", a ? nlohmann::json{{"name", a->file.name}, {"edits", a->editCount}} : nlohmann::json(nullptr)},
          {"scheme", std::string(ddg::schemeId(o.view.scheme))},
          {"wireframe", o.view.wireframe},
          {"flat", o.view.flat},
          {"glyphs", o.view.glyphs},
          {"heatmap", o.view.heatmap},
          {"glyphMode", o.view.glyphMode() == GlyphMode::Off   ? "0"
                        : o.view.glyphMode() == GlyphMode::All ? "all"
                                                               : "1"},
          {"heatA", heatTargetId(o.view.heat.a)},
          {"heatB", heatTargetId(o.view.heat.b)},
          {"uiScale", double(o.view.uiScale)},
          {"glyphLength", double(o.view.glyphLength)},
          {"cam", o.cam()},
          {"scene", o.editor.scene() ? nlohmann::json(o.editor.scene()->id) : nlohmann::json(nullptr)}};
}

TEST(View, EveryLinkOfTheCorpusOpensAsItDidAndReopensToItself) {
  std::ifstream corpus(NL_LINK_CORPUS);
  ASSERT_TRUE(corpus) << NL_LINK_CORPUS;
  int links = 0;
  for (std::string line; std::getline(corpus, line);) {
    nlohmann::json expected = nlohmann::json::parse(line);
    const std::string link = expected["link"];
    const Opened opened(link);
    nlohmann::json got = stateOf(opened);
    got["link"] = link;
    EXPECT_EQ(got, expected) << link;
    // The address bar's link of what is shown opens to the same mesh and view.
    const Opened again(formatLink(linkOf(opened.editor, opened.view)));
    nlohmann::json reopened = stateOf(again);
    reopened["link"] = link, reopened["error"] = got["error"];
    if (got["awaiting"].is_null()) EXPECT_EQ(reopened, got) << link;
    ++links;
  }
  EXPECT_GE(links, 80);
}

TEST(View, TheREADMEsLinksOpenWithoutAnError) {
  std::ifstream readme(NL_README);
  ASSERT_TRUE(readme) << NL_README;
  int links = 0;
  for (std::string line; std::getline(readme, line);)
    for (std::size_t at = line.find("`#mesh="); at != std::string::npos; at = line.find("`#mesh=", at + 1)) {
      const std::string link = line.substr(at + 1, line.find('`', at + 1) - at - 1);
      const Opened o(link);
      EXPECT_EQ(o.editor.messages.error, "") << link;
      EXPECT_EQ(parseLink(formatLink(linkOf(o.editor, o.view))).link.mesh, parseLink(link).link.mesh) << link;
      ++links;
    }
  EXPECT_GE(links, 3);
}

TEST(View, AShippedMeshIsToBeFetchedWithItsEditsAndTheDefaultShowsMeanwhile) {
  const Opened o("#mesh=file:bunny.obj+flips:1:2&scheme=mean-curvature");
  ASSERT_TRUE(o.outcome.fetch);
  EXPECT_EQ(o.outcome.fetch->first, "bunny.obj");
  EXPECT_EQ(o.outcome.fetch->second, "+flips:1:2");
  EXPECT_EQ(formatMeshId(o.editor.document().id()), kDefaultMesh);
  EXPECT_EQ(o.view.scheme, ddg::Scheme::MeanCurvature);
}

TEST(View, ALinkToTheMeshShownKeepsItAndItsEdits) {
  Editor editor;
  View view;
  openLink("#mesh=torus:8+flips:1:3", editor, view);
  const int shown = editor.meshesShown;
  const LinkOutcome again = openLink("#mesh=torus:8:regular:1+flips:1:3&wire=0", editor, view);
  EXPECT_EQ(editor.meshesShown, shown);
  EXPECT_FALSE(again.change.any());
  EXPECT_FALSE(view.wireframe);
}

TEST(View, ALinkOpensPresentationTheLightThemeAndTheSplitAndReopensToItself) {
  Editor editor;
  View view;
  const LinkOutcome opened =
      openLink("#mesh=torus:8&scheme=equally-weighted&present=1&theme=light&split=angle-weighted", editor, view);
  EXPECT_TRUE(view.presentation);
  EXPECT_TRUE(view.lightTheme);
  EXPECT_EQ(view.split, ddg::Scheme::AngleWeighted);
  EXPECT_EQ(view.schemeOf(1), ddg::Scheme::AngleWeighted);
  EXPECT_TRUE(opened.attributes && opened.glyphs);  // the right half to draw anew
  const std::string link = formatLink(linkOf(editor, view));
  EXPECT_NE(link.find("&present=1&theme=light&split=angle-weighted"), std::string::npos) << link;
  // A link silent on them (one written before they were): the viewer's presentation and theme stay,
  // the view is single again, as the link shows it.
  const LinkOutcome single = openLink("#mesh=torus:8&scheme=equally-weighted", editor, view);
  EXPECT_TRUE(view.presentation && view.lightTheme);
  EXPECT_FALSE(view.split.has_value());
  EXPECT_TRUE(single.attributes);
  openLink("#present=0&theme=dark", editor, view);
  EXPECT_FALSE(view.presentation || view.lightTheme);
}

TEST(Screen, APressNearAVertexFindsTheNearestInFrontOfTheCamera) {
  ddg::PolygonSoup soup;
  soup.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  soup.addFace({0, 1, 2});
  const ddg::SurfaceMesh m{soup};
  const glm::mat4 identity(1.0f);  // clip = position: x, y in [-1, 1] onto 200 x 100 pixels from x0 = 50
  const ScreenRect rect{50.0f, 200.0f, 100.0f};
  // Vertex 1 at (1, 0): pixel (250, 50); vertex 0 at (150, 50); vertex 2 at (150, 0).
  EXPECT_EQ(nearestVertexOnScreen(m, Vec3(0.0), identity, rect, 247.0, 53.0, 8.0), std::optional<Index>(1));
  EXPECT_EQ(nearestVertexOnScreen(m, Vec3(0.0), identity, rect, 150.0, 4.0, 8.0), std::optional<Index>(2));
  EXPECT_FALSE(nearestVertexOnScreen(m, Vec3(0.0), identity, rect, 200.0, 50.0, 8.0));  // none within 8 pixels
  glm::mat4 behind(1.0f);
  behind[3][3] = -1.0f;  // w = -1: every vertex behind the camera
  EXPECT_FALSE(nearestVertexOnScreen(m, Vec3(0.0), behind, rect, 250.0, 50.0, 8.0));
}

}  // namespace
}  // namespace lab

namespace lab {
namespace {

// The wireframe shows only where the edges are a few pixels apart: a coarse mesh at the default
// view, not a fine one, which a zoom in brings back.
TEST(View, TheWireframeShowsWhereItsEdgesAreAFewPixelsApart) {
  View v;
  v.camera.reset(1.0f);
  const float height = 750.0f;
  const double across = 2.0 * 3.2 * std::tan(M_PI / 8.0);  // the view's height at the target
  EXPECT_NEAR(edgePixels(0.1, v.camera, height), 0.1 / across * height, 1e-3);
  const double coarse = 8.0 * across / height, fine = 2.0 * across / height;  // 8 and 2 pixels apart
  EXPECT_TRUE(v.wireframeShown(coarse, height, 1.0f));
  EXPECT_FALSE(v.wireframeShown(fine, height, 1.0f));
  EXPECT_FALSE(v.wireframeShown(coarse, height, 2.5f));  // 8 device pixels are 3.2 CSS pixels
  v.camera.distance /= 3.0f;                             // zoomed in: 6 pixels apart
  EXPECT_TRUE(v.wireframeShown(fine, height, 1.0f));
  v.wireframe = false;
  EXPECT_FALSE(v.wireframeShown(coarse, height, 1.0f));
}

}  // namespace
}  // namespace lab

namespace lab {
namespace {

// A heatmap of one value (every vertex the same angle) says so, and is scaled to a middle colour.
TEST(View, AHeatmapOfOneValueSaysSoAndIsNotSaturated) {
  Editor e;
  Change change;
  ASSERT_TRUE(e.open("plane:4:regular:1", change));  // every scheme's normal is +z: every angle 0
  Heatmap h;
  h.update(e.document());
  EXPECT_TRUE(h.oneValue());
  EXPECT_EQ(h.stats.min, h.stats.max);
  ASSERT_TRUE(e.open("icosphere:2:jitter:1", change));
  h.fitRange = true;
  h.update(e.document());
  EXPECT_FALSE(h.oneValue());
  EXPECT_LT(h.stats.min, h.stats.max);
  EXPECT_EQ(h.max, float(h.stats.p95));
  h.stats.min = h.stats.max = 2.38;  // as the chamfered cube's every vertex
  EXPECT_TRUE(h.oneValue());
}

}  // namespace
}  // namespace lab

namespace lab {
namespace {

TEST(View, LogTicksArePowersOfTenOrOneTwoFiveWithinTheRange) {
  EXPECT_EQ(logTicks(0.003, 7.0), (std::vector<double>{0.01, 0.1, 1.0}));
  EXPECT_EQ(logTicks(0.03, 0.9), (std::vector<double>{0.05, 0.1, 0.2, 0.5}));
  EXPECT_EQ(logTicks(1.0, 100.0), (std::vector<double>{1.0, 10.0, 100.0}));
  EXPECT_TRUE(logTicks(0.0, 1.0).empty());
  EXPECT_TRUE(logTicks(2.0, 1.0).empty());
  for (double t : logTicks(1.3e-7, 4.2e-2)) EXPECT_TRUE(t >= 1.3e-7 && t <= 4.2e-2) << t;
}

}  // namespace
}  // namespace lab
