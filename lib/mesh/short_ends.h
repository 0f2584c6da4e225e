#pragma once
// Private to lib/mesh: crease ends left a little further from a line than the
// snapping reaches, named so the drawing can be fixed.

#include <string>

#include "mesh/sheet_triangulation.h"
#include "pattern/crease_pattern.h"

namespace cf::mesh {

/// The warning for crease ends (a crease piece's point no other piece ends
/// at) lying more than `snap` mm but at most 3 × `snap` from a piece of
/// another line of `pieces` (the kept ones, inside the sheet): "N crease
/// end(s) stop short of a line by more than the snap distance (…): m1 (0.25 mm
/// short of outer), …". Such an end stays apart from the line, and the strip
/// of paper between holds the fold there (a pleat drawn 0.15–0.3 mm short of
/// the edge folds nothing; comet.svg draws 13 curve ends, the five named 0.45 mm short
/// of the curves they run into). Empty when there is none.
std::string short_ends_warning(const pattern::CreasePattern& pat, const SheetPieces& pieces, double snap);

}  // namespace cf::mesh
