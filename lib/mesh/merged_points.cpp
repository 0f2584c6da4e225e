// cleaned_soup's first rule: points within the merge tolerance become one.
#include "mesh/soup_cleaning.h"

#include "util/disjoint_sets.h"

namespace cf::mesh::cleaning {

// Merge points within the tolerance of an earlier kept point, greedily in
// document order. Not transitively: creases converging on a spine would
// otherwise chain into one cluster far wider than the tolerance.
// Returns each point's representative; `changed` is set when one moved.
std::vector<int> merged_points(const std::vector<Eigen::Vector2d>& raw, double tolerance, bool& changed,
                               std::vector<int>& moved_points) {
  DisjointSets uf(raw.size());  // representatives: the earliest point
  Grid grid(tolerance);
  for (size_t i = 0; i < raw.size(); ++i) {
    int rep = -1;
    double best = INFINITY;
    grid.near(raw[i], tolerance, [&](int j) {
      const double d = (raw[i] - raw[j]).norm();
      if (d <= tolerance && (d < best || (d == best && j < rep))) rep = j, best = d;
    });
    if (rep < 0) {
      grid.add_box(raw[i], raw[i], static_cast<int>(i));
    } else {
      if (raw[i] != raw[rep]) changed = true, moved_points.push_back(static_cast<int>(i));
      uf.unite(static_cast<int>(i), rep);  // rep < i: only representatives enter the grid
    }
  }
  std::vector<int> rep(raw.size());
  for (size_t i = 0; i < raw.size(); ++i) rep[i] = uf.find(static_cast<int>(i));
  return rep;
}

}  // namespace cf::mesh::cleaning
