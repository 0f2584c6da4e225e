#include "pattern/svg_color.h"

#include <gtest/gtest.h>

namespace cf::pattern {
namespace {

Rgb rgb_of(const char* text) {
  auto p = parse_paint(text);
  EXPECT_TRUE(p && p->kind == Paint::Kind::Color) << text;
  return p ? p->rgb : Rgb{-1, -1, -1};
}

TEST(SvgColor, HexForms) {
  EXPECT_EQ(hex_text(rgb_of("#FF0000")), "#ff0000");
  EXPECT_EQ(hex_text(rgb_of("#f00")), "#ff0000");
  EXPECT_EQ(hex_text(rgb_of("#0000ff")), "#0000ff");
  EXPECT_EQ(hex_text(rgb_of("#1a2B3c")), "#1a2b3c");
  EXPECT_EQ(hex_text(rgb_of("#abc")), "#aabbcc");
  EXPECT_EQ(hex_text(rgb_of("  #000  ")), "#000000");
  auto a = parse_paint("#ff000080");
  ASSERT_TRUE(a);
  EXPECT_NEAR(a->alpha, 128 / 255.0, 1e-12);
  auto b = parse_paint("#f008");
  ASSERT_TRUE(b);
  EXPECT_NEAR(b->alpha, 0x88 / 255.0, 1e-12);
  EXPECT_FALSE(parse_paint("#12345"));
  EXPECT_FALSE(parse_paint("#gg0000"));
}

TEST(SvgColor, FourDigitHexIsRgba) {
  auto p = parse_paint("#f00f");
  ASSERT_TRUE(p);
  EXPECT_EQ(hex_text(p->rgb), "#ff0000");
  EXPECT_DOUBLE_EQ(p->alpha, 1);
}

TEST(SvgColor, RgbFunctions) {
  EXPECT_EQ(hex_text(rgb_of("rgb(255, 0, 0)")), "#ff0000");
  EXPECT_EQ(hex_text(rgb_of("rgb(0,0,255)")), "#0000ff");
  EXPECT_EQ(hex_text(rgb_of("RGB(100%, 0%, 100%)")), "#ff00ff");
  EXPECT_EQ(hex_text(rgb_of("rgb(300, -5, 0)")), "#ff0000");  // clamped
  EXPECT_EQ(hex_text(rgb_of("rgb(0 255 0)")), "#00ff00");
  auto a = parse_paint("rgba(0, 0, 255, 0.25)");
  ASSERT_TRUE(a);
  EXPECT_DOUBLE_EQ(a->alpha, 0.25);
  auto b = parse_paint("rgb(0 0 255 / 50%)");
  ASSERT_TRUE(b);
  EXPECT_DOUBLE_EQ(b->alpha, 0.5);
  EXPECT_FALSE(parse_paint("rgb(1, 2)"));
  EXPECT_FALSE(parse_paint("rgb(a, b, c)"));
}

// CSS Color 3/4 hsl(): web tools write it (Rabbit Ear's tests spell blue
// "hsla(240, 100%, 50%, 1)").
TEST(SvgColor, HslFunctions) {
  EXPECT_EQ(hex_text(rgb_of("hsl(0, 100%, 50%)")), "#ff0000");
  EXPECT_EQ(hex_text(rgb_of("hsla(240, 100%, 50%, 1)")), "#0000ff");
  EXPECT_EQ(hex_text(rgb_of("hsl(120deg 100% 50%)")), "#00ff00");
  EXPECT_EQ(hex_text(rgb_of("hsl(-60, 100%, 50%)")), "#ff00ff");  // hue wraps
  EXPECT_EQ(hex_text(rgb_of("hsl(0.5turn, 100%, 50%)")), "#00ffff");
  EXPECT_EQ(hex_text(rgb_of("hsl(60, 100%, 50%)")), "#ffff00");
  EXPECT_EQ(hex_text(rgb_of("hsl(0, 0%, 50%)")), "#808080");
  EXPECT_EQ(hex_text(rgb_of("hsl(0, 0%, 0%)")), "#000000");
  EXPECT_EQ(hex_text(rgb_of("hsl(210, 50%, 40%)")), "#336699");
  auto a = parse_paint("hsl(240 100% 50% / 25%)");
  ASSERT_TRUE(a);
  EXPECT_DOUBLE_EQ(a->alpha, 0.25);
  EXPECT_EQ(palette_kind(parse_paint("hsla(240, 100%, 50%, 1)")->rgb), LineKind::Valley);
  EXPECT_FALSE(parse_paint("hsl(1, 2)"));
  EXPECT_FALSE(parse_paint("hsl(red, 2%, 3%)"));
}

TEST(SvgColor, Names) {
  EXPECT_EQ(hex_text(rgb_of("red")), "#ff0000");
  EXPECT_EQ(hex_text(rgb_of("Blue")), "#0000ff");
  EXPECT_EQ(hex_text(rgb_of("BLACK")), "#000000");
  EXPECT_EQ(hex_text(rgb_of("lime")), "#00ff00");
  EXPECT_EQ(hex_text(rgb_of("green")), "#008000");  // CSS green is dark
  EXPECT_EQ(hex_text(rgb_of("yellow")), "#ffff00");
  EXPECT_EQ(hex_text(rgb_of("magenta")), "#ff00ff");
  EXPECT_EQ(hex_text(rgb_of("fuchsia")), "#ff00ff");
  EXPECT_EQ(hex_text(rgb_of("rebeccapurple")), "#663399");
  EXPECT_EQ(hex_text(rgb_of("aliceblue")), "#f0f8ff");
  EXPECT_EQ(hex_text(rgb_of("yellowgreen")), "#9acd32");
  EXPECT_EQ(hex_text(rgb_of("lightgoldenrodyellow")), "#fafad2");
  EXPECT_FALSE(parse_paint("reddish"));
  EXPECT_FALSE(parse_paint(""));
}

TEST(SvgColor, SpecialPaints) {
  EXPECT_EQ(parse_paint("none")->kind, Paint::Kind::None);
  EXPECT_EQ(parse_paint("None")->kind, Paint::Kind::None);
  EXPECT_EQ(parse_paint("transparent")->kind, Paint::Kind::None);
  EXPECT_EQ(parse_paint("currentColor")->kind, Paint::Kind::CurrentColor);
  EXPECT_EQ(parse_paint("url(#grad1)")->kind, Paint::Kind::Unsupported);
  EXPECT_EQ(parse_paint("red !important")->kind, Paint::Kind::Color);
}

TEST(SvgColor, PaletteByNearestPureColour) {
  EXPECT_EQ(palette_kind(rgb_of("#000")), LineKind::Boundary);
  EXPECT_EQ(palette_kind(rgb_of("#f00")), LineKind::Mountain);
  EXPECT_EQ(palette_kind(rgb_of("#00f")), LineKind::Valley);
  EXPECT_EQ(palette_kind(rgb_of("#0f0")), LineKind::Cut);
  EXPECT_EQ(palette_kind(rgb_of("#ff0")), LineKind::Facet);
  EXPECT_EQ(palette_kind(rgb_of("#f0f")), LineKind::Unassigned);
  // Near colours as editors write them: each channel to its nearest extreme.
  EXPECT_EQ(palette_kind(rgb_of("#ed1c24")), LineKind::Mountain);  // Illustrator red
  EXPECT_EQ(palette_kind(rgb_of("#2e3192")), LineKind::Valley);    // Illustrator blue
  EXPECT_EQ(palette_kind(rgb_of("#1010e0")), LineKind::Valley);
  EXPECT_EQ(palette_kind(rgb_of("#00c000")), LineKind::Cut);
  EXPECT_EQ(palette_kind(rgb_of("green")), LineKind::Cut);  // CSS green is #008000
  EXPECT_EQ(palette_kind(rgb_of("#231f20")), LineKind::Boundary);
  EXPECT_EQ(palette_kind(rgb_of("#7f7f7f")), LineKind::Boundary);
  // Off the palette: white and cyan and what rounds to them.
  EXPECT_EQ(palette_kind(rgb_of("#fff")), std::nullopt);
  EXPECT_EQ(palette_kind(rgb_of("#0ff")), std::nullopt);
  EXPECT_EQ(palette_kind(rgb_of("#808080")), std::nullopt);
  EXPECT_EQ(palette_kind(rgb_of("skyblue")), std::nullopt);
}

TEST(SvgColor, ClearlyPureColours) {
  EXPECT_TRUE(is_clearly_pure(rgb_of("#ed1c24")));
  EXPECT_TRUE(is_clearly_pure(rgb_of("#231f20")));
  EXPECT_TRUE(is_clearly_pure(rgb_of("#00f")));
  EXPECT_FALSE(is_clearly_pure(rgb_of("#2e3192")));  // 0x92 is 57%
  EXPECT_FALSE(is_clearly_pure(rgb_of("green")));    // 0x80 is 50%
  EXPECT_FALSE(is_clearly_pure(rgb_of("#7f7f7f")));
}

TEST(SvgColor, SnappingPicksTheNearestPaletteColour) {
  EXPECT_EQ(nearest_palette_kind(rgb_of("#2e3192")), LineKind::Valley);
  EXPECT_EQ(nearest_palette_kind(rgb_of("green")), LineKind::Cut);
  EXPECT_EQ(nearest_palette_kind(rgb_of("#404040")), LineKind::Boundary);
  EXPECT_EQ(nearest_palette_kind(rgb_of("orange")), LineKind::Facet);
  EXPECT_EQ(nearest_palette_kind(rgb_of("purple")), LineKind::Unassigned);
  // Every palette colour snaps to itself.
  for (const char* c : {"#000", "#f00", "#00f", "#0f0", "#ff0", "#f0f"})
    EXPECT_EQ(nearest_palette_kind(rgb_of(c)), palette_kind(rgb_of(c)));
}

}  // namespace
}  // namespace cf::pattern
