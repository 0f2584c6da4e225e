#include "pattern/svg_style.h"

#include <gtest/gtest.h>

namespace cf::pattern {
namespace {

TEST(SvgStyle, Declarations) {
  auto d = parse_declarations(" stroke : #f00 ;Stroke-Opacity:0.5; fill:none;; bogus ");
  EXPECT_EQ(d.size(), 3u);
  EXPECT_EQ(d["stroke"], "#f00");
  EXPECT_EQ(d["stroke-opacity"], "0.5");
  EXPECT_EQ(d["fill"], "none");
  EXPECT_EQ(parse_declarations("stroke:red;stroke:blue")["stroke"], "blue");  // later wins
}

TEST(SvgStyle, IllustratorClassRules) {
  StyleSheet s;
  s.add(R"css(
	.st0{fill:none;stroke:#FF0000;stroke-width:0.5;}
	.st1{fill:none;stroke:#0000FF;stroke-opacity:5.564500e-02;}
  )css");
  EXPECT_EQ(s.matching("path", "", {"st0"})["stroke"], "#FF0000");
  EXPECT_EQ(s.matching("path", "", {"st1"})["stroke-opacity"], "5.564500e-02");
  EXPECT_TRUE(s.matching("path", "", {"st2"}).empty());
  EXPECT_TRUE(s.skipped.empty());
}

TEST(SvgStyle, CommaListsAndCompounds) {
  StyleSheet s;
  s.add(
      ".cls-1, .cls-2 { stroke: #00f } line.cls-3{stroke:red} #only{stroke:lime} "
      "*{stroke-opacity:0.5}");
  EXPECT_EQ(s.matching("path", "", {"cls-1"})["stroke"], "#00f");
  EXPECT_EQ(s.matching("path", "", {"x", "cls-2"})["stroke"], "#00f");
  EXPECT_EQ(s.matching("line", "", {"cls-3"})["stroke"], "red");
  EXPECT_TRUE(s.matching("path", "", {"cls-3"}).count("stroke") == 0);
  EXPECT_EQ(s.matching("path", "only", {})["stroke"], "lime");
  EXPECT_EQ(s.matching("circle", "", {})["stroke-opacity"], "0.5");
}

TEST(SvgStyle, SpecificityThenOrder) {
  StyleSheet s;
  s.add("#a{stroke:red} .c{stroke:blue} path{stroke:black} .c{stroke:yellow} path.c{stroke:magenta}");
  EXPECT_EQ(s.matching("path", "a", {"c"})["stroke"], "red");     // id beats classes
  EXPECT_EQ(s.matching("path", "", {"c"})["stroke"], "magenta");  // class + type beats class
  EXPECT_EQ(s.matching("line", "", {"c"})["stroke"], "yellow");   // same specificity: later wins
  EXPECT_EQ(s.matching("path", "", {})["stroke"], "black");
}

TEST(SvgStyle, CommentsAtRulesAndUnsupportedSelectors) {
  StyleSheet s;
  s.add(R"css(<!-- /* .st0{stroke:green} */ .st0{stroke:red}
    @media print { .st0 { stroke: blue } }
    @import url(x.css);
    g .st1 { stroke: blue } .st2:hover{stroke:blue} .st3 {stroke: #0f0} -->)css");
  EXPECT_EQ(s.matching("path", "", {"st0"})["stroke"], "red");
  EXPECT_TRUE(s.matching("path", "", {"st1"}).empty());
  EXPECT_TRUE(s.matching("path", "", {"st2"}).empty());
  EXPECT_EQ(s.matching("path", "", {"st3"})["stroke"], "#0f0");
  ASSERT_EQ(s.skipped.size(), 3u);
  EXPECT_EQ(s.skipped[0], "@media print");
  EXPECT_EQ(s.skipped[1], "g .st1");
  EXPECT_EQ(s.skipped[2], ".st2:hover");
}

}  // namespace
}  // namespace cf::pattern
