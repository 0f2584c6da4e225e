#include "pattern/svg_color.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

#include "pattern/svg_number.h"
#include "util/text.h"

namespace cf::pattern {
namespace {

struct NamedColor {
  const char* name;
  unsigned rgb;
};

// CSS Color Module Level 4 named colours (sorted for binary search).
// clang-format off
constexpr NamedColor kNames[] = {
    {"aliceblue", 0xf0f8ff}, {"antiquewhite", 0xfaebd7}, {"aqua", 0x00ffff},
    {"aquamarine", 0x7fffd4}, {"azure", 0xf0ffff}, {"beige", 0xf5f5dc},
    {"bisque", 0xffe4c4}, {"black", 0x000000}, {"blanchedalmond", 0xffebcd},
    {"blue", 0x0000ff}, {"blueviolet", 0x8a2be2}, {"brown", 0xa52a2a},
    {"burlywood", 0xdeb887}, {"cadetblue", 0x5f9ea0}, {"chartreuse", 0x7fff00},
    {"chocolate", 0xd2691e}, {"coral", 0xff7f50}, {"cornflowerblue", 0x6495ed},
    {"cornsilk", 0xfff8dc}, {"crimson", 0xdc143c}, {"cyan", 0x00ffff},
    {"darkblue", 0x00008b}, {"darkcyan", 0x008b8b}, {"darkgoldenrod", 0xb8860b},
    {"darkgray", 0xa9a9a9}, {"darkgreen", 0x006400}, {"darkgrey", 0xa9a9a9},
    {"darkkhaki", 0xbdb76b}, {"darkmagenta", 0x8b008b}, {"darkolivegreen", 0x556b2f},
    {"darkorange", 0xff8c00}, {"darkorchid", 0x9932cc}, {"darkred", 0x8b0000},
    {"darksalmon", 0xe9967a}, {"darkseagreen", 0x8fbc8f}, {"darkslateblue", 0x483d8b},
    {"darkslategray", 0x2f4f4f}, {"darkslategrey", 0x2f4f4f}, {"darkturquoise", 0x00ced1},
    {"darkviolet", 0x9400d3}, {"deeppink", 0xff1493}, {"deepskyblue", 0x00bfff},
    {"dimgray", 0x696969}, {"dimgrey", 0x696969}, {"dodgerblue", 0x1e90ff},
    {"firebrick", 0xb22222}, {"floralwhite", 0xfffaf0}, {"forestgreen", 0x228b22},
    {"fuchsia", 0xff00ff}, {"gainsboro", 0xdcdcdc}, {"ghostwhite", 0xf8f8ff},
    {"gold", 0xffd700}, {"goldenrod", 0xdaa520}, {"gray", 0x808080},
    {"green", 0x008000}, {"greenyellow", 0xadff2f}, {"grey", 0x808080},
    {"honeydew", 0xf0fff0}, {"hotpink", 0xff69b4}, {"indianred", 0xcd5c5c},
    {"indigo", 0x4b0082}, {"ivory", 0xfffff0}, {"khaki", 0xf0e68c},
    {"lavender", 0xe6e6fa}, {"lavenderblush", 0xfff0f5}, {"lawngreen", 0x7cfc00},
    {"lemonchiffon", 0xfffacd}, {"lightblue", 0xadd8e6}, {"lightcoral", 0xf08080},
    {"lightcyan", 0xe0ffff}, {"lightgoldenrodyellow", 0xfafad2}, {"lightgray", 0xd3d3d3},
    {"lightgreen", 0x90ee90}, {"lightgrey", 0xd3d3d3}, {"lightpink", 0xffb6c1},
    {"lightsalmon", 0xffa07a}, {"lightseagreen", 0x20b2aa}, {"lightskyblue", 0x87cefa},
    {"lightslategray", 0x778899}, {"lightslategrey", 0x778899}, {"lightsteelblue", 0xb0c4de},
    {"lightyellow", 0xffffe0}, {"lime", 0x00ff00}, {"limegreen", 0x32cd32},
    {"linen", 0xfaf0e6}, {"magenta", 0xff00ff}, {"maroon", 0x800000},
    {"mediumaquamarine", 0x66cdaa}, {"mediumblue", 0x0000cd}, {"mediumorchid", 0xba55d3},
    {"mediumpurple", 0x9370db}, {"mediumseagreen", 0x3cb371}, {"mediumslateblue", 0x7b68ee},
    {"mediumspringgreen", 0x00fa9a}, {"mediumturquoise", 0x48d1cc}, {"mediumvioletred", 0xc71585},
    {"midnightblue", 0x191970}, {"mintcream", 0xf5fffa}, {"mistyrose", 0xffe4e1},
    {"moccasin", 0xffe4b5}, {"navajowhite", 0xffdead}, {"navy", 0x000080},
    {"oldlace", 0xfdf5e6}, {"olive", 0x808000}, {"olivedrab", 0x6b8e23},
    {"orange", 0xffa500}, {"orangered", 0xff4500}, {"orchid", 0xda70d6},
    {"palegoldenrod", 0xeee8aa}, {"palegreen", 0x98fb98}, {"paleturquoise", 0xafeeee},
    {"palevioletred", 0xdb7093}, {"papayawhip", 0xffefd5}, {"peachpuff", 0xffdab9},
    {"peru", 0xcd853f}, {"pink", 0xffc0cb}, {"plum", 0xdda0dd},
    {"powderblue", 0xb0e0e6}, {"purple", 0x800080}, {"rebeccapurple", 0x663399},
    {"red", 0xff0000}, {"rosybrown", 0xbc8f8f}, {"royalblue", 0x4169e1},
    {"saddlebrown", 0x8b4513}, {"salmon", 0xfa8072}, {"sandybrown", 0xf4a460},
    {"seagreen", 0x2e8b57}, {"seashell", 0xfff5ee}, {"sienna", 0xa0522d},
    {"silver", 0xc0c0c0}, {"skyblue", 0x87ceeb}, {"slateblue", 0x6a5acd},
    {"slategray", 0x708090}, {"slategrey", 0x708090}, {"snow", 0xfffafa},
    {"springgreen", 0x00ff7f}, {"steelblue", 0x4682b4}, {"tan", 0xd2b48c},
    {"teal", 0x008080}, {"thistle", 0xd8bfd8}, {"tomato", 0xff6347},
    {"turquoise", 0x40e0d0}, {"violet", 0xee82ee}, {"wheat", 0xf5deb3},
    {"white", 0xffffff}, {"whitesmoke", 0xf5f5f5}, {"yellow", 0xffff00},
    {"yellowgreen", 0x9acd32},
};
// clang-format on

Rgb from_hex24(unsigned v) { return {((v >> 16) & 0xff) / 255.0, ((v >> 8) & 0xff) / 255.0, (v & 0xff) / 255.0}; }

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

std::optional<Paint> parse_hex(const std::string& s) {  // s lower case, after '#'
  std::vector<int> d;
  for (char c : s) {
    int v = hex_digit(c);
    if (v < 0) return std::nullopt;
    d.push_back(v);
  }
  Paint p;
  p.kind = Paint::Kind::Color;
  if (d.size() == 3 || d.size() == 4) {
    p.rgb = {d[0] * 17 / 255.0, d[1] * 17 / 255.0, d[2] * 17 / 255.0};
    if (d.size() == 4) p.alpha = d[3] * 17 / 255.0;
  } else if (d.size() == 6 || d.size() == 8) {
    p.rgb = {(d[0] * 16 + d[1]) / 255.0, (d[2] * 16 + d[3]) / 255.0, (d[4] * 16 + d[5]) / 255.0};
    if (d.size() == 8) p.alpha = (d[6] * 16 + d[7]) / 255.0;
  } else {
    return std::nullopt;
  }
  return p;
}

// Spaces, commas and the slash before alpha between a colour function's arguments.
void skip_separators(const std::string& args, size_t& p) {
  while (p < args.size() &&
         (std::isspace(static_cast<unsigned char>(args[p])) || args[p] == ',' || args[p] == '/'))
    ++p;
}

// The rest of a colour function's arguments from args[p]: each a number and
// whether it was a percentage. nullopt when one is not a number.
std::optional<std::vector<std::pair<double, bool>>> percent_arguments(const std::string& args, size_t p) {
  std::vector<std::pair<double, bool>> v;
  skip_separators(args, p);
  while (p < args.size()) {
    double x;
    if (!read_svg_number(args, p, x)) return std::nullopt;
    const bool pct = p < args.size() && args[p] == '%';
    if (pct) ++p;
    v.emplace_back(x, pct);
    skip_separators(args, p);
  }
  return v;
}

// rgb(255, 0, 0), rgb(100%,0%,0%), rgba(255,0,0,0.5), rgb(255 0 0 / 50%).
std::optional<Paint> parse_rgb_function(const std::string& args) {
  const auto arguments = percent_arguments(args, 0);
  if (!arguments) return std::nullopt;
  const std::vector<std::pair<double, bool>>& v = *arguments;  // value, was a percentage
  if (v.size() != 3 && v.size() != 4) return std::nullopt;
  auto channel = [](std::pair<double, bool> c) {
    return std::clamp(c.second ? c.first / 100.0 : c.first / 255.0, 0.0, 1.0);
  };
  Paint paint;
  paint.kind = Paint::Kind::Color;
  paint.rgb = {channel(v[0]), channel(v[1]), channel(v[2])};
  if (v.size() == 4) paint.alpha = std::clamp(v[3].second ? v[3].first / 100 : v[3].first, 0.0, 1.0);
  return paint;
}

// hsl(240, 100%, 50%), hsla(240, 100%, 50%, 0.5), hsl(240deg 100% 50% / 50%):
// the hue in degrees (or with deg, rad, grad, turn), saturation and
// lightness in percent (CSS Color 3 and 4), and an optional alpha.
std::optional<Paint> parse_hsl_function(const std::string& args) {
  size_t p = 0;
  skip_separators(args, p);
  double hue;
  if (!read_svg_number(args, p, hue)) return std::nullopt;
  const size_t unit_begin = p;
  while (p < args.size() && std::isalpha(static_cast<unsigned char>(args[p]))) ++p;
  if (p > unit_begin) {
    const std::optional<double> to_deg =
        degrees_per_angle_unit(std::string_view(args).substr(unit_begin, p - unit_begin));
    if (!to_deg) return std::nullopt;
    hue *= *to_deg;
  }
  const auto arguments = percent_arguments(args, p);
  if (!arguments) return std::nullopt;
  const std::vector<std::pair<double, bool>>& v =
      *arguments;  // saturation, lightness, alpha: value, was a percentage
  if (v.size() != 2 && v.size() != 3) return std::nullopt;
  const double h = std::fmod(std::fmod(hue, 360) + 360, 360) / 60;
  const double sat = std::clamp(v[0].first / 100, 0.0, 1.0), light = std::clamp(v[1].first / 100, 0.0, 1.0);
  const double chroma = (1 - std::abs(2 * light - 1)) * sat;
  const double x = chroma * (1 - std::abs(std::fmod(h, 2) - 1)), m = light - chroma / 2;
  const int sector = std::min(static_cast<int>(h), 5);
  const double rgb[6][3] = {{chroma, x, 0}, {x, chroma, 0}, {0, chroma, x},
                            {0, x, chroma}, {x, 0, chroma}, {chroma, 0, x}};
  Paint paint;
  paint.kind = Paint::Kind::Color;
  paint.rgb = {rgb[sector][0] + m, rgb[sector][1] + m, rgb[sector][2] + m};
  if (v.size() == 3) paint.alpha = std::clamp(v[2].second ? v[2].first / 100 : v[2].first, 0.0, 1.0);
  return paint;
}

}  // namespace

std::optional<Paint> parse_paint(std::string_view text) {
  std::string s = lowercase(trim(text));
  // "!important" has no meaning for us beyond the value itself.
  if (auto bang = s.find("!important"); bang != std::string::npos)
    s = std::string(trim(std::string_view(s).substr(0, bang)));
  if (s.empty()) return std::nullopt;
  if (s == "none" || s == "transparent") return Paint{};
  if (s == "currentcolor") return Paint{Paint::Kind::CurrentColor, {}, 1};
  if (s.starts_with("url(")) return Paint{Paint::Kind::Unsupported, {}, 1};
  if (s[0] == '#') return parse_hex(s.substr(1));
  if ((s.starts_with("rgb(") || s.starts_with("rgba(")) && s.back() == ')') {
    size_t open = s.find('(');
    return parse_rgb_function(s.substr(open + 1, s.size() - open - 2));
  }
  if ((s.starts_with("hsl(") || s.starts_with("hsla(")) && s.back() == ')') {
    size_t open = s.find('(');
    return parse_hsl_function(s.substr(open + 1, s.size() - open - 2));
  }
  auto it = std::lower_bound(std::begin(kNames), std::end(kNames), s,
                             [](const NamedColor& n, const std::string& k) { return k.compare(n.name) > 0; });
  if (it != std::end(kNames) && s == it->name) return Paint{Paint::Kind::Color, from_hex24(it->rgb), 1};
  return std::nullopt;
}

std::optional<LineKind> palette_kind(const Rgb& c) {
  auto level = [](double x) { return x < 0.5 ? 0 : 1; };
  const int r = level(c.r), g = level(c.g), b = level(c.b);
  switch (r * 4 + g * 2 + b) {
    case 0:
      return LineKind::Boundary;
    case 4:
      return LineKind::Mountain;
    case 1:
      return LineKind::Valley;
    case 2:
      return LineKind::Cut;
    case 6:
      return LineKind::Facet;
    case 5:
      return LineKind::Unassigned;
    default:
      return std::nullopt;  // white, cyan
  }
}

bool is_clearly_pure(const Rgb& c) {
  auto clear = [](double x) { return x <= 0.25 || x >= 0.75; };
  return clear(c.r) && clear(c.g) && clear(c.b);
}

LineKind nearest_palette_kind(const Rgb& c) {
  static const std::array<std::pair<Rgb, LineKind>, 6> palette{{
      {{0, 0, 0}, LineKind::Boundary},
      {{1, 0, 0}, LineKind::Mountain},
      {{0, 0, 1}, LineKind::Valley},
      {{0, 1, 0}, LineKind::Cut},
      {{1, 1, 0}, LineKind::Facet},
      {{1, 0, 1}, LineKind::Unassigned},
  }};
  LineKind best = LineKind::Boundary;
  double best_d = 1e300;
  for (const auto& [rgb, kind] : palette) {
    const double d = (rgb.r - c.r) * (rgb.r - c.r) + (rgb.g - c.g) * (rgb.g - c.g) + (rgb.b - c.b) * (rgb.b - c.b);
    if (d < best_d) best_d = d, best = kind;  // strict: ties keep palette order
  }
  return best;
}

std::string hex_text(const Rgb& c) {
  auto byte = [](double x) { return static_cast<int>(std::lround(std::clamp(x, 0.0, 1.0) * 255)); };
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", byte(c.r), byte(c.g), byte(c.b));
  return buf;
}

}  // namespace cf::pattern
