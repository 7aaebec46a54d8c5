#pragma once
//! The homework's question, "do some definitions work better than others? when? why?", answered
//! for the procedural shape shown: each scheme's error against its exact normal, ranked.

#include <vector>

#include "document.h"

namespace lab {

//! One scheme's error against the exact normal over the interior vertices where both are defined,
//! in degrees. The curvature normals are compared up to their sign (they point along ±N as H or K
//! is positive or negative).
struct SchemeError {
  ddg::Scheme scheme = ddg::Scheme::EquallyWeighted;
  double rms = 0.0, max = 0.0;
  std::size_t compared = 0;
};

//! For each of the five schemes of the homework (kSchemes' order), a mesh where it does worst of the
//! five (tests/lab/ranking_test.cpp checks each): what a scheme's card opens. Angle weighting was the
//! worst of the five on no mesh of the catalogue with more than one interior vertex (some 6,000
//! shapes, tessellations, seeds and edits searched); its mesh is the coarsest bump, cut at random.
inline constexpr const char* kWhereWorst[5] = {"ellipsoid:4:random-flips:3", "uv-sphere:6:regular:1",
                                               "bump:2:regular:4+flips:4:8", "icosphere:3:random-flips:1",
                                               "cylinder:4:anisotropic:6+region:6:2:random:6"};

//! The six schemes' errors, smallest RMS first (ties in the schemes' order; those with no vertex to
//! compare last); none without an exact normal (a file, a scene).
std::vector<SchemeError> rankedErrors(const Document& doc);

}  // namespace lab
