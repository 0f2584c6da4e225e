#include "fold/edge_caps.h"

#include <cmath>

namespace cf::fold {
namespace {

// Degrees: a hinge or spring edge more than this past the edge limit is
// capped (held at the limit by a stiff hinge); one within this below it at
// the start of a step starts the step capped.
constexpr double kCapTolerance = 0.01;
// Degrees: a spring edge more than this past flat against its assignment
// (a valley at a negative angle, a mountain at a positive one) is held
// toward flat (EdgeCaps::flat_held).
constexpr double kBranchTolerance = 0.01;
// Its weight, kBranchBarrierWeight, is far above bending (1) and the
// driving hinges, far below stretch (3e4 by default), so what pushes an
// edge through flat (the panels and hinges around it) cannot, and the
// sheet does not stretch for it. Measured on rabbit-ear's crane-cp at 30°
// (5° steps): weight 1 (the driving hinges') left edges at -12.2° (9 lines
// with means past flat), 30 at -0.86°, 3e4 at -1.37° (0 lines either way,
// strain max 0.098% / 0.097%). Held so, crane-cp's base, which no state
// folds with every line on its schedule (all springs at weight 1: strain
// 0.42%), strains 0.098% where its flips strained it 0.021%.

}  // namespace

EdgeCaps::EdgeCaps(const CreaseUnits& units, const FoldOptions& options)
    : m_units(units),
      m_edge_limit_deg(options.edge_limit_deg),
      m_hinged(options.creases == CreaseModel::kHinged),
      m_capped(units.creases.size(), false),
      m_flat_held(units.creases.size(), false) {}

// Every hinge or spring at the edge limit (within kCapTolerance) or past it
// in the state the last step ended in. Only that state decides, so a
// resumed run caps the same edges.
void EdgeCaps::start(const std::vector<double>& angles) {
  for (size_t i = 0; i < m_units.creases.size(); ++i) {
    m_capped[i] = !m_units.creases[i].rigid && std::abs(angles[i]) >= m_edge_limit_deg - kCapTolerance;
    m_flat_held[i] = wrong_way(i, angles[i]);
  }
}

// Whether units.creases[i], a spring, is more than kBranchTolerance past
// flat against its assignment at `angle_deg`.
bool EdgeCaps::wrong_way(size_t i, double angle_deg) const {
  const DrivenCrease& c = m_units.creases[i];
  if (c.rigid || c.driving || !m_hinged || c.target_deg == 0) return false;
  return (c.target_deg < 0 ? -angle_deg : angle_deg) < -kBranchTolerance;
}

// Caps every hinge or spring more than kCapTolerance past the edge limit.
// Also holds every spring edge newly past flat against its assignment
// toward flat (flat_held).
bool EdgeCaps::add(const std::vector<double>& angles) {
  bool added = false;
  for (size_t i = 0; i < m_units.creases.size(); ++i) {
    if (!m_capped[i] && past_limit(i, angles[i])) m_capped[i] = added = true;
    if (!m_flat_held[i] && wrong_way(i, angles[i])) m_flat_held[i] = added = true;
  }
  return added;
}

bool EdgeCaps::settled(const std::vector<double>& angles) const {
  for (size_t i = 0; i < m_units.creases.size(); ++i)
    if ((!m_capped[i] && past_limit(i, angles[i])) || (!m_flat_held[i] && wrong_way(i, angles[i]))) return false;
  return true;
}

// Whether units.creases[i], a hinge or spring, is more than kCapTolerance past the edge limit at `angle_deg`.
bool EdgeCaps::past_limit(size_t i, double angle_deg) const {
  return !m_units.creases[i].rigid && std::abs(angle_deg) > m_edge_limit_deg + kCapTolerance;
}

}  // namespace cf::fold
