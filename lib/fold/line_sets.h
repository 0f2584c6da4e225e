#pragma once
// The linked sets of crease lines: lines that fold as one mechanism because
// the panels between them close a loop. Two lines are linked when crease
// edges of both (M, V or U, with two faces) meet at a mesh vertex off the
// sheet's outer outline: a drawn vertex, a crossing, or one line ending on
// another. Every vertex of a hole's outline (a boundary loop the sheet lies
// outside of: a hole, or the outer side of a closed cut) counts as one
// vertex, because the panels around a hole close a loop as those around a
// drawn vertex do (a waterbomb with its centre cut out folds as the waterbomb
// does). A vertex on the sheet's outer outline links nothing: the panels
// there close no loop. Lines of different sets are not tied by any rigid
// fold, so a driver in one set does not fold another. Private to lib/fold.

#include <vector>

#include "fold/crease_lines.h"
#include "fold/fold_mesh.h"

namespace cf::fold {

/// Per line: the index of its linked set, numbered 0, 1, ... in order of the
/// sets' first line.
std::vector<int> linked_line_sets(const FoldMesh& mesh, const std::vector<CreaseLine>& lines);

}  // namespace cf::fold
