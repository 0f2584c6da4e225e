#pragma once
// FoldOptions::drive "free": driving lines chosen so that no drawn vertex is
// over-constrained. A rigid fold of a drawn vertex of degree d leaves d - 3
// of its crease angles free to set (drawn_vertices.h); a vertex held by more
// driving creases than that can follow the schedule only by stretching or
// bending the paper around it. The candidates are the lines drive "auto"
// takes (every curved line, the longest straight one and the longest of each
// linked set without those; driving every straight line too was measured
// worse: shell6, no drawn vertex, 0.34% max strain at 45° against 0.08%).
// They are taken longest first; one drives unless it would give some drawn
// vertex it meets more than d - 3 driving creases (a line passing straight
// through counts twice). In a linked set (line_sets.h) whose every candidate
// over-constrains some vertex on its own, the set's longest candidate drives
// anyway (a fold needs a driver, and no other set's driver reaches it) and
// the choice goes on around it. Every other line is a spring toward its
// schedule. Private to lib/fold.

#include <string>
#include <vector>

#include "fold/crease_lines.h"
#include "fold/fold_mesh.h"

namespace cf::fold {

struct DriveChoice {
  std::vector<bool> driving;     ///< per line
  std::vector<std::string> why;  ///< per line: why it drives or not (report.json's drive_reason)
};

/// candidates: per line, may it drive; set_of: per line, its linked set (linked_line_sets).
DriveChoice free_drive(const FoldMesh& mesh, const std::vector<CreaseLine>& lines,
                       const std::vector<bool>& candidates, const std::vector<int>& set_of);

}  // namespace cf::fold
