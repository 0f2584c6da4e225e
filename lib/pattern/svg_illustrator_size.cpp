#include "pattern/svg_illustrator_size.h"

#include <cmath>

#include "util/number_format.h"

namespace cf::pattern {

namespace {

// mm to 0.1 mm, as a designer reads a sheet's size.
std::string mm(double x) { return format_number(std::round(x * 10) / 10); }

}  // namespace

bool written_by_illustrator(std::string_view svg_text) {
  // The comment comes before the root element; the namespace is on it.
  const std::string_view head = svg_text.substr(0, svg_text.find("<svg"));
  if (head.find("Generator: Adobe Illustrator") != std::string_view::npos) return true;
  const size_t root = svg_text.find("<svg");
  if (root == std::string_view::npos) return false;
  const std::string_view tag = svg_text.substr(root, svg_text.find('>', root) - root);
  return tag.find("ns.adobe.com/AdobeIllustrator") != std::string_view::npos;
}

std::string illustrator_px_warning(double width_mm, double height_mm) {
  constexpr double kPxPerPt = 96.0 / 72.0;
  return "written by Adobe Illustrator, whose px are points (72 per inch), with its size in px or not given: "
         "read at 96 px per inch the drawing is " +
         mm(width_mm) + " × " + mm(height_mm) + " mm, 3/4 of the " + mm(width_mm * kPxPerPt) + " × " +
         mm(height_mm * kPxPerPt) + " mm Illustrator shows; give --width-mm " + mm(width_mm * kPxPerPt) +
         " for that size";
}

}  // namespace cf::pattern
