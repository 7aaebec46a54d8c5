// The panel's sentences in the panel's font: every character within the glyph ranges it is
// rasterised with, and a glyph in DejaVu Sans Mono for each (so none is drawn as ImGui's '?').

#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "exercises.h"
#include "glyphs.h"
#include "prose.h"

#define STB_TRUETYPE_IMPLEMENTATION
#include "imstb_truetype.h"

#include <gtest/gtest.h>

namespace {

// Every sentence of src/web/prose.h and of the exercise scenes.
std::vector<std::string> panelSentences() {
  std::vector<std::string> out;
  for (const auto* list : {&prose::kSchemeNotes, &prose::kGoodAt, &prose::kBrokenBy})
    for (const char* s : *list) out.emplace_back(s);
  for (const char* s : prose::kVolumeIdentity) out.emplace_back(s);
  for (const char* s : {prose::kRanking, prose::kDragTool, prose::kTessellationLab, prose::kConvergence,
                        prose::kSameShape, prose::kRegionNote})
    out.emplace_back(s);
  for (const lab::Scene& scene : lab::kScenes) out.emplace_back(scene.title), out.emplace_back(scene.text);
  return out;
}

TEST(PanelText, EveryCharacterIsInTheFontsRanges) {
  EXPECT_EQ(lab::firstOutsideGlyphRanges("½ Σ (cot α + cot β)(p − p_j), θ, ∇A, u⊥, |e|², a · b, a × b"), std::nullopt);
  EXPECT_EQ(lab::firstOutsideGlyphRanges("a ∫ b"), std::nullopt);
  EXPECT_EQ(lab::firstOutsideGlyphRanges("emoji 😀"), U'😀');
  EXPECT_EQ(lab::firstOutsideGlyphRanges("bad \xC3"), U'\uFFFD');  // cut short
  EXPECT_EQ(lab::firstOutsideGlyphRanges("\x80"), U'\uFFFD');
  EXPECT_EQ(lab::codePoints("a½Σ"), (std::vector<char32_t>{U'a', U'½', U'Σ'}));
  for (const std::string& s : panelSentences()) EXPECT_EQ(lab::firstOutsideGlyphRanges(s), std::nullopt) << s;
}

TEST(PanelText, TheFontHasAGlyphForEveryCharacterOfThePanel) {
  std::ifstream file(NL_PANEL_FONT, std::ios::binary);
  ASSERT_TRUE(file) << NL_PANEL_FONT;
  const std::vector<unsigned char> ttf((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  stbtt_fontinfo font;
  ASSERT_TRUE(stbtt_InitFont(&font, ttf.data(), stbtt_GetFontOffsetForIndex(ttf.data(), 0)));
  EXPECT_EQ(stbtt_FindGlyphIndex(&font, 0x1F600), 0);  // it can fail: no emoji
  int symbols = 0;
  for (const std::string& s : panelSentences())
    for (const char32_t c : lab::codePoints(s)) {
      if (c < 0x80) continue;  // ASCII
      EXPECT_NE(stbtt_FindGlyphIndex(&font, int(c)), 0) << "U+" << std::hex << unsigned(c) << " in: " << s;
      ++symbols;
    }
  EXPECT_GT(symbols, 20);  // the formulas are written with their symbols
}

}  // namespace
