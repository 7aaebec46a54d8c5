// Each demonstration's sentences hold on the views their links open, opened cold.

#include "demonstrations.h"

#include <gtest/gtest.h>

namespace lab {
namespace {

TEST(Demonstrations, EveryStepOpensWithoutAnErrorAndItsClaimHolds) {
  ASSERT_GE(demonstrations().size(), 4u);
  int claims = 0;
  for (const Demonstration& d : demonstrations()) {
    EXPECT_EQ(findDemonstration(d.id), &d);
    ASSERT_GE(d.steps.size(), 2u) << d.id;
    for (const DemoStep& step : d.steps) {
      Editor editor;
      View view;
      openLink(step.link, editor, view);
      EXPECT_EQ(editor.messages.error, "") << step.link;
      view.heat.update(editor.document());
      EXPECT_TRUE(claimHolds(step, editor, view))
          << step.link << ": " << step.sentence << " (moved " << editor.moved.max[std::size_t(step.scheme)]
          << "°, heatmap max " << view.heat.stats.max << "°)";
      claims += step.claim != Claim::None;
    }
  }
  EXPECT_GE(claims, 4);
  EXPECT_EQ(findDemonstration("nope"), nullptr);
}

// A claim can fail: the cylinder's "did not move" is false of equal weighting, and "off by more" of
// the sphere-inscribed normal on the sphere.
TEST(Demonstrations, AClaimCanFail) {
  const Demonstration& tessellation = *findDemonstration("tessellation");
  DemoStep step = tessellation.steps[2];
  Editor editor;
  View view;
  openLink(step.link, editor, view);
  ASSERT_TRUE(claimHolds(step, editor, view));
  step.scheme = ddg::Scheme::EquallyWeighted;
  EXPECT_FALSE(claimHolds(step, editor, view));
  step = findDemonstration("sphere-inscribed")->steps[0];
  Editor e2;
  View v2;
  openLink(step.link, e2, v2);
  v2.heat.update(e2.document());
  step.claim = Claim::HeatmapMaxAbove;
  EXPECT_FALSE(claimHolds(step, e2, v2));
}

TEST(Demonstrations, AnInstructorsOwnSequenceIsReadFromLinksAndSentences) {
  const auto d =
      demonstrationFromText("#mesh=torus:8 A torus, regular.\r\n\n  #mesh=cube:2&scheme=mean-curvature  Its cube\n");
  ASSERT_TRUE(d);
  ASSERT_EQ(d->steps.size(), 2u);
  EXPECT_EQ(d->steps[0].link, "#mesh=torus:8");
  EXPECT_EQ(d->steps[0].sentence, "A torus, regular.");
  EXPECT_EQ(d->steps[1].link, "#mesh=cube:2&scheme=mean-curvature");
  EXPECT_EQ(d->steps[1].sentence, "Its cube");
  std::string why;
  EXPECT_FALSE(demonstrationFromText("#mesh=torus:8\nnot a link\n", &why));
  EXPECT_EQ(why, "line 2 does not start with a link (#mesh=…)");
  EXPECT_FALSE(demonstrationFromText("\n \n", &why));
}

}  // namespace
}  // namespace lab
