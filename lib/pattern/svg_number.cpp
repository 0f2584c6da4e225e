#include "pattern/svg_number.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <numbers>
#include <utility>

namespace cf::pattern {
namespace {
bool digit(std::string_view s, size_t p) { return p < s.size() && std::isdigit(static_cast<unsigned char>(s[p])); }
bool space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f'; }
}  // namespace

bool read_svg_number(std::string_view s, size_t& pos, double& x) {
  size_t p = pos;
  if (p < s.size() && (s[p] == '+' || s[p] == '-')) ++p;
  size_t digits = 0;
  while (digit(s, p)) ++p, ++digits;
  if (p < s.size() && s[p] == '.') {
    ++p;
    while (digit(s, p)) ++p, ++digits;
  }
  if (digits == 0) return false;
  if (p < s.size() && (s[p] == 'e' || s[p] == 'E')) {
    size_t q = p + 1;
    if (q < s.size() && (s[q] == '+' || s[q] == '-')) ++q;
    if (digit(s, q)) {
      while (digit(s, q)) ++q;
      p = q;
    }
  }
  const size_t from = pos + (s[pos] == '+' ? 1 : 0);  // from_chars rejects '+'
  double v = 0;
  auto r = std::from_chars(s.data() + from, s.data() + p, v);
  if (r.ec != std::errc() || r.ptr != s.data() + p || !std::isfinite(v)) return false;
  x = v;
  pos = p;
  return true;
}

bool svg_number(std::string_view s, double& x) {
  size_t b = 0, e = s.size();
  while (b < e && space(s[b])) ++b;
  while (e > b && space(s[e - 1])) --e;
  std::string_view t = s.substr(b, e - b);
  size_t pos = 0;
  return read_svg_number(t, pos, x) && pos == t.size();
}

bool read_svg_number_list(std::string_view s, std::vector<double>& out, size_t& pos) {
  pos = 0;
  while (pos < s.size()) {
    while (pos < s.size() && (std::isspace(static_cast<unsigned char>(s[pos])) || s[pos] == ',')) ++pos;
    if (pos >= s.size()) break;
    double x;
    if (!read_svg_number(s, pos, x)) return false;
    out.push_back(x);
  }
  return true;
}

std::optional<double> px_per_length_unit(std::string_view unit) {
  static const std::pair<std::string_view, double> kUnits[] = {
      {"", 1}, {"px", 1}, {"mm", 96 / 25.4}, {"cm", 96 / 2.54}, {"in", 96}, {"pt", 96.0 / 72}, {"pc", 16}};
  for (const auto& [u, f] : kUnits)
    if (unit == u) return f;
  return std::nullopt;
}

std::optional<double> degrees_per_angle_unit(std::string_view unit) {
  static const std::pair<std::string_view, double> kUnits[] = {
      {"deg", 1}, {"rad", 180 / std::numbers::pi}, {"grad", 0.9}, {"turn", 360}};
  for (const auto& [u, f] : kUnits)
    if (unit == u) return f;
  return std::nullopt;
}

}  // namespace cf::pattern
