#pragma once
// Issue 12's curls, drawn for the tests: a hub of creases on a 40 mm sheet,
// each leaving it with a sub-millimetre hook (as HexSpiralTess's spirals
// leave theirs) and running on as a gentle arc. Meshed with a merge
// tolerance of 0.05 mm, so the snap distance is 0.5 mm.

#include <Eigen/Core>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "pattern/crease_pattern.h"

namespace cf::mesh::testing {

inline constexpr double kHookedHubTolerance = 0.05;
inline const Eigen::Vector2d kHookedHubCentre{20, 20};

/// A curve from `from` turning left by 90° on a hook of radius `hook` mm
/// (10° chords: 0.07 mm at 0.4 mm), first heading 90° right of `heading`
/// (radians), then on as an arc of R 30 mm for 23° (1° chords).
inline std::vector<Eigen::Vector2d> hooked_curve(Eigen::Vector2d from, double heading, double hook) {
  using Vec = Eigen::Vector2d;
  std::vector<Vec> pts;
  const double h0 = heading - std::numbers::pi / 2;
  const Vec c = from + hook * Vec(-std::sin(h0), std::cos(h0));
  for (int k = 0; k <= 90; k += 10) {
    const double t = h0 + k * std::numbers::pi / 180;
    pts.push_back(c + hook * Vec(std::sin(t), -std::cos(t)));
  }
  const Vec e = pts.back(), c2 = e + 30 * Vec(-std::sin(heading), std::cos(heading));
  for (int k = 1; k <= 23; ++k) {
    const double t = heading + k * std::numbers::pi / 180;
    pts.push_back(c2 + 30 * Vec(std::sin(t), -std::cos(t)));
  }
  return pts;
}

/// The 40 mm sheet with n hooked curves from its centre, headings 360°/n
/// apart, mountains and valleys in turn (±90°), sources c0, c1, …
inline pattern::CreasePattern hooked_hub(int n, double hook) {
  pattern::CreasePattern p;
  p.file = "hooked-hub";
  const auto add = [&](std::vector<Eigen::Vector2d> points, pattern::LineKind kind, double angle,
                       std::string source) {
    pattern::Line l;
    l.points = std::move(points);
    l.kind = kind, l.fold_angle_deg = angle, l.source = std::move(source);
    l.closed = kind == pattern::LineKind::Boundary;
    p.lines.push_back(std::move(l));
  };
  add({{0, 0}, {40, 0}, {40, 40}, {0, 40}}, pattern::LineKind::Boundary, 0, "sheet");
  for (int i = 0; i < n; ++i)
    add(hooked_curve(kHookedHubCentre, 2 * std::numbers::pi * i / n, hook),
        i % 2 ? pattern::LineKind::Valley : pattern::LineKind::Mountain, i % 2 ? 90 : -90,
        "c" + std::to_string(i));
  return p;
}

}  // namespace cf::mesh::testing
