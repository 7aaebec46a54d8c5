// The facts the convergence study shows, and that must hold.
#include "study.h"

#include <cmath>

#include <gtest/gtest.h>

namespace ddg {
namespace {

double rms(const StudyLevel& level, Scheme s) { return level.error[std::size_t(s)].rms; }

TEST(Study, SphereInscribedIsExactOnInscribedMeshesAtEveryLevel) {
  for (const char* shape : {"uv-sphere", "icosphere"})
    for (Tessellation t : tessellationsOf(shape)) {
      const Study study = convergenceStudy(shape, t, 5);
      for (const StudyLevel& level : study.levels) {
        EXPECT_GT(level.error[std::size_t(Scheme::SphereInscribed)].count, 0u);
        EXPECT_LT(rms(level, Scheme::SphereInscribed), kExactDegrees)
            << shape << " " << tessellationId(t) << " " << level.resolution;
        EXPECT_LT(level.error[std::size_t(Scheme::SphereInscribed)].max, kExactDegrees);
      }
    }
}

TEST(Study, AngleWeightedAtTheCubeIsExactForEveryTriangulation) {
  // The cube's reference normal at edges and corners is the angle-weighted answer (the normalized sum
  // of its faces' normals): angle weighting meets it whatever the triangulation; equal weighting not.
  for (Tessellation t : tessellationsOf("cube")) {
    const Study study = convergenceStudy("cube", t, 4);
    for (const StudyLevel& level : study.levels)
      EXPECT_LT(level.error[std::size_t(Scheme::AngleWeighted)].max, 1e-9) << tessellationId(t);
  }
  const Study flips = convergenceStudy("cube", Tessellation::RandomFlips, 4);
  EXPECT_GT(rms(flips.levels.back(), Scheme::EquallyWeighted), 1.0);
}

TEST(Study, RegularTessellationsConvergeAtSecondOrder) {
  // Every scheme, on smooth shapes meshed by a regular grid: fitted order above 1.5, or exact.
  // (Not the uv-sphere, whose poles of valence 2n converge slower, nor the icosphere, whose twelve
  // valence-5 vertices do: both are in the README's table.)
  for (const char* shape : {"torus", "ellipsoid", "saddle", "bump", "monkey-saddle"}) {
    const Study study = convergenceStudy(shape, Tessellation::Regular, 5);
    for (std::size_t s = 0; s < kSchemeCount; ++s) {
      const double first = study.levels.front().error[s].rms, last = study.levels.back().error[s].rms;
      if (std::isnan(study.order[s])) {
        EXPECT_LT(last, kExactDegrees) << shape << " " << schemeId(kSchemes[s]) << ": no order, yet not exact";
        continue;
      }
      EXPECT_GT(study.order[s], 1.5) << shape << " " << schemeId(kSchemes[s]);
      EXPECT_LT(last, first / 20.0) << shape << " " << schemeId(kSchemes[s]);  // four halvings of h
    }
  }
}

TEST(Study, OnTheRandomFlipCylinderEqualWeightingConvergesSlowlyAndAngleWeightingIsExact) {
  const Study study = convergenceStudy("cylinder", Tessellation::RandomFlips, 5);
  const std::size_t eq = std::size_t(Scheme::EquallyWeighted), angle = std::size_t(Scheme::AngleWeighted);
  EXPECT_LT(study.order[eq], 1.3);  // first order at best, where the regular grid gives exact
  EXPECT_GT(rms(study.levels.back(), Scheme::EquallyWeighted), 0.1);
  for (const StudyLevel& level : study.levels) EXPECT_LT(level.error[angle].rms, kExactDegrees);
  // The same cylinder with regular diagonals: every scheme exact.
  const Study regular = convergenceStudy("cylinder", Tessellation::Regular, 3);
  EXPECT_LT(rms(regular.levels.back(), Scheme::EquallyWeighted), kExactDegrees);
}

TEST(Study, OnJitteredMeshesEverySchemeConvergesAtFirstOrderWhereTheCurvatureIsNotSmall) {
  // Jittered within a fraction of each cell's shorter side (no fold, no sliver), the ellipsoid's
  // normals all converge, at first order: the irregular cells, not the schemes, cost the second.
  const Study study = convergenceStudy("ellipsoid", Tessellation::Jitter, 5);
  for (Scheme s : kSchemes) {
    EXPECT_GT(study.order[std::size_t(s)], 0.8) << schemeId(s);
    EXPECT_LT(study.order[std::size_t(s)], 1.7) << schemeId(s);
    EXPECT_LT(rms(study.levels.back(), s), rms(study.levels.front(), s) / 3.0) << schemeId(s);
  }
  // On the monkey saddle, where H is small over much of the surface, the mean-curvature normal's
  // direction (that of the cotan vector, whose error does not shrink with it) hardly converges,
  // while angle weighting's does.
  const Study saddle = convergenceStudy("monkey-saddle", Tessellation::Jitter, 5);
  EXPECT_LT(saddle.order[std::size_t(Scheme::MeanCurvature)], 0.5);
  EXPECT_GT(rms(saddle.levels.back(), Scheme::MeanCurvature), 10.0);
  EXPECT_GT(saddle.order[std::size_t(Scheme::AngleWeighted)], 0.8);
}

TEST(Study, AngleWeightingIsLeftByRandomFlipsOnlyWhereTheCellsArePlanar) {
  // A planar quad's tip angles at a corner sum the same for either diagonal: on the cylinder random
  // flips leave angle weighting exact (above); on the curved cells of the monkey saddle and the bump
  // they multiply its error.
  const std::size_t angle = std::size_t(Scheme::AngleWeighted);
  for (const char* shape : {"monkey-saddle", "bump"}) {
    const double flipped = convergenceStudy(shape, Tessellation::RandomFlips, 5).levels.back().error[angle].rms;
    const double regular = convergenceStudy(shape, Tessellation::Regular, 5).levels.back().error[angle].rms;
    EXPECT_GT(flipped, 4.0 * regular) << shape;
  }
}

}  // namespace
}  // namespace ddg
