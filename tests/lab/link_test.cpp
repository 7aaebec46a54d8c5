// Links: the view's state in the URL hash, read with located errors and written back whole.

#include "link.h"

#include <cmath>

#include <gtest/gtest.h>

#include "random.h"

namespace lab {
namespace {

Link fullLink() {
  Link l;
  l.mesh = "cube:2:random-flips:1+flips:3:4";
  l.scheme = ddg::Scheme::SphereInscribed;
  l.wireframe = false, l.flat = true, l.heatmap = true;
  l.glyphs = GlyphMode::All;
  l.heatA = HeatTarget{ddg::Scheme::AreaWeighted}, l.heatB = HeatTarget::exact();
  l.camera = CameraView{0.5f, -0.25f, 3.5f, {0.125f, -1.0f, 2.0f}};
  l.uiScale = 1.5f, l.glyphLength = 2.5f;
  l.presentation = true, l.lightTheme = true, l.split = ddg::Scheme::MeanCurvature;
  return l;
}

TEST(Link, EveryFieldRoundTrips) {
  const Link l = fullLink();
  const std::string text = formatLink(l);
  EXPECT_EQ(text,
            "#mesh=cube:2:random-flips:1+flips:3:4&scheme=sphere-inscribed&wire=0&flat=1&glyphs=all&heat=1&ha=area-"
            "weighted&hb=exact"
            "&cam=0.500,-0.250,3.5,0.125,-1,2&ui=1.50&glen=2.50&present=1&theme=light&split=mean-curvature");
  const ParsedLink parsed = parseLink(text);
  EXPECT_TRUE(parsed.errors.empty());
  EXPECT_EQ(parsed.link, l);
}

TEST(Link, TheStandardSizesAreLeftOut) {
  Link l = fullLink();
  l.uiScale = kUiScale.standard, l.glyphLength = kGlyphLength.standard;
  const std::string text = formatLink(l);
  EXPECT_EQ(text.find("&ui="), std::string::npos);
  EXPECT_EQ(text.find("&glen="), std::string::npos);
}

TEST(Link, PresentationTheThemeAndTheSplitAreWrittenOnlyWhereOn) {
  Link l = fullLink();
  l.presentation = false, l.lightTheme = false, l.split.reset();
  const std::string text = formatLink(l);
  for (const char* field : {"present=", "theme=", "split="}) EXPECT_EQ(text.find(field), std::string::npos) << field;
  const Link read = parseLink(text).link;
  EXPECT_FALSE(read.presentation.has_value());  // silent: the viewer's choice stays
  EXPECT_FALSE(read.lightTheme.has_value());
  EXPECT_FALSE(read.split.has_value());
  EXPECT_EQ(parseLink("#present=0&theme=dark").link.presentation, false);
  EXPECT_EQ(parseLink("#present=0&theme=dark").link.lightTheme, false);
  EXPECT_FALSE(parseLink("#split=no-such-scheme").link.split.has_value());
}

TEST(Link, AHeatmapPairWrittenAsIndicesReadsAsBefore) {
  const ParsedLink p = parseLink("#ha=1&hb=6");
  EXPECT_EQ(p.link.heatA, (HeatTarget{ddg::Scheme::AreaWeighted}));
  EXPECT_EQ(p.link.heatB, HeatTarget::exact());
  EXPECT_EQ(parseLink("ha=99&hb=-4").link.heatA, (HeatTarget{ddg::Scheme::GaussCurvature}));  // clamped
  EXPECT_EQ(parseLink("ha=99&hb=-4").link.heatB, (HeatTarget{ddg::Scheme::EquallyWeighted}));
  EXPECT_EQ(parseLink("ha=exact").link.heatA,
            (HeatTarget{ddg::Scheme::EquallyWeighted}));  // only B compares with the exact normal
}

TEST(Link, AViewThatIsNotSixFiniteNumbersIsAnErrorNamingIt) {
  for (const char* cam :
       {"1e99,0,1e99,0,0,0", "nan,0,1,0,0,0", "1,2,3", "1,2,3,4,5,6,7", "a,b,c,d,e,f", "1,2,3,4,5,inf", ""}) {
    const ParsedLink p = parseLink(std::string("#mesh=torus&cam=") + cam);
    ASSERT_EQ(p.errors.size(), 1u) << cam;
    EXPECT_FALSE(p.link.camera) << cam;
    EXPECT_EQ(p.link.mesh, "torus");
    EXPECT_NE(describe(p.errors[0]).find(std::string("'cam=") + cam + "' is not six finite numbers"), std::string::npos)
        << describe(p.errors[0]);
  }
  EXPECT_TRUE(parseLink("cam=1e99,0,1,0,0,0&cam=1,0,1,0,0,0").errors.empty());  // the last one counts
}

TEST(Link, HostileNumbersNeverGiveNaNOrInfinity) {
  ddg::Random rng(11);
  const char* numbers[] = {"nan", "-nan", "inf",  "-inf", "1e999", "-1e999", "99999999999999999999",
                           "abc", "",     "0x10", "-0"};
  for (int i = 0; i < 2000; ++i) {
    auto n = [&] { return std::string(numbers[std::size_t(rng.uniform(0, std::size(numbers)))]); };
    const ParsedLink p =
        parseLink("#ui=" + n() + "&glen=" + n() + "&ha=" + n() + "&hb=" + n() + "&cam=" + n() + "," + n() + ",1,0,0,0");
    ASSERT_TRUE(p.link.uiScale && p.link.glyphLength);
    EXPECT_TRUE(std::isfinite(*p.link.uiScale) && *p.link.uiScale >= kUiScale.lo && *p.link.uiScale <= kUiScale.hi);
    EXPECT_TRUE(std::isfinite(*p.link.glyphLength) && *p.link.glyphLength >= kGlyphLength.lo &&
                *p.link.glyphLength <= kGlyphLength.hi);
    const std::string again = formatLink(p.link);
    EXPECT_EQ(again.find("nan"), std::string::npos) << again;
    EXPECT_EQ(again.find("inf"), std::string::npos) << again;
  }
}

TEST(Link, PartsItDoesNotKnowArePassedOver) {
  const ParsedLink p = parseLink("#scheme=nope&zoom=3&&noequals&wire=1");
  EXPECT_FALSE(p.link.scheme);
  EXPECT_EQ(p.link.wireframe, true);
  EXPECT_TRUE(p.errors.empty());
}

}  // namespace
}  // namespace lab
