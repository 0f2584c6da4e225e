#pragma once
// A FOLD file stores a curved crease as a chain of straight edges. Read one
// line per edge, a curve is many short straight creases: the mesher grades
// nothing for its curvature and the folder drives only the longest of them
// (--drive auto drives curved lines). Joined here, each chain is one
// polyline, as a drawing program's path is.

#include <array>
#include <vector>

#include "pattern/crease_pattern.h"

namespace cf::pattern {

/// lines: one per FOLD edge, each its two points, in edge order; ends: the
/// vertex indices of each; edge: its index in edges_vertices. Mountain and
/// valley edges that meet end to end at a vertex no other edge touches, with
/// the same assignment and fold angle, become one polyline (closed when the
/// chain is a loop), named by its edges ("edges_vertices[0-23]"), at the
/// place of its lowest edge. Every other line is kept as it was.
std::vector<Line> joined_edge_chains(std::vector<Line> lines, const std::vector<std::array<int, 2>>& ends,
                                     const std::vector<int>& edge);

}  // namespace cf::pattern
