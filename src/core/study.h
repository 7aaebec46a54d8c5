#pragma once
//! How each scheme's error against the exact normal shrinks as a procedural surface is refined.

#include <array>
#include <string>
#include <vector>

#include "analysis.h"
#include "surfaces.h"

namespace ddg {

//! The angle (degrees) between a scheme's normals and the exact normal, at interior vertices. The
//! mean-curvature normal is compared with sign(H)·N and the Gauss-curvature normal with sign(K)·N (the
//! directions they converge to), and only where |H| (|K|) is at least kCurvatureFloor of its largest
//! value on the shape: where it vanishes their direction is ill-conditioned (any small error in a
//! vector of length ≈ H·area turns it), which says nothing about convergence.
inline constexpr double kCurvatureFloor = 0.1;
VertexAngles anglesToExact(const ShapeMesh& shape, const VertexNormals& normals, Scheme s);

struct StudyLevel {
  int resolution = 0;
  Index vertices = 0, faces = 0;
  double meanEdge = 0.0;                            //!< h
  std::array<AngleStatistics, kSchemeCount> error;  //!< per scheme, against the exact normal
};

struct Study {
  std::string shape;
  Tessellation tessellation = Tessellation::Regular;
  std::vector<StudyLevel> levels;
  //! Per scheme, the least-squares slope of log(RMS error) against log(h) over the levels whose error is
  //! above rounding (kExactDegrees): NaN where fewer than 3 are (the scheme is exact there, or nothing
  //! was compared).
  std::array<double, kSchemeCount> order{};
};

//! The study over `levels` refinements (resolution doubling each time, from half the default).
Study convergenceStudy(std::string_view shape, Tessellation t, int levels = 5, std::uint64_t seed = 1);

//! RMS errors below this (degrees) count as exact: rounding, not discretization.
inline constexpr double kExactDegrees = 1e-9;
//! Whether a level's error says something of convergence: some vertex compared, the error above rounding.
inline bool aboveRounding(const AngleStatistics& e) { return e.count > 0 && e.rms > kExactDegrees; }

}  // namespace ddg
