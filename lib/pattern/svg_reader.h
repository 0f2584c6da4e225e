#pragma once
// Crease patterns drawn in SVG with Origami Simulator's conventions: stroke
// colour gives the assignment, opacity × stroke-opacity × 180° the target
// angle. Output in mm with y up.

#include <string>

#include "pattern/crease_pattern.h"
#include "pattern/read_pattern.h"

namespace cf::pattern {

/// Reads SVG text; `name` is the file named in errors and stored in the
/// result. Throws cf::Error "name: what (element)" for bad input.
CreasePattern read_svg(const std::string& text, const std::string& name, const PatternOptions& options);

/// Curve tolerance (mm) used when the options give none: 2.5e-4 of the
/// diagonal of the drawing's bounding box, clamped to [0.005, 0.25] mm.
double default_curve_tolerance(double bbox_diagonal_mm);

}  // namespace cf::pattern
