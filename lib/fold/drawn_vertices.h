#pragma once
// The drawn vertices of a mesh.fold: the mesh vertices inside the sheet where
// three or more crease edges (M, V or U) meet, with the crease lines that
// meet there. Its degree counts crease edges, so a line passing straight
// through counts twice (its two halves fold independently in a rigid fold of
// the vertex, as at a generic degree-4 vertex). A vertex on the sheet's
// outline is not one: the panels around it do not close a loop, so a rigid
// fold leaves every crease there free. Private to lib/fold.

#include <utility>
#include <vector>

#include "fold/crease_lines.h"
#include "fold/fold_mesh.h"

namespace cf::fold {

struct DrawnVertex {
  int vertex = -1;  ///< the mesh vertex
  int degree = 0;   ///< crease edges meeting there (M, V or U with two faces)
  /// (index into the lines, how many of its edges meet here), ascending by index.
  std::vector<std::pair<int, int>> lines;
  /// The creases a rigid fold of the vertex leaves free to set: degree - 3.
  int free_creases() const { return degree - 3; }
};

/// Every drawn vertex, ascending by mesh vertex.
std::vector<DrawnVertex> drawn_vertices(const FoldMesh& mesh, const std::vector<CreaseLine>& lines);

}  // namespace cf::fold
