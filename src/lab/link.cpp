#include "link.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "text.h"

namespace lab {

std::string heatTargetId(HeatTarget t) {
  return t.scheme ? std::string(ddg::schemeId(*t.scheme)) : std::string("exact");
}

float Range::clamped(double v, float otherwise) const {
  return std::isnan(v) ? otherwise : std::clamp(float(v), lo, hi);
}

namespace {

// ha= and hb=: a scheme id or "exact" (hb only); links from before ids hold indices in kSchemes'
// order (6, one past the last, the exact normal), clamped.
HeatTarget heatTargetFromText(const std::string& text, bool exactAllowed) {
  if (exactAllowed && text == "exact") return HeatTarget::exact();
  if (auto s = ddg::schemeFromId(text)) return {s};
  const long long i = clampedInteger(text, 0, exactAllowed ? ddg::kSchemeCount : ddg::kSchemeCount - 1);
  return i == ddg::kSchemeCount ? HeatTarget::exact() : HeatTarget{ddg::kSchemes[std::size_t(i)]};
}

std::optional<CameraView> cameraFromText(const std::string& text) {
  const auto parts = split(text, ',');
  float c[6];
  if (parts.size() != 6) return std::nullopt;
  for (std::size_t i = 0; i < 6; ++i)
    if (!finiteFloat(parts[i], c[i])) return std::nullopt;
  return CameraView{c[0], c[1], c[2], {c[3], c[4], c[5]}};
}

void readField(const std::string& k, const std::string& v, ParsedLink& out) {
  Link& l = out.link;
  if (k == "mesh") l.mesh = v;
  else if (k == "scheme") {
    if (auto s = ddg::schemeFromId(v)) l.scheme = s;
  } else if (k == "wire")
    l.wireframe = v == "1";
  else if (k == "flat")
    l.flat = v == "1";
  else if (k == "glyphs")
    l.glyphs = v == "0" ? GlyphMode::Off : v == "all" ? GlyphMode::All : GlyphMode::Shown;
  else if (k == "heat")
    l.heatmap = v == "1";
  else if (k == "ha")
    l.heatA = heatTargetFromText(v, false);
  else if (k == "hb")
    l.heatB = heatTargetFromText(v, true);
  else if (k == "cam") {
    l.camera = cameraFromText(v);
    std::erase_if(out.errors, [](const LinkError& e) { return e.field == "cam"; });
    if (!l.camera)
      out.errors.push_back(
          {"cam", v, "is not six finite numbers (yaw, pitch, distance, target x, y, z): the view stays as it was"});
  } else if (k == "ui")
    l.uiScale = kUiScale.clamped(leadingNumber(v), kUiScale.standard);
  else if (k == "glen")
    l.glyphLength = kGlyphLength.clamped(leadingNumber(v), kGlyphLength.standard);
  else if (k == "present")
    l.presentation = v == "1";
  else if (k == "theme")
    l.lightTheme = v == "light";
  else if (k == "split")
    l.split = ddg::schemeFromId(v);  // an unknown scheme: the single view
}

std::string fixed(const char* format, double x) {
  char text[64];
  std::snprintf(text, sizeof text, format, x);
  return text;
}

}  // namespace

ParsedLink parseLink(std::string_view hash) {
  ParsedLink out;
  if (!hash.empty() && hash[0] == '#') hash.remove_prefix(1);
  for (const std::string& kv : split(hash, '&')) {
    const std::size_t eq = kv.find('=');
    if (eq != std::string::npos) readField(kv.substr(0, eq), kv.substr(eq + 1), out);
  }
  return out;
}

std::string formatLink(const Link& l) {
  std::string h = "#";
  auto field = [&](const char* k, const std::string& v) {
    if (h.size() > 1) h += '&';
    h.append(k).append(1, '=').append(v);
  };
  auto flag = [](bool b) { return std::string(b ? "1" : "0"); };
  if (l.mesh) field("mesh", *l.mesh);
  if (l.scheme) field("scheme", std::string(ddg::schemeId(*l.scheme)));
  if (l.wireframe) field("wire", flag(*l.wireframe));
  if (l.flat) field("flat", flag(*l.flat));
  if (l.glyphs) field("glyphs", *l.glyphs == GlyphMode::Off ? "0" : *l.glyphs == GlyphMode::All ? "all" : "1");
  if (l.heatmap) field("heat", flag(*l.heatmap));
  if (l.heatA) field("ha", heatTargetId(*l.heatA));
  if (l.heatB) field("hb", heatTargetId(*l.heatB));
  if (const auto& c = l.camera) {
    char cam[160];
    std::snprintf(cam, sizeof cam, "%.3f,%.3f,%.4g,%.4g,%.4g,%.4g", c->yaw, c->pitch, c->distance, c->target[0],
                  c->target[1], c->target[2]);
    field("cam", cam);
  }
  if (l.uiScale && *l.uiScale != kUiScale.standard) field("ui", fixed("%.2f", *l.uiScale));
  if (l.glyphLength && *l.glyphLength != kGlyphLength.standard) field("glen", fixed("%.2f", *l.glyphLength));
  if (l.presentation.value_or(false)) field("present", "1");
  if (l.lightTheme.value_or(false)) field("theme", "light");
  if (l.split) field("split", std::string(ddg::schemeId(*l.split)));
  return h;
}

std::string describe(const LinkError& e) { return "the link's view '" + e.field + "=" + e.text + "' " + e.message; }

}  // namespace lab
