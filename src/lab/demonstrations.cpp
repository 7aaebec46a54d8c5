#include "demonstrations.h"

#include "text.h"

namespace lab {

namespace {

using ddg::Scheme;

std::string_view trimmed(std::string_view s) {
  const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
  while (!s.empty() && space(s.front())) s.remove_prefix(1);
  while (!s.empty() && space(s.back())) s.remove_suffix(1);
  return s;
}

std::vector<Demonstration> builtIn() {
  const std::string cylinder = "#mesh=cylinder:16:regular:1", flipped = cylinder + "+pflips:1:10";
  return {
      {"tessellation",
       "Tessellation dependence on a cylinder",
       {{cylinder + "&scheme=equally-weighted",
         "A cylinder cut into a regular grid of triangles, with equal weighting."},
        {flipped + "&scheme=equally-weighted",
         "Ten of its flat quads cut along the other diagonal: the same surface, the same vertices, and equal "
         "weighting's normals moved by more than a degree.",
         Claim::MovedAbove, Scheme::EquallyWeighted, 1.0},
        {flipped + "&scheme=angle-weighted",
         "Angle weighting did not move (below 10⁻⁹ degrees): a flat quad's tip angles at a vertex sum the same "
         "for either diagonal.",
         Claim::MovedBelow, Scheme::AngleWeighted, 1e-9}}},
      {"area-gradient",
       "The area gradient under a drag",
       {{"#mesh=scene:one-ring&scheme=mean-curvature",
         "A one-ring: the area gradient at the centre is the sum of each face's ½ u⊥, the cotan formula."},
        {"#mesh=scene:one-ring+move:1:0.1:0:0.45&scheme=mean-curvature",
         "The centre lifted and moved aside: press D and drag it; the cotan gradient and the finite differences "
         "agree wherever it goes."}}},
      {"sphere-inscribed",
       "Sphere-inscribed normals are exact on a sphere",
       {{"#mesh=icosphere:3:random-flips:1&scheme=sphere-inscribed&heat=1&ha=sphere-inscribed&hb=exact",
         "An icosphere with random edge flips: its vertices lie on the sphere, and the sphere-inscribed normal is "
         "exact at every one (the heatmap against the exact normal is below 10⁻⁶ degrees).",
         Claim::HeatmapMaxBelow, Scheme::SphereInscribed, 1e-6},
        {"#mesh=icosphere:3:random-flips:1&scheme=equally-weighted&heat=1&ha=equally-weighted&hb=exact",
         "Equal weighting on the same mesh is off by more than a tenth of a degree.", Claim::HeatmapMaxAbove,
         Scheme::EquallyWeighted, 0.1}}},
      {"cube-corners",
       "The cube's corners",
       {{"#mesh=cube:3:random-flips:7&scheme=equally-weighted&heat=1&ha=equally-weighted&hb=angle-weighted",
         "A cube whose faces are cut at random: at its corners equal weighting counts the triangles, angle "
         "weighting their angles, and the two part by more than ten degrees.",
         Claim::HeatmapMaxAbove, Scheme::EquallyWeighted, 10.0},
        {"#mesh=cube:3:random-flips:7&scheme=angle-weighted&heat=1&ha=angle-weighted&hb=exact",
         "Angle weighting against the exact normal at the vertices inside the faces (the edges and corners have "
         "none): exact there, below 10⁻⁹ degrees, however the flat faces are cut.",
         Claim::HeatmapMaxBelow, Scheme::AngleWeighted, 1e-9}}},
  };
}

}  // namespace

std::span<const Demonstration> demonstrations() {
  static const std::vector<Demonstration> all = builtIn();
  return all;
}

const Demonstration* findDemonstration(std::string_view id) {
  for (const Demonstration& d : demonstrations())
    if (d.id == id) return &d;
  return nullptr;
}

bool claimHolds(const DemoStep& step, const Editor& editor, const View& view) {
  const double moved = editor.moved.max[std::size_t(step.scheme)], heat = view.heat.stats.max;
  switch (step.claim) {
    case Claim::None:
      return true;
    case Claim::HeatmapMaxBelow:
      return view.heat.stats.count > 0 && heat < step.degrees;
    case Claim::HeatmapMaxAbove:
      return heat > step.degrees;
    case Claim::MovedBelow:
      return !editor.moved.text.empty() && moved <= step.degrees;
    case Claim::MovedAbove:
      return moved > step.degrees;
  }
  return false;
}

std::optional<Demonstration> demonstrationFromText(std::string_view text, std::string* why) {
  Demonstration d{"own", "Your own sequence", {}};
  int line = 0;
  for (const std::string& row : split(text, '\n')) {
    ++line;
    const std::string_view r = trimmed(row);
    if (r.empty()) continue;
    const std::size_t space = r.find(' ');
    const std::string_view link = r.substr(0, space);
    if (link.rfind("#mesh=", 0) != 0) {
      if (why) *why = "line " + std::to_string(line) + " does not start with a link (#mesh=…)";
      return std::nullopt;
    }
    d.steps.push_back(
        {std::string(link), space == std::string_view::npos ? "" : std::string(trimmed(r.substr(space)))});
  }
  if (d.steps.empty()) {
    if (why) *why = "no links: paste one a line, each followed by its sentence";
    return std::nullopt;
  }
  return d;
}

}  // namespace lab
