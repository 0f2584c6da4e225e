#pragma once
// Moving free vertices to keep the local angle rule: a triangle's smallest
// angle is at least the bound, or, where one of its corners lies in a drawn
// wedge sharper than the bound, at least that wedge's angle.

#include <vector>

#include "mesh/sheet_triangulation.h"

namespace cf::mesh {

/// A triangle's local bound (radians) is `bound`, or the sharpest drawn
/// wedge (between consecutive constrained edges at a vertex) one of its
/// corners lies in. Moves the vertices of the triangles sharper than their local bound that
/// may move — those on no constrained edge (refinement's and the crease
/// splits'), and those refinement put inside a piece, along it — each to where
/// the worst triangle around it comes closest to its local bound, without
/// turning a triangle over or lengthening the longest edge around it; then
/// flips a free side of such a triangle where the two triangles it makes are
/// better (fewer short, or a less short worst, neither worse), never making
/// a triangle on two creases or from one crease to another, nor taking apart
/// one kept whole in a sharp wedge. In vertex and face order, a few sweeps:
/// the same input gives the same mesh. Returns how many vertices moved.
int smooth_sharp_triangles(Triangulation& tri, const std::vector<char>& is_crease, double bound);

}  // namespace cf::mesh
