#pragma once
//! Demonstrations for a lecture: named sequences of prepared views (links), each with a sentence,
//! and what the sentence claims, checked by the tests on the view the link opens.

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "view.h"

namespace lab {

//! What a step's sentence claims of the view its link opens, in degrees.
enum class Claim {
  None,
  HeatmapMaxBelow,  //!< the heatmap's largest angle is below `degrees`
  HeatmapMaxAbove,  //!< and above
  MovedBelow,       //!< the last edit moved `scheme`'s normals by at most `degrees` anywhere
  MovedAbove,       //!< by more
};

struct DemoStep {
  std::string link;      //!< "#mesh=…&scheme=…", as the address bar holds it
  std::string sentence;  //!< what to say over it
  Claim claim = Claim::None;
  ddg::Scheme scheme = ddg::Scheme::AngleWeighted;
  double degrees = 0.0;
};

struct Demonstration {
  std::string id, title;
  std::vector<DemoStep> steps;
};

//! The built-in demonstrations: tessellation dependence on a cylinder, the area gradient under a
//! drag, sphere-inscribed exactness, the cube's corners.
std::span<const Demonstration> demonstrations();
const Demonstration* findDemonstration(std::string_view id);

//! Whether the view a step's link opened (its heatmap updated) bears out the step's claim.
bool claimHolds(const DemoStep& step, const Editor& editor, const View& view);

//! An instructor's own sequence from text, a step a line: a link ("#mesh=…"), then its sentence after
//! a space; blank lines skipped. None where a line has no link (`why` says which line).
std::optional<Demonstration> demonstrationFromText(std::string_view text, std::string* why = nullptr);

}  // namespace lab
