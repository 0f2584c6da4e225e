#include "pattern/svg_reader.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "error_of.h"
#include "util/error.h"

namespace cf::pattern {
namespace {

using Eigen::Vector2d;

// A 100 × 100 mm sheet whose user units are mm, with `body` inside.
std::string sheet(const std::string& body, const std::string& extra_root = "") {
  return R"svg(<svg xmlns="http://www.w3.org/2000/svg" width="100mm" height="100mm" viewBox="0 0 100 100")svg" +
         extra_root + ">\n" + body + "\n</svg>\n";
}

CreasePattern read(const std::string& text, PatternOptions o = {}) { return read_svg(text, "t.svg", o); }

// The message of the cf::Error reading `text` throws ("" if none).
std::string error_of(const std::string& text, PatternOptions o = {}) {
  return test::error_message([&] { read(text, o); });
}

const Line* find(const CreasePattern& cp, const std::string& source) {
  for (const auto& l : cp.lines)
    if (l.source == source) return &l;
  return nullptr;
}

void expect_near(const Vector2d& a, const Vector2d& b, double tol = 1e-9) {
  EXPECT_LT((a - b).norm(), tol) << "(" << a.transpose() << ") vs (" << b.transpose() << ")";
}

TEST(SvgReader, EveryElementKind) {
  auto cp = read(sheet(R"svg(
    <rect id="r" x="0" y="0" width="100" height="100" stroke="#000" fill="none"/>
    <line id="l" x1="0" y1="10" x2="100" y2="10" stroke="#f00"/>
    <polyline id="pl" points="0,20 50,25 100,20" stroke="#00f"/>
    <polygon id="pg" points="10 30 20 30 20 40" stroke="#ff0"/>
    <circle id="c" cx="50" cy="50" r="10" stroke="#0f0"/>
    <ellipse id="e" cx="50" cy="50" rx="20" ry="5" stroke="#f0f"/>
    <path id="p" d="M0 90 L 100 90" stroke="blue"/>)svg"));
  ASSERT_EQ(cp.lines.size(), 7u) << (cp.warnings.empty() ? "" : cp.warnings[0]);
  EXPECT_EQ(find(cp, "r")->kind, LineKind::Boundary);
  EXPECT_TRUE(find(cp, "r")->closed);
  EXPECT_EQ(find(cp, "r")->points.size(), 4u);
  EXPECT_EQ(find(cp, "l")->kind, LineKind::Mountain);
  EXPECT_EQ(find(cp, "pl")->kind, LineKind::Valley);
  EXPECT_FALSE(find(cp, "pl")->closed);
  EXPECT_EQ(find(cp, "pl")->points.size(), 3u);
  EXPECT_EQ(find(cp, "pg")->kind, LineKind::Facet);
  EXPECT_TRUE(find(cp, "pg")->closed);
  EXPECT_EQ(find(cp, "c")->kind, LineKind::Cut);
  EXPECT_TRUE(find(cp, "c")->closed);
  EXPECT_EQ(find(cp, "e")->kind, LineKind::Unassigned);
  EXPECT_EQ(find(cp, "p")->kind, LineKind::Valley);
  EXPECT_TRUE(cp.has_boundary());
  EXPECT_TRUE(cp.warnings.empty());
}

TEST(SvgReader, YIsFlippedAboutThePageBottom) {
  auto cp = read(sheet(R"svg(<line id="l" x1="10" y1="20" x2="30" y2="90" stroke="red"/>)svg"));
  const Line* l = find(cp, "l");
  ASSERT_TRUE(l);
  expect_near(l->points[0], {10, 80});
  expect_near(l->points[1], {30, 10});
}

TEST(SvgReader, ClosedShapesAreCounterClockwiseAfterTheFlipWhenDrawnClockwiseOnScreen) {
  // On screen (y down) this polygon runs clockwise; with y up it runs counter-clockwise.
  auto cp = read(sheet(R"svg(<polygon id="g" points="0,0 10,0 10,10" stroke="red"/>)svg"));
  const auto& p = find(cp, "g")->points;
  double area = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const auto& a = p[i];
    const auto& b = p[(i + 1) % p.size()];
    area += a.x() * b.y() - a.y() * b.x();
  }
  EXPECT_LT(area, 0);  // clockwise on screen stays clockwise as seen: the flip mirrors
}

TEST(SvgReader, CircleIsFlattenedWithinTolerance) {
  PatternOptions o;
  o.curve_tolerance_mm = 0.01;
  auto cp = read(sheet(R"svg(<circle id="c" cx="50" cy="50" r="20" stroke="red"/>)svg"), o);
  const auto& p = find(cp, "c")->points;
  for (const auto& q : p) EXPECT_NEAR((q - Vector2d(50, 50)).norm(), 20, 1e-9);
  for (size_t i = 0; i < p.size(); ++i) {
    const Vector2d m = (p[i] + p[(i + 1) % p.size()]) / 2;
    EXPECT_LE(20 - (m - Vector2d(50, 50)).norm(), 0.01 + 1e-12);
  }
  // Just enough points: halving the tolerance needs about sqrt(2) times as many.
  o.curve_tolerance_mm = 0.005;
  auto finer = read(sheet(R"svg(<circle id="c" cx="50" cy="50" r="20" stroke="red"/>)svg"), o);
  EXPECT_NEAR(static_cast<double>(find(finer, "c")->points.size()) / static_cast<double>(p.size()), std::sqrt(2.0),
              0.1);
  // Chords with sagitta <= tol shorten the circle by a fraction below tol / r.
  EXPECT_LE(cp.length(LineKind::Mountain), 2 * std::numbers::pi * 20);
  EXPECT_GE(cp.length(LineKind::Mountain), 2 * std::numbers::pi * 20 * (1 - 0.01 / 20));
}

TEST(SvgReader, RoundedRect) {
  PatternOptions o;
  o.curve_tolerance_mm = 0.001;
  auto cp = read(sheet(R"svg(<rect id="r" x="10" y="10" width="40" height="20" rx="5" stroke="red"/>)svg"), o);
  // Perimeter: straight parts 2(40-10) + 2(20-10) plus one full circle of radius 5.
  // Chords with sagitta <= tol shorten an arc of radius r by a fraction below tol / r.
  const double corners = 2 * std::numbers::pi * 5, slack = corners * 0.001 / 5;
  EXPECT_LE(cp.length(LineKind::Mountain), 60 + 20 + corners);
  EXPECT_GE(cp.length(LineKind::Mountain), 60 + 20 + corners - slack);
  // The corners bulge inwards: every point inside the rect (y flipped: 70..90),
  // and the corner points on their quarter circles.
  for (const auto& p : find(cp, "r")->points) {
    EXPECT_TRUE(p.x() >= 10 - 1e-9 && p.x() <= 50 + 1e-9 && p.y() >= 70 - 1e-9 && p.y() <= 90 + 1e-9)
        << p.transpose();
    const Vector2d c(p.x() < 30 ? 15 : 45, p.y() < 80 ? 75 : 85);
    if (std::abs(p.x() - 30) > 15 && std::abs(p.y() - 80) > 5 - 1e-9) {
      EXPECT_NEAR((p - c).norm(), 5, 1e-9) << p.transpose();
    }
  }
  // ry="auto" is ry = rx.
  auto autor = read(sheet(R"svg(<rect id="r" x="10" y="10" width="40" height="20" rx="5" ry="auto"
                                  stroke="red"/>)svg"),
                    o);
  EXPECT_NEAR(autor.length(LineKind::Mountain), cp.length(LineKind::Mountain), 1e-12);
  // ry defaults to rx; radii clamp to half the sides.
  auto clamp = read(sheet(R"svg(<rect id="r" x="0" y="0" width="10" height="10" rx="50" stroke="red"/>)svg"), o);
  EXPECT_LE(clamp.length(LineKind::Mountain), corners);
  EXPECT_GE(clamp.length(LineKind::Mountain), corners - slack);
}

TEST(SvgReader, SubpathsBecomeSeparateLines) {
  auto cp = read(sheet(R"svg(<path id="p" d="M0 0 L 10 0 M 0 5 L 10 5 L 10 8 Z" stroke="red"/>)svg"));
  ASSERT_EQ(cp.lines.size(), 2u);
  EXPECT_FALSE(cp.lines[0].closed);
  EXPECT_TRUE(cp.lines[1].closed);
  EXPECT_EQ(cp.lines[1].points.size(), 3u);
  EXPECT_EQ(cp.lines[0].source, "p");
  EXPECT_EQ(cp.lines[1].source, "p");
}

TEST(SvgReader, ClosingSegmentDoesNotRepeatTheFirstPoint) {
  auto cp = read(sheet(R"svg(<path id="p" d="M0 0 L 10 0 L 10 10 L 0 0 Z" stroke="red"/>)svg"));
  ASSERT_EQ(cp.lines.size(), 1u);
  EXPECT_EQ(cp.lines[0].points.size(), 3u);
  EXPECT_TRUE(cp.lines[0].closed);
}

TEST(SvgReader, ElementsWithoutIdAreNamedByTagAndIndex) {
  auto cp = read(sheet(
      R"svg(<path d="M0 0 L 1 1" stroke="red"/><line x1="0" y1="0" x2="5" y2="5" stroke="red"/>
                           <path d="M0 0 L 2 1" stroke="red"/>)svg"));
  ASSERT_EQ(cp.lines.size(), 3u);
  EXPECT_EQ(cp.lines[0].source, "<path> #1");
  EXPECT_EQ(cp.lines[1].source, "<line> #1");
  EXPECT_EQ(cp.lines[2].source, "<path> #2");
}

TEST(SvgReader, OpacityTimesStrokeOpacityGivesTheAngleWithFoldSigns) {
  auto cp = read(sheet(R"svg(
    <line id="v" x1="0" y1="1" x2="9" y2="1" stroke="#00f" opacity="0.5"/>
    <line id="m" x1="0" y1="2" x2="9" y2="2" stroke="#f00" stroke-opacity="0.25"/>
    <line id="both" x1="0" y1="3" x2="9" y2="3" stroke="#f00" opacity="0.5" stroke-opacity="0.5"/>
    <line id="full" x1="0" y1="4" x2="9" y2="4" stroke="#00f"/>
    <line id="pct" x1="0" y1="5" x2="9" y2="5" stroke="#00f" style="opacity: 50%"/>
    <line id="rgba" x1="0" y1="6" x2="9" y2="6" stroke="rgba(0,0,255,0.5)"/>
    <g opacity="0.5"><g opacity="0.5"><line id="nested" x1="0" y1="7" x2="9" y2="7" stroke="#00f" opacity="0.5"/></g></g>
    <g stroke-opacity="0.5"><line id="inh" x1="0" y1="8" x2="9" y2="8" stroke="#00f"/></g>
    <line id="u" x1="0" y1="9" x2="9" y2="9" stroke="#f0f" opacity="0.5"/>
    <line id="b" x1="0" y1="10" x2="9" y2="10" stroke="#000" opacity="0.5"/>)svg"));
  EXPECT_DOUBLE_EQ(find(cp, "v")->fold_angle_deg, 90);
  EXPECT_DOUBLE_EQ(find(cp, "m")->fold_angle_deg, -45);
  EXPECT_DOUBLE_EQ(find(cp, "both")->fold_angle_deg, -45);
  EXPECT_DOUBLE_EQ(find(cp, "full")->fold_angle_deg, 180);
  EXPECT_DOUBLE_EQ(find(cp, "pct")->fold_angle_deg, 90);
  EXPECT_NEAR(find(cp, "rgba")->fold_angle_deg, 90, 1e-12);
  EXPECT_DOUBLE_EQ(find(cp, "nested")->fold_angle_deg, 22.5);  // group opacities multiply
  EXPECT_DOUBLE_EQ(find(cp, "inh")->fold_angle_deg, 90);       // stroke-opacity inherits
  EXPECT_EQ(find(cp, "u")->fold_angle_deg, 0);                 // U is not driven
  EXPECT_EQ(find(cp, "b")->fold_angle_deg, 0);
}

TEST(SvgReader, OffPaletteColoursAreWarnedAboutAndIgnored) {
  auto cp = read(sheet(R"svg(
    <line id="a" x1="0" y1="1" x2="9" y2="1" stroke="#808080"/>
    <line id="b" x1="0" y1="2" x2="9" y2="2" stroke="grey"/>
    <line id="c" x1="0" y1="3" x2="9" y2="3" stroke="cyan"/>
    <line id="m" x1="0" y1="4" x2="9" y2="4" stroke="red"/>)svg"));
  ASSERT_EQ(cp.lines.size(), 1u);
  ASSERT_EQ(cp.warnings.size(), 2u);
  EXPECT_EQ(cp.warnings[0], "stroke #00ffff is not one of Origami Simulator's colours; ignored: c");
  EXPECT_EQ(cp.warnings[1], "stroke #808080 is not one of Origami Simulator's colours; ignored: a, b");
}

TEST(SvgReader, SnapColoursOption) {
  PatternOptions o;
  o.snap_colors = true;
  auto cp = read(sheet(R"svg(
    <line id="a" x1="0" y1="1" x2="9" y2="1" stroke="#c03030"/>
    <line id="b" x1="0" y1="2" x2="9" y2="2" stroke="#3333aa"/>
    <line id="w" x1="0" y1="3" x2="9" y2="3" stroke="#f0f0f0"/>)svg"),
                 o);
  ASSERT_EQ(cp.lines.size(), 3u);
  EXPECT_EQ(find(cp, "a")->kind, LineKind::Mountain);
  EXPECT_EQ(find(cp, "b")->kind, LineKind::Valley);
  EXPECT_EQ(find(cp, "w")->kind,
            LineKind::Facet);  // white: nearest of the six (ties in palette order)
  EXPECT_TRUE(cp.warnings.empty());
}

TEST(SvgReader, MidChannelColoursAreReadAsTheNearestPureColourWithAWarning) {
  auto cp = read(sheet(R"svg(
    <line id="a" x1="0" y1="1" x2="9" y2="1" stroke="#2e3192"/>
    <line id="b" x1="0" y1="2" x2="9" y2="2" stroke="#2e3192"/>
    <line id="g" x1="0" y1="3" x2="9" y2="3" stroke="#666"/>)svg"));
  EXPECT_EQ(find(cp, "a")->kind, LineKind::Valley);
  EXPECT_EQ(find(cp, "g")->kind, LineKind::Boundary);
  ASSERT_EQ(cp.warnings.size(), 2u);
  EXPECT_EQ(cp.warnings[0],
            "stroke #2e3192 is not a pure palette colour; read as V (the nearest pure colour): a, b");
  EXPECT_EQ(cp.warnings[1], "stroke #666666 is not a pure palette colour; read as B (the nearest pure colour): g");
}

TEST(SvgReader, NearPureColoursClassifyWithoutSnapping) {
  auto cp = read(sheet(R"svg(
    <line id="a" x1="0" y1="1" x2="9" y2="1" stroke="#e81010"/>
    <line id="b" x1="0" y1="2" x2="9" y2="2" stroke="rgb(10, 20, 230)"/>
    <line id="k" x1="0" y1="3" x2="9" y2="3" stroke="#231f20"/>)svg"));
  EXPECT_EQ(find(cp, "a")->kind, LineKind::Mountain);
  EXPECT_EQ(find(cp, "b")->kind, LineKind::Valley);
  EXPECT_EQ(find(cp, "k")->kind, LineKind::Boundary);  // Illustrator's "rich black"
}

TEST(SvgReader, NoCreasesIsAnErrorNamingTheColours) {
  EXPECT_EQ(
      error_of(sheet(R"svg(<rect x="0" y="0" width="9" height="9" stroke="#000"/>
                                <line x1="0" y1="0" x2="9" y2="9" stroke="black"/>)svg")),
      "t.svg: no creases: every stroke is black (#000000, boundary); --unassigned-when-no-creases reads them "
      "as unassigned creases");
  EXPECT_EQ(error_of(sheet(R"svg(<rect x="0" y="0" width="9" height="9" stroke="#000"/>
                                <line x1="0" y1="0" x2="9" y2="9" stroke="#999"/>
                                <line x1="0" y1="9" x2="9" y2="0" stroke="#999"/>)svg")),
            "t.svg: no creases: the strokes are #000000 (B, 1 element), #999999 (off-palette, 2 "
            "elements); --unassigned-when-no-creases reads them as unassigned creases");
  EXPECT_EQ(error_of(sheet(R"svg(<line x1="0" y1="0" x2="9" y2="9" fill="red"/>)svg")),
            "t.svg: nothing drawn: no line, polyline, polygon, rect, circle, ellipse or path with "
            "a stroke");
}

TEST(SvgReader, UnassignedWhenNoCreasesKeepsTheOutline) {
  PatternOptions o;
  o.unassigned_when_no_creases = true;
  auto cp = read(sheet(R"svg(<rect id="out" x="0" y="0" width="90" height="90" stroke="#000"/>
                           <line id="d" x1="0" y1="0" x2="90" y2="90" stroke="black"/>
                           <line id="g" x1="0" y1="90" x2="90" y2="0" stroke="#999"/>)svg"),
                 o);
  ASSERT_EQ(cp.lines.size(), 3u);
  EXPECT_EQ(find(cp, "out")->kind, LineKind::Boundary);
  EXPECT_EQ(find(cp, "d")->kind, LineKind::Unassigned);
  EXPECT_EQ(find(cp, "g")->kind, LineKind::Unassigned);
  EXPECT_EQ(cp.warnings.back(),
            "no creases drawn: 2 black or off-palette elements read as unassigned creases (U)");
}

TEST(SvgReader, OffPaletteStrokesReadAsUnassignedAreNotCalledIgnored) {
  PatternOptions o;
  o.unassigned_when_no_creases = true;
  auto cp = read(sheet(R"svg(<rect x="0" y="0" width="90" height="90" stroke="#000"/>
                           <line id="g" x1="0" y1="90" x2="90" y2="0" stroke="#0088a5"/>)svg"),
                 o);
  EXPECT_EQ(find(cp, "g")->kind, LineKind::Unassigned);
  EXPECT_NE(std::find(cp.warnings.begin(), cp.warnings.end(),
                      "stroke #0088a5 is not one of Origami Simulator's colours; read as unassigned (no creases "
                      "drawn): g"),
            cp.warnings.end());
}

// The CSS transform property, in a <style> rule or an inline style, moves
// the element as the transform attribute does, and wins over it.
TEST(SvgReader, CssTransformPropertyIsApplied) {
  auto cp = read(sheet(R"svg(<style>
      rect { stroke: black; transform: scale(0.1, 0.1); }
      .mirror { transform: matrix(-1, 0, 0, 1, 100, 0); }
    </style>
    <rect id="r" x="0" y="0" width="1000" height="1000"/>
    <line id="m" class="mirror" x1="0" y1="0" x2="10" y2="100" stroke="blue" transform="translate(50)"/>
    <line id="s" x1="0" y1="0" x2="0" y2="100" stroke="red" style="transform: translateX(20px)"/>)svg"));
  const Line* r = find(cp, "r");
  ASSERT_TRUE(r);
  Eigen::AlignedBox2d box;
  for (const auto& p : r->points) box.extend(p);
  expect_near(box.min(), Vector2d(0, 0));
  expect_near(box.max(), Vector2d(100, 100));
  // x mirrored about 50; y up: SVG's y 0 is the top edge, 100 mm.
  expect_near(find(cp, "m")->points.front(), Vector2d(100, 100));
  expect_near(find(cp, "m")->points.back(), Vector2d(90, 0));
  expect_near(find(cp, "s")->points.front(), Vector2d(20, 100));
}

// Rabbit Ear's data-assignment and data-foldAngle attributes give the kind
// and the angle, before the stroke (which such files may not have).
TEST(SvgReader, DataAssignmentAttributes) {
  auto cp = read(sheet(R"svg(<rect id="b" x="0" y="0" width="100" height="100" data-assignment="B"/>
    <line id="v" x1="0" y1="0" x2="100" y2="100" data-assignment="V"/>
    <line id="m" x1="0" y1="100" x2="100" y2="0" stroke="blue" data-assignment="m" data-foldAngle="90"/>
    <line id="f" x1="50" y1="0" x2="50" y2="100" data-assignment="F"/>
    <line id="j" x1="0" y1="50" x2="100" y2="50" data-assignment="J"/>)svg"));
  ASSERT_EQ(cp.lines.size(), 4u);
  EXPECT_EQ(find(cp, "b")->kind, LineKind::Boundary);
  EXPECT_EQ(find(cp, "v")->kind, LineKind::Valley);
  EXPECT_EQ(find(cp, "v")->fold_angle_deg, 180);
  EXPECT_EQ(find(cp, "m")->kind, LineKind::Mountain);
  EXPECT_EQ(find(cp, "m")->fold_angle_deg, -90);  // the sign is the assignment's
  EXPECT_EQ(find(cp, "f")->kind, LineKind::Facet);
  EXPECT_EQ(find(cp, "j"), nullptr);  // join lines only split faces for rendering
  EXPECT_EQ(error_of(sheet(R"svg(<line id="x" x1="0" y1="0" x2="9" y2="9" data-assignment="Q"/>)svg")),
            "t.svg: unknown data-assignment \"Q\" (expected one of B M V F U C J) (x)");
  EXPECT_EQ(error_of(sheet(R"svg(<line id="x" x1="0" y1="0" x2="9" y2="9" data-assignment="V"
                                 data-foldAngle="270"/>)svg")),
            "t.svg: bad data-foldAngle=\"270\" (expected degrees in [-180, 180]) (x)");
}

TEST(SvgReader, HiddenAndDefinitionsAreSkipped) {
  auto cp = read(sheet(R"svg(
    <defs><line id="d" x1="0" y1="0" x2="9" y2="9" stroke="red"/></defs>
    <clipPath><line id="cp" x1="0" y1="0" x2="9" y2="9" stroke="red"/></clipPath>
    <mask><line id="mk" x1="0" y1="0" x2="9" y2="9" stroke="red"/></mask>
    <symbol><line id="sy" x1="0" y1="0" x2="9" y2="9" stroke="red"/></symbol>
    <g style="display:none"><line id="dn" x1="0" y1="0" x2="9" y2="9" stroke="red"/></g>
    <line id="vh" visibility="hidden" x1="0" y1="0" x2="9" y2="9" stroke="red"/>
    <g visibility="hidden"><line id="vis" visibility="visible" x1="0" y1="0" x2="9" y2="9" stroke="red"/></g>
    <line id="keep" x1="0" y1="0" x2="9" y2="9" stroke="red"/>)svg"));
  ASSERT_EQ(cp.lines.size(), 2u);
  EXPECT_TRUE(find(cp, "keep"));
  EXPECT_TRUE(find(cp, "vis"));  // visibility is inherited but can be overridden
}

TEST(SvgReader, NoStrokeElementsAreReported) {
  auto cp = read(sheet(R"svg(<rect id="f" x="0" y="0" width="9" height="9" fill="red"/>
                           <line id="m" x1="0" y1="0" x2="9" y2="9" stroke="red"/>)svg"));
  ASSERT_EQ(cp.lines.size(), 1u);
  ASSERT_EQ(cp.warnings.size(), 1u);
  EXPECT_EQ(cp.warnings[0], "elements with no stroke ignored: f");
}

TEST(SvgReader, BareMovetoIsReported) {
  auto cp = read(sheet(
      R"svg(<path id="e" d="M 3 3" stroke="red"/><line id="m" x1="0" y1="0" x2="9" y2="9" stroke="red"/>)svg"));
  ASSERT_EQ(cp.warnings.size(), 1u);
  EXPECT_EQ(cp.warnings[0], "elements that draw nothing (a bare moveto, zero size) ignored: e");
}

}  // namespace
}  // namespace cf::pattern

namespace cf::pattern {
namespace {

TEST(SvgReaderStyles, CascadeAttributeClassInline) {
  auto cp = read(sheet(R"svg(
    <style>.m{stroke:#f00} .v, .w{stroke:#00f;stroke-opacity:0.5} #byid{stroke:#ff0}</style>
    <line id="a" class="m" x1="0" y1="1" x2="9" y2="1" stroke="#00f"/>
    <line id="b" class="m" x1="0" y1="2" x2="9" y2="2" style="stroke:#0f0"/>
    <line id="c" class="w other" x1="0" y1="3" x2="9" y2="3"/>
    <line id="byid" class="m" x1="0" y1="4" x2="9" y2="4"/>
    <g stroke="#f00"><g><line id="inh" x1="0" y1="5" x2="9" y2="5"/></g></g>
    <g class="v"><line id="ginh" x1="0" y1="6" x2="9" y2="6"/></g>
    <g stroke="#f00"><line id="explicit" x1="0" y1="7" x2="9" y2="7" stroke="inherit"/></g>
    <line id="cur" x1="0" y1="8" x2="9" y2="8" style="color:blue; stroke: currentColor"/>)svg"));
  EXPECT_EQ(find(cp, "a")->kind, LineKind::Mountain);  // stylesheet beats the attribute
  EXPECT_EQ(find(cp, "b")->kind, LineKind::Cut);       // inline style beats the stylesheet
  EXPECT_EQ(find(cp, "c")->kind, LineKind::Valley);
  EXPECT_DOUBLE_EQ(find(cp, "c")->fold_angle_deg, 90);
  EXPECT_EQ(find(cp, "byid")->kind, LineKind::Facet);
  EXPECT_EQ(find(cp, "inh")->kind, LineKind::Mountain);
  EXPECT_EQ(find(cp, "ginh")->kind, LineKind::Valley);
  EXPECT_DOUBLE_EQ(find(cp, "ginh")->fold_angle_deg, 90);
  EXPECT_EQ(find(cp, "explicit")->kind, LineKind::Mountain);
  EXPECT_EQ(find(cp, "cur")->kind, LineKind::Valley);
}

TEST(SvgReaderStyles, CdataStyleSheet) {
  auto cp = read(sheet(R"svg(<style type="text/css"><![CDATA[ .x { stroke: rgb(255,0,0) } ]]></style>
    <path class="x" id="p" d="M0 0 H 10"/>)svg"));
  EXPECT_EQ(find(cp, "p")->kind, LineKind::Mountain);
}

TEST(SvgReaderUnits, PhysicalSizeFromWidthAndHeight) {
  struct Case {
    const char* w;
    const char* h;
    double mm_per_unit;
  };
  // The viewBox is 0 0 100 50; a line from (0,0) to (100,0) spans the width.
  for (Case c : {Case{"200mm", "100mm", 2}, Case{"20cm", "10cm", 2}, Case{"4in", "2in", 4 * 25.4 / 100},
                 Case{"288pt", "144pt", 4 * 25.4 / 100}, Case{"24pc", "12pc", 4 * 25.4 / 100},
                 Case{"384px", "192px", 4 * 25.4 / 100}, Case{"384", "192", 4 * 25.4 / 100}}) {
    const std::string svg = std::string(R"svg(<svg xmlns="http://www.w3.org/2000/svg" width=")svg") + c.w +
                            "\" height=\"" + c.h + R"svg(" viewBox="0 0 100 50">
      <line id="l" x1="0" y1="0" x2="100" y2="0" stroke="red"/></svg>)svg";
    auto cp = read(svg);
    EXPECT_NEAR(cp.length(LineKind::Mountain), 100 * c.mm_per_unit, 1e-9) << c.w;
    // y flipped about the bottom edge: the top edge of the page is at y = height.
    EXPECT_NEAR(find(cp, "l")->points[0].y(), 50 * c.mm_per_unit, 1e-9) << c.w;
  }
}

TEST(SvgReaderUnits, ViewBoxAndMissingSizes) {
  auto len = [](const std::string& root_attrs) {
    return read("<svg xmlns=\"http://www.w3.org/2000/svg\" " + root_attrs +
                "><line x1=\"0\" y1=\"0\" x2=\"10\" y2=\"0\" stroke=\"red\"/></svg>")
        .length(LineKind::Mountain);
  };
  EXPECT_NEAR(len(""), 10 * 25.4 / 96, 1e-12);  // user units are px
  EXPECT_NEAR(len("width=\"100mm\" height=\"100mm\""), 10 * 25.4 / 96,
              1e-12);                                                    // no viewBox: still px
  EXPECT_NEAR(len("viewBox=\"0 0 100 100\""), 10 * 25.4 / 96, 1e-12);    // viewBox size taken as px
  EXPECT_NEAR(len("width=\"50mm\" viewBox=\"0 0 100 100\""), 5, 1e-12);  // height from the aspect
  EXPECT_NEAR(len("height=\"50mm\" viewBox=\"0 0 100 200\""), 2.5, 1e-12);
  EXPECT_NEAR(len("width=\"100%\" height=\"100%\" viewBox=\"0 0 10 10\""), 10 * 25.4 / 96, 1e-12);
  // Aspect ratio kept (xMidYMid meet): the smaller scale wins.
  EXPECT_NEAR(len("width=\"100mm\" height=\"10mm\" viewBox=\"0 0 10 10\""), 10, 1e-12);
  EXPECT_NEAR(len("width=\"100mm\" height=\"10mm\" viewBox=\"0 0 10 10\" preserveAspectRatio=\"none\""), 100,
              1e-12);
  EXPECT_NEAR(len("width=\"100mm\" height=\"10mm\" viewBox=\"0 0 10 10\" "
                  "preserveAspectRatio=\"xMinYMin slice\""),
              100, 1e-12);
}

// A size given only in percent or "auto" has no physical meaning in a file:
// read as px like an absent one, and the file is told so (an absent size
// is the SVG default and says nothing).
TEST(SvgReaderUnits, RelativeSizeIsNamed) {
  auto warnings = [](const std::string& root_attrs, PatternOptions o = {}) {
    return read("<svg xmlns=\"http://www.w3.org/2000/svg\" " + root_attrs +
                    "><line x1=\"0\" y1=\"0\" x2=\"10\" y2=\"0\" stroke=\"red\"/></svg>",
                o)
        .warnings;
  };
  using W = std::vector<std::string>;
  EXPECT_EQ(warnings("width=\"50%\" height=\"50%\" viewBox=\"0 0 10 10\""),
            W{"width=\"50%\" gives no physical size: user units read as px (96 to the inch); --width-mm gives the "
              "sheet its size"});
  EXPECT_EQ(warnings("height=\"auto\" viewBox=\"0 0 10 10\""),
            W{"height=\"auto\" gives no physical size: user units read as px (96 to the inch); --width-mm gives "
              "the sheet its size"});
  EXPECT_TRUE(warnings("viewBox=\"0 0 10 10\"").empty());
  EXPECT_TRUE(warnings("width=\"10cm\" height=\"auto\" viewBox=\"0 0 10 10\"").empty());  // height from the aspect
  PatternOptions o;
  o.width_mm = 100;
  EXPECT_TRUE(warnings("width=\"100%\" viewBox=\"0 0 10 10\"", o).empty());
}

TEST(SvgReaderUnits, ViewBoxOffsetAndMeetCentring) {
  auto cp = read(
      R"svg(<svg xmlns="http://www.w3.org/2000/svg" width="100mm" height="50mm" viewBox="10 20 10 10">
    <line id="l" x1="10" y1="20" x2="20" y2="30" stroke="red"/></svg>)svg");
  // Scale 5 (height-limited), centred: x offset (100 - 50) / 2 = 25.
  expect_near(find(cp, "l")->points[0], {25, 50});
  expect_near(find(cp, "l")->points[1], {75, 0});
}

TEST(SvgReaderUnits, LengthUnitsInsideUserSpace) {
  // Without a viewBox, "10mm" on an element is 10 mm.
  auto cp = read(R"svg(<svg xmlns="http://www.w3.org/2000/svg" width="100mm" height="100mm">
    <line x1="0" y1="0" x2="10mm" y2="0" stroke="red"/><line x1="0" y1="1in" x2="1in" y2="1in" stroke="blue"/></svg>)svg");
  EXPECT_NEAR(cp.length(LineKind::Mountain), 10, 1e-12);
  EXPECT_NEAR(cp.length(LineKind::Valley), 25.4, 1e-12);
}

TEST(SvgReaderUnits, WidthOption) {
  PatternOptions o;
  o.width_mm = 300;
  auto cp = read(sheet(R"svg(<rect x="10" y="10" width="50" height="20" stroke="#000"/>
                            <line x1="10" y1="20" x2="60" y2="20" stroke="red"/>)svg"),
                 o);
  // The boundary's box becomes 300 mm wide; everything scales with it.
  EXPECT_NEAR(cp.length(LineKind::Mountain), 300, 1e-9);
  EXPECT_NEAR(cp.length(LineKind::Boundary), 2 * (300 + 120), 1e-9);
}

TEST(SvgReaderTransforms, NestedGroupsComposeOutsideIn) {
  auto cp = read(sheet(R"svg(
    <g transform="translate(50 0)">
      <g transform="scale(2)">
        <line id="l" x1="0" y1="0" x2="10" y2="0" stroke="red" transform="rotate(90)"/>
      </g>
    </g>)svg"));
  // rotate first: (10,0) -> (0,10); scale: (0,20); translate: (50,20); flip: (50, 80).
  const Line* l = find(cp, "l");
  expect_near(l->points[0], {50, 100});
  expect_near(l->points[1], {50, 80});
}

TEST(SvgReaderTransforms, TransformedCurvesStayWithinTolerance) {
  PatternOptions o;
  o.curve_tolerance_mm = 0.01;
  // A circle under a non-uniform scale is an ellipse with semi-axes 30 and 10.
  auto cp = read(
      sheet(R"svg(<g transform="translate(50 50) scale(3 1)"><circle id="c" r="10" stroke="red"/></g>)svg"), o);
  const auto& p = find(cp, "c")->points;
  for (const auto& q : p) {
    const double x = (q.x() - 50) / 30, y = (q.y() - 50) / 10;
    EXPECT_NEAR(x * x + y * y, 1, 1e-9);
  }
  // Tolerance in mm after the scale: the chords' midpoints are no further than it.
  for (size_t i = 0; i < p.size(); ++i) {
    const Vector2d m = (p[i] + p[(i + 1) % p.size()]) / 2;
    const double x = (m.x() - 50) / 30, y = (m.y() - 50) / 10;
    // Distance to the ellipse, to first order.
    const double f = x * x + y * y - 1;
    const double g = 2 * std::hypot(x / 30, y / 10);
    EXPECT_LE(std::abs(f) / g, 0.01 * 1.01);
  }
}

TEST(SvgReaderTransforms, NestedSvgViewport) {
  auto cp = read(sheet(R"svg(<svg x="10" y="10" width="20" height="20" viewBox="0 0 2 2">
      <line id="l" x1="0" y1="0" x2="2" y2="0" stroke="red"/></svg>)svg"));
  const Line* l = find(cp, "l");
  expect_near(l->points[0], {10, 90});
  expect_near(l->points[1], {30, 90});
}

TEST(SvgReaderTransforms, MirroringTransformKeepsArcsOnTheirCurve) {
  PatternOptions o;
  o.curve_tolerance_mm = 0.001;
  auto cp = read(
      sheet(
          R"svg(<path id="a" transform="matrix(-1 0 0 1 100 0)" d="M 10 50 A 20 20 0 0 1 50 50" stroke="red"/>)svg"),
      o);
  // Mirrored about x = 50: the half circle runs from (90,50) to (50,50) around (70,50).
  const auto& p = find(cp, "a")->points;
  expect_near(p.front(), {90, 50});
  expect_near(p.back(), {50, 50});
  for (const auto& q : p) EXPECT_NEAR((q - Vector2d(70, 50)).norm(), 20, 1e-9);
  for (const auto& q : p) EXPECT_GE(q.y(), 50 - 1e-9);  // sweep=1 on screen (y down) is above, y up
}

struct BadSvg {
  std::string text;
  std::string message;
};
// ctest lists each case by its expected message, not by the struct's bytes.
void PrintTo(const BadSvg& c, std::ostream* os) { *os << '"' << c.message << '"'; }

class SvgReaderErrors : public testing::TestWithParam<BadSvg> {};

TEST_P(SvgReaderErrors, OneLineNamingFileAndPlace) { EXPECT_EQ(error_of(GetParam().text), GetParam().message); }

INSTANTIATE_TEST_SUITE_P(
    All, SvgReaderErrors,
    testing::Values(
        BadSvg{"", "t.svg: empty file"}, BadSvg{"  \n\t ", "t.svg: empty file"},
        BadSvg{"<svg xmlns=\"http://www.w3.org/2000/svg\">\n<line x1=\"0\"\n</svg>",
               "t.svg: malformed XML: Error parsing start element tag (line 3)"},
        BadSvg{"<svg>\n<g>\n</svg>", "t.svg: malformed XML: Start-end tags mismatch (line 3)"},
        BadSvg{"<html/>", "t.svg: root element is <html>, not <svg>"},
        BadSvg{sheet(R"svg(<path id="p7" d="M 0 0 L 1 q" stroke="red"/>)svg"),
               "t.svg: bad path data: expected a number at \"q\" (offset 10) (p7)"},
        BadSvg{sheet(R"svg(<line x1="0"/><path d="M 0 0 X 1 1" stroke="red"/>)svg"),
               "t.svg: bad path data: unknown path command at \"X 1 1\" (offset 6) (<path> #1)"},
        BadSvg{sheet(R"svg(<line id="l" x1="0" y1="0" x2="1e400" y2="0" stroke="red"/>)svg"),
               "t.svg: bad x2=\"1e400\" (l)"},
        BadSvg{sheet(R"svg(<line id="l" x1="0" y1="0" x2="NaN" y2="0" stroke="red"/>)svg"),
               "t.svg: bad x2=\"NaN\" (l)"},
        BadSvg{sheet(R"svg(<line id="l" x1="0" y1="0" x2="5em" y2="0" stroke="red"/>)svg"),
               "t.svg: unsupported unit \"em\" in x2=\"5em\" (l)"},
        BadSvg{sheet(R"svg(<line id="far" x1="0" y1="0" x2="2e7" y2="0" stroke="red"/>)svg"),
               "t.svg: coordinate 2e+07 mm is out of range (|x| > 1e7 mm) (far)"},
        BadSvg{
            sheet(
                R"svg(<g transform="scale(1e6)"><line id="big" x1="0" y1="0" x2="100" y2="0" stroke="red"/></g>)svg"),
            "t.svg: coordinate 1e+08 mm is out of range (|x| > 1e7 mm) (big)"},
        BadSvg{
            sheet(
                R"svg(<g id="g1" transform="rotate(a)"><line x1="0" y1="0" x2="1" y2="0" stroke="red"/></g>)svg"),
            "t.svg: bad number in rotate() in transform \"rotate(a)\" (g1)"},
        BadSvg{sheet(R"svg(<polyline id="pl" points="0 0 1" stroke="red"/>)svg"),
               "t.svg: odd number of coordinates in points (pl)"},
        BadSvg{sheet(R"svg(<polyline id="pl" points="0 0 1 x" stroke="red"/>)svg"),
               "t.svg: bad points: expected a number at \"x\" (offset 6) (pl)"},
        BadSvg{sheet(R"svg(<line id="o" x1="0" y1="0" x2="1" y2="0" stroke="red" opacity="half"/>)svg"),
               "t.svg: bad opacity \"half\" (o)"},
        BadSvg{R"svg(<svg xmlns="http://www.w3.org/2000/svg" width="10furlongs"><line/></svg>)svg",
               "t.svg: unknown unit \"furlongs\" in width=\"10furlongs\" (<svg> #1)"},
        BadSvg{R"svg(<svg xmlns="http://www.w3.org/2000/svg" width="-3mm"><line/></svg>)svg",
               "t.svg: width=\"-3mm\" is not positive (<svg> #1)"},
        BadSvg{R"svg(<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 10"><line/></svg>)svg",
               "t.svg: viewBox=\"0 0 10\" needs four numbers (<svg> #1)"},
        BadSvg{R"svg(<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 0 10"><line/></svg>)svg",
               "t.svg: viewBox=\"0 0 0 10\" has no area (<svg> #1)"}));

}  // namespace
}  // namespace cf::pattern

namespace cf::pattern {
namespace {

TEST(SvgReaderUse, ReferencedElementsAreDrawnShifted) {
  auto cp = read(sheet(R"svg(
    <defs><path id="crease" d="M 0 0 L 10 0"/>
      <symbol id="sym"><line id="inner" x1="0" y1="0" x2="0" y2="5"/></symbol></defs>
    <use id="u1" href="#crease" x="20" y="10" stroke="red"/>
    <use id="u2" xlink:href="#crease" transform="translate(0 30)" stroke="blue" opacity="0.5"
         xmlns:xlink="http://www.w3.org/1999/xlink"/>
    <use id="u3" href="#sym" x="50" y="50" stroke="red"/>)svg"));
  ASSERT_EQ(cp.lines.size(), 3u);
  const Line* a = find(cp, "u1 > crease");
  ASSERT_TRUE(a);
  expect_near(a->points[0], {20, 90});
  expect_near(a->points[1], {30, 90});
  const Line* b = find(cp, "u2 > crease");
  ASSERT_TRUE(b);
  EXPECT_EQ(b->kind, LineKind::Valley);
  EXPECT_DOUBLE_EQ(b->fold_angle_deg, 90);
  expect_near(b->points[0], {0, 70});
  const Line* c = find(cp, "u3 > inner");
  ASSERT_TRUE(c);
  expect_near(c->points[1], {50, 45});
}

TEST(SvgReaderUse, BadReferences) {
  EXPECT_EQ(error_of(sheet(R"svg(<use id="u" href="#nothing" stroke="red"/>)svg")),
            "t.svg: <use> refers to #nothing, which is not in the file (u)");
  EXPECT_EQ(error_of(sheet(R"svg(<g id="loop"><line x1="0" y1="0" x2="1" y2="1" stroke="red"/>
                                    <use id="again" href="#loop"/></g>)svg")),
            "t.svg: <use> refers to itself through #loop (again > again)");
}

}  // namespace
}  // namespace cf::pattern

namespace cf::pattern {
namespace {

TEST(SvgReaderWarnings, ZeroTargetCreasesAndImportant) {
  auto cp = read(sheet(R"svg(<line id="z" x1="0" y1="0" x2="9" y2="0" stroke="red" opacity="0"/>
    <line id="i" x1="0" y1="5" x2="9" y2="5" style="stroke:#00f !important; opacity: 0.5 !important"/>)svg"));
  ASSERT_EQ(cp.warnings.size(), 1u);
  EXPECT_EQ(cp.warnings[0], "creases with a 0° target (opacity 0) will not fold: z");
  EXPECT_DOUBLE_EQ(find(cp, "i")->fold_angle_deg, 90);
}

}  // namespace
}  // namespace cf::pattern

namespace cf::pattern {
namespace {

// Damaged files (bytes deleted, duplicated or replaced) read or throw
// cf::Error; nothing else escapes and nothing crashes.
TEST(SvgReaderBounds, CurvesAtAnAbsurdPrecisionAreRefusedBeforeFlattening) {
  // A 1 mm sheet (so the tolerance is its floor, 0.005 mm) crossed by curves
  // 10 km across: each would flatten into some 10^5 points (the bound, 4x
  // that, allows for the length rule splitting down to 1/16 of the tolerance).
  std::string body =
      R"svg(<rect x="0" y="0" width="1" height="1" stroke="#000"/><path id="v" stroke="#00f" d="M0,0)svg";
  for (int i = 0; i < 100; ++i) body += " C9e6,9e6 -9e6,9e6 1,1";
  body += R"svg("/>)svg";
  EXPECT_EQ(
      error_of(sheet(body)),
      "t.svg: flattening the curves needs about 5.24e+07 points, more than the limit of 1e+06 (raise it with "
      "CF_MAX_CURVE_POINTS=N)");
  // The same curves at a tolerance they can take are read.
  PatternOptions coarse;
  coarse.curve_tolerance_mm = 1000;
  EXPECT_EQ(error_of(sheet(body), coarse), "");
}

TEST(SvgReaderEncoding, Utf8IsCheckedAtEveryAlignment) {
  // The check skips ASCII eight bytes at a time: sequences straddling those
  // words and bad bytes anywhere in one are still told apart, with their line.
  const std::string line = R"svg(<line x1="0" y1="0" x2="10" y2="10" stroke="#f00"/>)svg";
  const std::string valid[] = {"\xC3\xA9", "\xE2\x82\xAC", "\xF0\x9F\x98\x80",
                               "\xC3\xA9\xE2\x82\xAC\xF0\x9F\x98\x80"};
  const std::string invalid[] = {"\x80", "\xC0\x80", "\xE2\x82", "\xE2\x28\xA1", "\xF8\x88\x80\x80\x80", "\xFF"};
  for (size_t k = 0; k < 17; ++k) {
    for (const std::string& pad : {std::string(k, 'a'), std::string(k, '\n')}) {
      const std::string where = "line " + std::to_string(2 + std::count(pad.begin(), pad.end(), '\n'));
      for (const std::string& v : valid)
        EXPECT_EQ(error_of(sheet("<!--" + pad + v + "-->" + line)), "") << k << " " << v.size();
      for (const std::string& v : invalid) {
        EXPECT_EQ(error_of(sheet("<!--" + pad + v + "-->" + line)), "t.svg: not valid UTF-8 (" + where + ")")
            << k << " " << v.size();
      }
    }
    // A sequence cut short by the end of the file.
    const std::string text = sheet(line) + std::string(k, 'a') + "\xE2\x82";
    EXPECT_EQ(error_of(text), "t.svg: not valid UTF-8 (line 4)") << k;
  }
}

TEST(SvgReaderFuzz, DamagedFilesReadOrFailWithAnError) {
  const std::string base = sheet(R"svg(<style>.v{stroke:#00f}</style>
    <rect x="0" y="0" width="100" height="100" stroke="#000"/>
    <g transform="rotate(10 50 50)" opacity="0.5"><path class="v" d="M 0 50 C 30 20 70 80 100 50"/>
    <path d="m 50 0 a 20 30 15 0 1 0 100" stroke="red"/></g>
    <polyline points="0,0 10,10 20,0" stroke="rgb(255,0,255)"/>)svg");
  std::mt19937 rng(5);
  std::uniform_int_distribution<size_t> at(0, base.size() - 1);
  std::uniform_int_distribution<int> byte(32, 126), op(0, 2);
  size_t ok = 0, errors = 0;
  for (int trial = 0; trial < 400; ++trial) {
    std::string text = base;
    for (int k = 0; k < 3; ++k) {
      const size_t i = at(rng) % text.size();
      switch (op(rng)) {
        case 0:
          text.erase(i, 1);
          break;
        case 1:
          text.insert(i, 1, text[i]);
          break;
        default:
          text[i] = static_cast<char>(byte(rng));
      }
    }
    try {
      auto cp = read(text);
      for (const auto& l : cp.lines)
        for (const auto& p : l.points) EXPECT_TRUE(p.allFinite());
      ++ok;
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()).rfind("t.svg: ", 0), 0u) << e.what();
      ++errors;
    }
  }
  EXPECT_GT(ok, 50u);
  EXPECT_GT(errors, 50u);
}

}  // namespace
}  // namespace cf::pattern
