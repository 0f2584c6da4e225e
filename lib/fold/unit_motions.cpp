#include "fold/unit_motions.h"

#include <cstddef>

namespace cf::fold {

std::vector<primo::RigidMotion> motions_of(const primo::PrimoSolver& solver) {
  std::vector<primo::RigidMotion> out;
  out.reserve(static_cast<size_t>(solver.num_units()));
  for (int u = 0; u < solver.num_units(); ++u) out.push_back(solver.motion(u));
  return out;
}

void set_unit_motions(primo::PrimoSolver& solver, const std::vector<primo::RigidMotion>& motions) {
  for (int u = 0; u < solver.num_units(); ++u) solver.set_motion(u, motions[static_cast<size_t>(u)]);
}

void set_free_motions(primo::PrimoSolver& solver, const std::vector<primo::RigidMotion>& motions) {
  for (int u = 0; u < solver.num_units(); ++u)
    if (!solver.is_fixed(u)) solver.set_motion(u, motions[static_cast<size_t>(u)]);
}

}  // namespace cf::fold
