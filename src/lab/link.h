#pragma once
//! The link of a view (the page's URL hash): which mesh, scheme, toggles, heatmap pair, camera and
//! sizes; read with located errors, written back whole.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "normals.h"

namespace lab {

//! What the heatmap compares: a scheme's normals, or the exact normal of a procedural shape.
struct HeatTarget {
  std::optional<ddg::Scheme> scheme;  //!< none: the exact normal
  static HeatTarget exact() { return {}; }
  bool isExact() const { return !scheme; }
  bool operator==(const HeatTarget&) const = default;
};
//! "exact" or the scheme's CLI id.
std::string heatTargetId(HeatTarget t);

enum class GlyphMode { Off, Shown, All };

//! An orbit camera's view as links hold it.
struct CameraView {
  float yaw = 0, pitch = 0, distance = 0;
  float target[3] = {0, 0, 0};
  bool operator==(const CameraView&) const = default;
};

//! A slider's range and the value links omit.
struct Range {
  float lo, hi, standard;
  float clamped(double v, float otherwise) const;  //!< v held to [lo, hi]; NaN gives `otherwise`
};
inline constexpr Range kGlyphLength{0.1f, 10.0f, 0.8f};  //!< in mean edge lengths
inline constexpr Range kUiScale{0.75f, 3.0f, 1.0f};

//! Every field a link can hold; a field it does not hold stays as the view has it.
struct Link {
  std::optional<std::string> mesh;  //!< a mesh id's text (mesh_id.h), as the link spells it
  std::optional<ddg::Scheme> scheme;
  std::optional<bool> wireframe, flat, heatmap;
  std::optional<GlyphMode> glyphs;
  std::optional<HeatTarget> heatA, heatB;
  std::optional<CameraView> camera;
  std::optional<float> uiScale, glyphLength;
  std::optional<bool> presentation, lightTheme;  //!< the viewer's choices: where a link is silent, kept
  std::optional<ddg::Scheme> split;              //!< the right half's scheme; none, the single view
  bool operator==(const Link&) const = default;
};

//! A part of a link that does not apply: the field (`cam`), its text, and why.
struct LinkError {
  std::string field, text, message;
};
struct ParsedLink {
  Link link;
  std::vector<LinkError> errors;
};
//! Reads "#mesh=…&scheme=…" (the '#' optional). Lenient where links always were (an unknown scheme
//! is passed over, a size held to its range); a camera that is not six finite numbers is an error.
//! A field given twice: the last.
ParsedLink parseLink(std::string_view hash);

//! The link of a view, every field of it written (the glyph length, the UI scale, presentation mode,
//! the theme and the split only where they are not the standard), the heatmap pair by scheme id.
std::string formatLink(const Link& link);

//! The words the panel shows for a link's error.
std::string describe(const LinkError& error);

}  // namespace lab
