#pragma once
// SVG's number grammar ("-1.5e-3", ".5", "1." but not "nan" or "inf"), shared
// by path data, transforms, lengths and colours.

#include <optional>
#include <string_view>
#include <vector>

namespace cf::pattern {

/// Reads a number at s[pos] (no leading whitespace); on success advances pos
/// past it. Returns false (pos unchanged) when there is none or it overflows.
bool read_svg_number(std::string_view s, size_t& pos, double& x);

/// Numbers separated by whitespace and/or commas (viewBox, points), appended
/// to `out`. Returns false with `pos` at the first thing that is not a number.
bool read_svg_number_list(std::string_view s, std::vector<double>& out, size_t& pos);

/// The whole of `s` (surrounding whitespace allowed) as one number.
bool svg_number(std::string_view s, double& x);

/// User units (px, 96 per inch) per one of an absolute length unit: "" or
/// px, mm, cm, in, pt, pc. nullopt for any other.
std::optional<double> px_per_length_unit(std::string_view unit);

/// Degrees per one of a CSS angle unit: deg, rad, grad, turn. nullopt for
/// any other (an angle without a unit is in degrees).
std::optional<double> degrees_per_angle_unit(std::string_view unit);

}  // namespace cf::pattern
