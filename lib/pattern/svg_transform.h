#pragma once
// The SVG transform attribute and the CSS transform property: a list of
// matrix, translate, scale, rotate (with optional centre), skewX and skewY,
// and CSS's translateX/Y, scaleX/Y and skew, composed left to right as SVG
// says (the rightmost acts on the coordinates first). Numbers may carry
// units (px, mm, cm, in, pt, pc; deg, rad, grad, turn), as CSS writes them.

#include <Eigen/Geometry>
#include <stdexcept>
#include <string_view>

namespace cf::pattern {

/// Thrown for a malformed transform list; what() names the bad part.
class TransformError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The affine map of a transform attribute ("" gives the identity).
Eigen::Affine2d parse_transform(std::string_view text);

}  // namespace cf::pattern
