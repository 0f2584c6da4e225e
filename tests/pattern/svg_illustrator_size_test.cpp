#include "pattern/svg_illustrator_size.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <string>

#include "pattern/svg_reader.h"

namespace cf::pattern {
namespace {

// A 150 mm square as Illustrator exports it: 425.2 pt written as px, a red
// diagonal inside. `size` goes on the root (Illustrator's "responsive" export
// leaves it out), `head` before it.
std::string illustrator_square(const std::string& size, const std::string& head =
                                                            "<!-- Generator: Adobe Illustrator 27.5.0, SVG Export "
                                                            "Plug-In . SVG Version: 6.00 Build 0)  -->\n") {
  return "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n" + head +
         "<svg version=\"1.1\" id=\"Layer_1\" xmlns=\"http://www.w3.org/2000/svg\" x=\"0px\" y=\"0px\"" + size +
         " viewBox=\"0 0 425.2 425.2\" xml:space=\"preserve\">\n"
         "<style type=\"text/css\">.st0{fill:none;stroke:#000000;} .st1{fill:none;stroke:#FF0000;}</style>\n"
         "<rect class=\"st0\" width=\"425.2\" height=\"425.2\"/>\n"
         "<line class=\"st1\" x1=\"0\" y1=\"0\" x2=\"425.2\" y2=\"425.2\"/>\n</svg>\n";
}

std::vector<std::string> illustrator_warnings(const CreasePattern& cp) {
  std::vector<std::string> w;
  std::copy_if(cp.warnings.begin(), cp.warnings.end(), std::back_inserter(w),
               [](const std::string& s) { return s.find("Adobe Illustrator") != std::string::npos; });
  return w;
}

double width_mm(const CreasePattern& cp) {
  Eigen::AlignedBox2d box;
  for (const auto& l : cp.lines)
    for (const auto& p : l.points) box.extend(p);
  return box.sizes().x();
}

TEST(SvgIllustratorSize, PxSizeIsNamedWithTheWidthThatGivesIllustratorsSize) {
  for (const std::string size : {" width=\"425.2px\" height=\"425.2px\"", ""}) {
    const CreasePattern cp = read_svg(illustrator_square(size), "ai.svg", {});
    EXPECT_NEAR(width_mm(cp), 112.5, 0.01);  // 425.2 px at 96 per inch: read as SVG says
    const auto w = illustrator_warnings(cp);
    ASSERT_EQ(w.size(), 1u) << size;
    EXPECT_NE(w[0].find("112.5 × 112.5 mm, 3/4 of the 150 × 150 mm Illustrator shows; give --width-mm 150"),
              std::string::npos)
        << w[0];
    // The suggested option gives the drawn size, and no warning.
    PatternOptions o;
    o.width_mm = 150;
    const CreasePattern scaled = read_svg(illustrator_square(size), "ai.svg", o);
    EXPECT_NEAR(width_mm(scaled), 150, 1e-9);
    EXPECT_TRUE(illustrator_warnings(scaled).empty());
  }
}

TEST(SvgIllustratorSize, NamespaceAloneMarksIllustrator) {
  const std::string text = illustrator_square(" xmlns:i=\"http://ns.adobe.com/AdobeIllustrator/10.0/\"", "");
  EXPECT_TRUE(written_by_illustrator(text));
  EXPECT_EQ(illustrator_warnings(read_svg(text, "ai.svg", {})).size(), 1u);
}

TEST(SvgIllustratorSize, NoWarningForAbsoluteUnitsOrOtherTools) {
  // Illustrator with a size in mm (its viewBox maps onto it): no ambiguity.
  const CreasePattern mm = read_svg(illustrator_square(" width=\"150mm\" height=\"150mm\""), "ai.svg", {});
  EXPECT_NEAR(width_mm(mm), 150, 1e-9);
  EXPECT_TRUE(illustrator_warnings(mm).empty());
  // The same px file from another tool: px are CSS px.
  const std::string other = illustrator_square(" width=\"425.2px\" height=\"425.2px\"", "<!-- hand made -->\n");
  EXPECT_FALSE(written_by_illustrator(other));
  const CreasePattern cp = read_svg(other, "other.svg", {});
  EXPECT_NEAR(width_mm(cp), 112.5, 0.01);
  EXPECT_TRUE(illustrator_warnings(cp).empty());
  // A comment naming Illustrator inside the drawing is not its generator line.
  EXPECT_FALSE(written_by_illustrator("<svg><!-- Generator: Adobe Illustrator --></svg>"));
}

}  // namespace
}  // namespace cf::pattern
