#pragma once
//! Comparing normals: angles between schemes per vertex, and their statistics per mesh.

#include <span>
#include <vector>

#include "normals.h"

namespace ddg {

//! Summary of a set of angles (degrees) over the vertices where both normals are defined.
struct AngleStatistics {
  std::size_t count = 0;      //!< vertices compared
  std::size_t undefined = 0;  //!< vertices skipped because either normal is undefined
  double mean = 0.0, rms = 0.0, p95 = 0.0, max = 0.0, min = 0.0;
};

//! Per vertex, the angle in degrees between a and b; `defined` says where both are defined.
struct VertexAngles {
  std::vector<double> degrees;
  std::vector<std::uint8_t> defined;
};
VertexAngles anglesBetween(const VertexNormals& a, const VertexNormals& b);

//! Mean, RMS, 95th percentile (nearest rank) and maximum of the defined angles.
AngleStatistics angleStatistics(const VertexAngles& angles);

//! Counts of the defined angles in `bins` equal bins over [lo, hi]; values outside go to the end bins.
std::vector<std::size_t> angleHistogram(const VertexAngles& angles, std::size_t bins, double lo, double hi);

}  // namespace ddg
