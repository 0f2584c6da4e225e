#pragma once
// Adobe Illustrator's px: it writes one px per point (72 per inch), while SVG
// and this reader take a px as 1/96 inch, so a size given in px reads at 3/4
// of what the designer drew.

#include <string>
#include <string_view>

namespace cf::pattern {

/// Whether Adobe Illustrator wrote the SVG text: its "Generator: Adobe
/// Illustrator" comment or its namespace (ns.adobe.com/AdobeIllustrator).
bool written_by_illustrator(std::string_view svg_text);

/// The warning for an Illustrator file whose root size is in px or not given:
/// the drawing's box as read (width_mm × height_mm, mm at 96 px per inch) and
/// as Illustrator shows it (4/3 of that), with the --width-mm that gives it.
std::string illustrator_px_warning(double width_mm, double height_mm);

}  // namespace cf::pattern
