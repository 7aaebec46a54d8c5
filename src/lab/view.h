#pragma once
//! What the view shows besides the mesh: the scheme, the toggles, the heatmap, the camera and the
//! sizes. A link holds it all; opening one applies it to the editor and the view.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "camera.h"
#include "edits.h"
#include "heatmap.h"
#include "link.h"

namespace lab {

struct View {
  ddg::Scheme scheme = ddg::Scheme::AngleWeighted;
  bool wireframe = true, flat = false, glyphs = false, allGlyphs = false, heatmap = false;
  float glyphLength = kGlyphLength.standard;  //!< × mean edge length
  int glyphStride = 1;
  float uiScale = kUiScale.standard;
  bool presentation = false;         //!< for a lecture: text twice its size, a narrow panel of the essentials
  bool lightTheme = false;           //!< the panel light (dark text) or dark (light text)
  std::optional<ddg::Scheme> split;  //!< side by side: the right half's scheme (the left's is `scheme`)
  Heatmap heat;
  OrbitCamera camera;

  //! After a change of the document: the heatmap's pair made valid and its range refitted, the
  //! camera reset where the change says so.
  void follow(const Change& change, const Document& doc);
  //! The scheme a side shades with: 0, the single view or the split's left half; 1, its right half.
  ddg::Scheme schemeOf(int side) const { return side == 1 && split ? *split : scheme; }
  GlyphMode glyphMode() const { return !glyphs ? GlyphMode::Off : allGlyphs ? GlyphMode::All : GlyphMode::Shown; }
  //! Whether the wireframe is drawn: where it is on and the edges are kMinEdgePixels apart on a view
  //! `height` pixels tall at `pixelRatio` (closer, they would hide the surface as a black silhouette).
  bool wireframeShown(double meanEdge, float height, float pixelRatio) const;
};

//! A log axis's ticks from lo to hi (0 < lo < hi): the powers of ten between them, with 2 and 5
//! times them where fewer than three powers fall inside.
std::vector<double> logTicks(double lo, double hi);

//! How far apart the mesh's edges are on the screen: its mean edge length at the camera's distance
//! to its target, through the 45° field of view onto a view `height` pixels tall.
float edgePixels(double meanEdge, const OrbitCamera& camera, float height);
inline constexpr float kMinEdgePixels = 4.0f;  //!< CSS pixels

//! What opening a link did beyond the document.
struct LinkOutcome {
  Change change;                            //!< what the link's mesh changed (the view already follows it)
  bool attributes = false, glyphs = false;  //!< the vertices' colours, the glyphs: to draw anew
  //! A shipped mesh to fetch (meshes/NAME), then the edits ("+…") to replay on it.
  std::optional<std::pair<std::string, std::string>> fetch;
};

//! Opens a link: its mesh first (a file opened from disk is waited for, a shipped one is to be
//! fetched, a shape or scene shown with its edits), then the rest; a view that is not six finite
//! numbers leaves the camera as it was and says why. With no mesh shown, the default one.
LinkOutcome openLink(std::string_view hash, Editor& editor, View& view);

//! The link of what is shown (a file waited for keeps the link's own words).
Link linkOf(const Editor& editor, const View& view);

//! The mesh a page opens on where its link names none.
inline constexpr std::string_view kDefaultMesh = "icosphere:3:regular:1";

}  // namespace lab
