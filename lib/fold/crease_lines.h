#pragma once
// The crease lines of a mesh.fold: its driven (M/V) edges grouped by the
// drawn line they came from (curvefold:edges_source / curvefold:sources), so
// options and reports can name a crease by its source id. A mesh.fold without
// those extras gets one line per chain of crease edges (split where other than
// two crease edges meet), named "chain N".

#include <string>
#include <vector>

#include "fold/fold_mesh.h"

namespace cf::fold {

struct CreaseLine {
  std::string id;          ///< the drawn line's source id ("pleat-mountain", "<path> #7", "chain 3"); the
                           ///< parts of one element drawn as several subpaths "mountains (part 2 of 3)"
  std::string element;     ///< the source id the parts of one element share ("mountains"); `--drive` takes either
  std::vector<int> edges;  ///< its driven mesh.fold edges, ascending
  double length_mm = 0;    ///< total rest length of those edges
  double target_deg = 0;   ///< signed target of its longest edge (valley +, mountain −)
  /// A flattened curve: somewhere two of its edges meet turning by more than
  /// kCurvedTurnMinDeg and less than kCurvedTurnMaxDeg (a polyline of straight
  /// pieces, such as a Miura zigzag, turns by more at its corners).
  bool curved = false;
  /// A line joined from pieces drawn end to end: the pieces' ids and elements
  /// ("<line> #7", "m4"), so `--drive` given one piece drives the line it is now part of; empty otherwise.
  std::vector<std::string> pieces;
};

/// Degrees: the turn between consecutive edges of a line that makes it curved (see CreaseLine::curved).
inline constexpr double kCurvedTurnMinDeg = 0.05, kCurvedTurnMaxDeg = 30;

/// Every crease line with at least one driven edge, in source order (chains:
/// in order of their lowest edge). Throws cf::Error naming the mesh when the
/// source extras are malformed.
std::vector<CreaseLine> crease_lines(const FoldMesh& mesh);

/// Per mesh edge (#E): the index of its crease line, -1 elsewhere.
std::vector<int> line_of_edges(const FoldMesh& mesh, const std::vector<CreaseLine>& lines);

}  // namespace cf::fold
