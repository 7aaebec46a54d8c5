// Statistics of the angles between schemes.
#include "analysis.h"

#include <cmath>

#include <gtest/gtest.h>

namespace ddg {
namespace {

TEST(Analysis, AnglesBetweenSkipUndefinedVertices) {
  VertexNormals a{{Vec3(0, 0, 1), Vec3(0, 0, 1), Vec3(1, 0, 0)}, {1, 1, 0}};
  VertexNormals b{{Vec3(0, 0, 1), Vec3(1, 0, 0), Vec3(1, 0, 0)}, {1, 1, 1}};
  const VertexAngles angles = anglesBetween(a, b);
  EXPECT_EQ(angles.degrees[0], 0.0);
  EXPECT_NEAR(angles.degrees[1], 90.0, 1e-12);
  EXPECT_FALSE(angles.defined[2]);
  const AngleStatistics s = angleStatistics(angles);
  EXPECT_EQ(s.count, 2u);
  EXPECT_EQ(s.undefined, 1u);
  EXPECT_NEAR(s.mean, 45.0, 1e-12);
  EXPECT_NEAR(s.rms, std::sqrt(90.0 * 90.0 / 2), 1e-12);
  EXPECT_NEAR(s.max, 90.0, 1e-12);
}

TEST(Analysis, NinetyFifthPercentileIsTheNearestRank) {
  VertexAngles angles;
  for (int i = 1; i <= 100; ++i) {
    angles.degrees.push_back(double(101 - i));  // 100 .. 1, unsorted input
    angles.defined.push_back(1);
  }
  const AngleStatistics s = angleStatistics(angles);
  EXPECT_EQ(s.p95, 95.0);
  EXPECT_EQ(s.max, 100.0);
  EXPECT_NEAR(s.mean, 50.5, 1e-12);
  EXPECT_EQ(angleStatistics(VertexAngles{}).count, 0u);
}

TEST(Analysis, HistogramCountsEveryDefinedAngleOnce) {
  VertexAngles angles{{0.0, 0.5, 1.0, 9.99, 10.0, 25.0, 3.0}, {1, 1, 1, 1, 1, 1, 0}};
  const auto h = angleHistogram(angles, 10, 0.0, 10.0);
  ASSERT_EQ(h.size(), 10u);
  EXPECT_EQ(h[0], 2u);  // 0 and 0.5
  EXPECT_EQ(h[1], 1u);  // 1.0
  EXPECT_EQ(h[9], 3u);  // 9.99, and 10 and 25 clamped into the last bin
  EXPECT_EQ(h[3], 0u);  // 3.0 is undefined
}

}  // namespace
}  // namespace ddg
