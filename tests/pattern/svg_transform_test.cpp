#include "pattern/svg_transform.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace cf::pattern {
namespace {

using Eigen::Vector2d;

void expect_maps(const Eigen::Affine2d& m, const Vector2d& from, const Vector2d& to) {
  const Vector2d got = m * from;
  EXPECT_LT((got - to).norm(), 1e-12) << got.transpose() << " vs " << to.transpose();
}

TEST(SvgTransform, EachFunction) {
  expect_maps(parse_transform(""), {3, 4}, {3, 4});
  expect_maps(parse_transform("translate(10)"), {1, 2}, {11, 2});
  expect_maps(parse_transform("translate(10, -5)"), {1, 2}, {11, -3});
  expect_maps(parse_transform("scale(2)"), {1, 2}, {2, 4});
  expect_maps(parse_transform("scale(2 3)"), {1, 2}, {2, 6});
  expect_maps(parse_transform("rotate(90)"), {1, 0}, {0, 1});  // y down: clockwise on screen
  expect_maps(parse_transform("rotate(90 10 10)"), {10, 10}, {10, 10});
  expect_maps(parse_transform("rotate(90 10 10)"), {11, 10}, {10, 11});
  expect_maps(parse_transform("rotate(180,5,0)"), {0, 0}, {10, 0});
  expect_maps(parse_transform("skewX(45)"), {0, 1}, {1, 1});
  expect_maps(parse_transform("skewY(45)"), {1, 0}, {1, 1});
  expect_maps(parse_transform("matrix(1 2 3 4 5 6)"), {1, 1}, {1 + 3 + 5, 2 + 4 + 6});
  expect_maps(parse_transform("matrix(1,2,3,4,5,6)"), {0, 0}, {5, 6});
}

// The CSS transform property (in <style> rules or style="") writes units
// and has functions of its own; SVG 2 allows both in the attribute too.
TEST(SvgTransform, CssUnitsAndFunctions) {
  expect_maps(parse_transform("none"), {3, 4}, {3, 4});
  expect_maps(parse_transform("translate(10px, -5px)"), {1, 2}, {11, -3});
  expect_maps(parse_transform("translate(1in)"), {0, 0}, {96, 0});
  expect_maps(parse_transform("translate(25.4mm, 2.54cm)"), {0, 0}, {96, 96});
  expect_maps(parse_transform("rotate(90deg)"), {1, 0}, {0, 1});
  expect_maps(parse_transform("rotate(0.25turn)"), {1, 0}, {0, 1});
  expect_maps(parse_transform("rotate(1.5707963267948966rad)"), {1, 0}, {0, 1});
  expect_maps(parse_transform("rotate(100grad)"), {1, 0}, {0, 1});
  expect_maps(parse_transform("translateX(5px) translateY(7px)"), {1, 2}, {6, 9});
  expect_maps(parse_transform("scaleX(2) scaleY(3)"), {1, 2}, {2, 6});
  expect_maps(parse_transform("skew(45deg)"), {0, 1}, {1, 1});
  expect_maps(parse_transform("skew(0deg, 45deg)"), {1, 0}, {1, 1});
}

TEST(SvgTransform, ListsComposeLeftToRight) {
  // "translate(10) scale(2)": scale first, then translate.
  expect_maps(parse_transform("translate(10) scale(2)"), {1, 1}, {12, 2});
  expect_maps(parse_transform("scale(2) translate(10)"), {1, 1}, {22, 2});
  expect_maps(parse_transform("translate(10),scale(2)"), {1, 1}, {12, 2});
  expect_maps(parse_transform("  rotate(90)translate(1 0)  "), {0, 0}, {0, 1});
  // The same as multiplying the matrices in order.
  const auto a = parse_transform("rotate(30) skewX(10) translate(3 4) scale(1.5 0.5)");
  const auto b = parse_transform("rotate(30)") * parse_transform("skewX(10)") * parse_transform("translate(3 4)") *
                 parse_transform("scale(1.5 0.5)");
  EXPECT_TRUE(a.matrix().isApprox(b.matrix(), 1e-14));
  // Compact numbers in arguments.
  expect_maps(parse_transform("translate(1.5.5)"), {0, 0}, {1.5, 0.5});
  expect_maps(parse_transform("translate(-1-2)"), {0, 0}, {-1, -2});
}

TEST(SvgTransform, Errors) {
  auto message = [](const char* t) -> std::string {
    try {
      parse_transform(t);
    } catch (const TransformError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(message("translate(1"), "bad number in translate() in transform \"translate(1\"");
  EXPECT_EQ(message("spin(3)"), "unknown transform function spin() in transform \"spin(3)\"");
  EXPECT_EQ(message("rotate(1 2)"), "rotate() with 2 arguments in transform \"rotate(1 2)\"");
  EXPECT_EQ(message("matrix(1 2 3)"), "matrix() with 3 arguments in transform \"matrix(1 2 3)\"");
  EXPECT_EQ(message("scale 2"), "expected a transform function in transform \"scale 2\"");
  EXPECT_EQ(message("translate(a)"), "bad number in translate() in transform \"translate(a)\"");
  EXPECT_EQ(message("translate(10%)"), "unsupported unit \"%\" in translate() in transform \"translate(10%)\"");
  EXPECT_EQ(message("rotate(3em)"), "unsupported unit \"em\" in rotate() in transform \"rotate(3em)\"");
  EXPECT_EQ(message("skewX(90)"), "");  // tan(90°) is huge but finite in doubles
}

}  // namespace
}  // namespace cf::pattern
