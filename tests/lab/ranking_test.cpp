// The schemes ranked against the exact normal of the shape shown.

#include "ranking.h"

#include <gtest/gtest.h>

#include "edits.h"

namespace lab {
namespace {

Editor opened(const char* id) {
  Editor e;
  Change change;
  EXPECT_TRUE(e.open(id, change)) << e.messages.error;
  return e;
}

TEST(Ranking, SortsTheSixByTheirErrorAndFollowsEdits) {
  Editor e = opened("cylinder:16:random-flips:1");
  const auto ranked = rankedErrors(e.document());
  ASSERT_EQ(ranked.size(), ddg::kSchemeCount);
  for (std::size_t r = 1; r < ranked.size(); ++r)
    if (ranked[r].compared) EXPECT_LE(ranked[r - 1].rms, ranked[r].rms);
  // On the random-flip cylinder's planar quads angle weighting is exact; equal weighting is not.
  auto of = [](const std::vector<SchemeError>& v, ddg::Scheme s) {
    for (const auto& e : v)
      if (e.scheme == s) return e;
    return SchemeError{};
  };
  EXPECT_LT(of(ranked, ddg::Scheme::AngleWeighted).rms, 1e-9);
  EXPECT_GT(of(ranked, ddg::Scheme::EquallyWeighted).rms, 0.1);
  EXPECT_EQ(of(ranked, ddg::Scheme::GaussCurvature).compared, 0u);  // K = 0 everywhere: undefined, last
  EXPECT_EQ(ranked.back().scheme, ddg::Scheme::GaussCurvature);
  // An edit moves the errors: flips of any edge bend the surface.
  std::size_t flipped = 0;
  e.flipRandomEdges(3, 30, flipped, FlipMode::AnyEdge);
  EXPECT_GT(of(rankedErrors(e.document()), ddg::Scheme::AngleWeighted).rms, 1e-6);
}

TEST(Ranking, TheCurvatureNormalsAreComparedUpToTheirSign) {
  // On the saddle H changes sign: the mean-curvature normal points along -N where H < 0, and is
  // still counted close there.
  Editor e = opened("monkey-saddle:16:regular:1");
  for (const auto& r : rankedErrors(e.document())) {
    EXPECT_LE(r.max, 90.0) << ddg::schemeId(r.scheme);
    EXPECT_GT(r.compared, 0u);
  }
}

TEST(Ranking, NoneWithoutAnExactNormal) {
  Editor e = opened("scene:one-ring");
  EXPECT_TRUE(rankedErrors(e.document()).empty());
}

TEST(Ranking, EachCardsMeshIsWhereItsSchemeDoesWorstOfTheFive) {
  for (std::size_t k = 0; k < 5; ++k) {
    Editor e = opened(kWhereWorst[k]);
    double worst = -1.0;
    ddg::Scheme last = ddg::Scheme::GaussCurvature;
    for (const SchemeError& r : rankedErrors(e.document()))
      if (r.scheme != ddg::Scheme::GaussCurvature && r.compared && r.rms > worst) worst = r.rms, last = r.scheme;
    EXPECT_EQ(last, ddg::kSchemes[k]) << kWhereWorst[k];
    EXPECT_EQ(e.messages.error, "") << kWhereWorst[k];
  }
}

}  // namespace
}  // namespace lab
