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

//! The six schemes' errors, smallest RMS first (ties in the schemes' order; those with no vertex to
//! compare last); none without an exact normal (a file, a scene).
std::vector<SchemeError> rankedErrors(const Document& doc);

}  // namespace lab
