#pragma once
// The holds a step adds on single crease edges (hinged model): the edge
// caps (no hinge or spring edge folds past FoldOptions::edge_limit_deg) and
// the branch barrier (no spring crosses flat to the wrong branch). Private
// to lib/fold.

#include <cstddef>
#include <vector>

#include "fold/crease_units.h"
#include "fold/fold_sequence.h"

namespace cf::fold {

/// Which units.creases entries a step holds at the edge limit, and which
/// springs it holds toward flat; decided at the start of a step and after
/// each of its solves.
class EdgeCaps {
 public:
  /// `units` must outlive this.
  EdgeCaps(const CreaseUnits& units, const FoldOptions& options);

  /// The holds a step starts with, from `angles` (signed degrees per
  /// units.creases entry) in the state the last step ended in.
  void start(const std::vector<double>& angles);
  /// Adds the holds `angles` (after a solve) call for; returns whether any was added.
  bool add(const std::vector<double>& angles);
  /// Whether `angles` call for no hold beyond those held (add would add none).
  bool settled(const std::vector<double>& angles) const;

  /// units.creases[i] is held at ±edge limit by a hinge as stiff as stretch.
  bool capped(size_t i) const { return m_capped[i]; }
  /// units.creases[i], a spring, is held toward flat by a hinge of kBranchBarrierWeight.
  bool flat_held(size_t i) const { return m_flat_held[i]; }

 private:
  bool wrong_way(size_t i, double angle_deg) const;
  bool past_limit(size_t i, double angle_deg) const;

  const CreaseUnits& m_units;
  double m_edge_limit_deg;
  bool m_hinged;
  // Per units.creases entry: held at ±edge limit by a stiff hinge because it
  // passed the limit (hinges and springs only; rigid pairs never pass it).
  std::vector<bool> m_capped;
  // Per units.creases entry (springs only): past flat against its
  // assignment, so held toward flat by a hinge of kBranchBarrierWeight
  // instead of its spring. A spring of 1e-4 has no say once the sheet turns
  // its edge through flat, and the sheet then folds it the other way
  // (rabbit-ear's crane-cp: lines at -22.7° against +30°). A one-sided
  // barrier: only an edge on the wrong side is held, and only back to flat,
  // so where the sheet cannot keep it on its branch it lags near flat
  // instead of flipping; once the sheet turns it back onto its branch it
  // starts the next step on its spring again (start).
  std::vector<bool> m_flat_held;
};

}  // namespace cf::fold
