#pragma once
//! The heatmap: per vertex, the angle between two schemes' normals (or a scheme's and the exact
//! normal), with its statistics and histogram over the mesh.

#include <vector>

#include "analysis.h"
#include "document.h"
#include "link.h"

namespace lab {

struct Heatmap {
  HeatTarget a{ddg::Scheme::EquallyWeighted}, b{ddg::Scheme::AngleWeighted};
  float max = 5.0f;      //!< the colour scale's top, in degrees
  bool fitRange = true;  //!< the next update fits `max` to the 95th percentile (a new mesh or pair)
  ddg::AngleStatistics stats;
  std::vector<float> histogram;  //!< 32 bins from 0 to max

  //! The normals a target names in `doc` (the exact normal's only where the document has one).
  static const ddg::VertexNormals& normals(const Document& doc, HeatTarget t);
  //! The pair made valid for `doc`: the exact normal only where it has one.
  void fit(const Document& doc);
  //! The statistics and histogram over the whole mesh; returns the angles they came from.
  ddg::VertexAngles update(const Document& doc);
  //! Whether every vertex compared has the same angle (to 1e-9 of it): its colours then say nothing,
  //! and the scale is set so that they are one middle colour, not saturated.
  bool oneValue() const;
  //! Vertex v's angle in degrees, and whether both normals are defined there.
  float valueAt(const Document& doc, Index v, bool& defined) const;
};

}  // namespace lab
