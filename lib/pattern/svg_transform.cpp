#include "pattern/svg_transform.h"

#include <cctype>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "pattern/svg_number.h"

namespace cf::pattern {
namespace {

bool space_or_comma(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == ','; }

double radians(double deg) { return deg * std::numbers::pi / 180.0; }

Eigen::Affine2d from_matrix(double a, double b, double c, double d, double e, double f) {
  Eigen::Affine2d m = Eigen::Affine2d::Identity();
  m.matrix() << a, c, e, b, d, f, 0, 0, 1;
  return m;
}

}  // namespace

Eigen::Affine2d parse_transform(std::string_view s) {
  Eigen::Affine2d total = Eigen::Affine2d::Identity();
  size_t p = 0;
  auto skip = [&] {
    while (p < s.size() && space_or_comma(s[p])) ++p;
  };
  auto fail = [&](const std::string& what) -> void {
    throw TransformError(what + " in transform \"" + std::string(s) + "\"");
  };
  skip();
  if (s.substr(p) == "none") return total;  // CSS: no transform
  while (p < s.size()) {
    size_t b = p;
    while (p < s.size() && std::isalpha(static_cast<unsigned char>(s[p]))) ++p;
    const std::string name(s.substr(b, p - b));
    while (p < s.size() && std::isspace(static_cast<unsigned char>(s[p]))) ++p;
    if (name.empty() || p >= s.size() || s[p] != '(') fail("expected a transform function");
    ++p;
    std::vector<double> args;
    for (;;) {
      skip();
      if (p < s.size() && s[p] == ')') {
        ++p;
        break;
      }
      double x;
      if (!read_svg_number(s, p, x)) fail("bad number in " + name + "()");
      // SVG 2 and the CSS transform property: lengths and angles may carry
      // units (translate(10px, 5mm), rotate(45deg)); lengths become user
      // units (px), angles degrees.
      const size_t unit_begin = p;
      while (p < s.size() && (std::isalpha(static_cast<unsigned char>(s[p])) || s[p] == '%')) ++p;
      if (p > unit_begin) {
        const std::string_view unit = s.substr(unit_begin, p - unit_begin);
        std::optional<double> factor = px_per_length_unit(unit);
        if (!factor) factor = degrees_per_angle_unit(unit);
        if (!factor) fail("unsupported unit \"" + std::string(unit) + "\" in " + name + "()");
        x *= *factor;
      }
      args.push_back(x);
    }
    const size_t n = args.size();
    auto want = [&](std::initializer_list<size_t> counts) {
      for (size_t c : counts)
        if (n == c) return;
      fail(name + "() with " + std::to_string(n) + " arguments");
    };
    Eigen::Affine2d m = Eigen::Affine2d::Identity();
    if (name == "matrix") {
      want({6});
      m = from_matrix(args[0], args[1], args[2], args[3], args[4], args[5]);
    } else if (name == "translate") {
      want({1, 2});
      m = from_matrix(1, 0, 0, 1, args[0], n > 1 ? args[1] : 0);
    } else if (name == "scale") {
      want({1, 2});
      m = from_matrix(args[0], 0, 0, n > 1 ? args[1] : args[0], 0, 0);
    } else if (name == "rotate") {
      want({1, 3});
      const double c = std::cos(radians(args[0])), si = std::sin(radians(args[0]));
      m = from_matrix(c, si, -si, c, 0, 0);
      if (n == 3)  // rotate(a, cx, cy) = translate(cx, cy) rotate(a) translate(-cx, -cy)
        m = from_matrix(1, 0, 0, 1, args[1], args[2]) * m * from_matrix(1, 0, 0, 1, -args[1], -args[2]);
    } else if (name == "translateX" || name == "translateY") {  // CSS
      want({1});
      m = from_matrix(1, 0, 0, 1, name == "translateX" ? args[0] : 0, name == "translateY" ? args[0] : 0);
    } else if (name == "scaleX" || name == "scaleY") {  // CSS
      want({1});
      m = from_matrix(name == "scaleX" ? args[0] : 1, 0, 0, name == "scaleY" ? args[0] : 1, 0, 0);
    } else if (name == "skew") {  // CSS
      want({1, 2});
      m = from_matrix(1, n > 1 ? std::tan(radians(args[1])) : 0, std::tan(radians(args[0])), 1, 0, 0);
    } else if (name == "skewX") {
      want({1});
      m = from_matrix(1, 0, std::tan(radians(args[0])), 1, 0, 0);
    } else if (name == "skewY") {
      want({1});
      m = from_matrix(1, std::tan(radians(args[0])), 0, 1, 0, 0);
    } else {
      fail("unknown transform function " + name + "()");
    }
    total = total * m;
    skip();
  }
  if (!total.matrix().allFinite()) fail("non-finite result");
  return total;
}

}  // namespace cf::pattern
