#pragma once
// Private to lib/mesh: crease ends left a little further from a line than the
// snapping reaches, named so the drawing can be fixed.

#include <string>
#include <vector>

#include "mesh/sheet_triangulation.h"
#include "pattern/crease_pattern.h"

namespace cf::mesh {

struct ShortEnds {
  std::vector<std::string> warnings;
  std::vector<int> stub_pieces;  ///< pieces of `pieces` past a line a crease ran past (ascending)
};

/// The warnings for crease ends (a crease piece's point no other piece ends
/// at) lying more than `snap` mm but at most 3 × `snap` from a piece of
/// another line of `pieces` (the kept ones, inside the sheet): "N crease
/// end(s) stop short of a line by more than the snap distance (…): m1 (0.25 mm
/// short of outer), …". Such an end stays apart from the line, and the strip
/// of paper between holds the fold there (a pleat drawn 0.15–0.3 mm short of
/// the edge folds nothing; comet.svg draws 13 curve ends, the five named 0.45 mm short
/// of the curves they run into). An end whose own line meets that line within
/// the reach has crossed it and run on: those are named in a second warning
/// ("… run past a line they meet …: m1 (0.0476 mm past curve)"), and the
/// stub's pieces are returned, to be dropped from the mesh: as a crease the
/// stub folds with its line and bends the paper at its end, and kept as a
/// flat line it leaves a hair-short edge at the crossing (a 20 mm sheet at
/// 90°: 0.42% strain as a crease, 0.31% flat, 0.031% drawn without them).
ShortEnds short_ends(const pattern::CreasePattern& pat, const SheetPieces& pieces, double snap);

}  // namespace cf::mesh
