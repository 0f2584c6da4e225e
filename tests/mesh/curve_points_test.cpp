// A crease ending on a flattened circle beside one of the points the
// flattening made: the point moves onto the crease's end, so the hole's
// outline keeps no piece much shorter than its chords (curve_points.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "mesh/crease_mesh.h"
#include "mesh_invariants.h"
#include "pattern/svg_reader.h"

namespace cf::mesh {
namespace {

using pattern::LineKind;

// A 100 mm sheet with a hole of R 15 mm at its centre, flattened into 82
// chords of 1.149 mm from angle 0 (the default tolerance's length rule), and
// two radial creases from the hole to the edge: one at 30°, landing 1/6 of a
// chord from a made point (0.19 mm, drawing 02 of the held-out sweep), one
// at 60°, landing 1/3 of a chord from one (0.38 mm, where that drawing's
// fold still stalled a line).
constexpr const char* kHole = R"(<svg xmlns="http://www.w3.org/2000/svg" width="100mm" height="100mm"
  viewBox="0 0 100 100">
<rect x="0" y="0" width="100" height="100" stroke="black" fill="none"/>
<circle cx="50" cy="50" r="15" stroke="black" fill="none"/>
<path id="v30" d="M62.990381,57.5 L100,78.867513" stroke="#0000ff" fill="none"/>
<path id="m60" d="M57.5,62.990381 L78.867513,100" stroke="#ff0000" fill="none"/>
</svg>)";

TEST(CurvePoints, CreaseEndOnAFlattenedHoleLeavesNoShortPiece) {
  const pattern::CreasePattern p = pattern::read_svg(kHole, "hole.svg", {});
  const MeshOptions o;
  const CreaseMesh m = crease_mesh(p, o);
  testing::expect_mesh_invariants(p, o, m, "hole");
  const Eigen::Vector2d centre(50, 50);
  double shortest = INFINITY, longest = 0;
  for (int e = 0; e < m.E.rows(); ++e) {
    const Eigen::Vector2d a = m.V.row(m.E(e, 0)), b = m.V.row(m.E(e, 1));
    if (m.assignment[e] != 'B' || std::abs((a - centre).norm() - 15) > 0.05) continue;
    const double len = (a - b).norm();
    shortest = std::min(shortest, len), longest = std::max(longest, len);
  }
  ASSERT_GT(longest, 0);
  // The rule leaves pieces of at least 3/4 of a chord beside ones of at
  // most 1.5 (here 5/6 and 4/3: the 60° end moves its point a third of a
  // chord, and the next point evens the two chords past it); split at the
  // ends as before: 0.191 mm against 1.149 mm.
  EXPECT_GE(shortest, longest / 2) << shortest << " mm against " << longest << " mm";
  bool reported = false;
  for (const auto& c : m.summary.cleaned)
    reported |= c.rfind("3 point(s) the curve flattening made", 0) == 0 &&
                c.find("onto v30") != std::string::npos && c.find("onto m60") != std::string::npos;
  EXPECT_TRUE(reported);
  // Lengths as drawn: the outline within the flattening's 2.5e-4, each
  // crease within the sagitta of a chord (0.011 mm) its end moves by.
  const double outline = 400 + 2 * std::numbers::pi * 15;
  EXPECT_NEAR(m.summary.of(LineKind::Boundary).length_mm, outline, 1e-3 * outline);
  const double crease = 50 / std::cos(std::numbers::pi / 6) - 15;
  EXPECT_NEAR(m.summary.of(LineKind::Valley).length_mm, crease, 0.02);
  EXPECT_NEAR(m.summary.of(LineKind::Mountain).length_mm, crease, 0.02);
}

}  // namespace
}  // namespace cf::mesh
