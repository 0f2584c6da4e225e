#pragma once
// The units' rigid motions on a solver, as a finished step leaves them (the
// state between steps that state.json stores). Private to lib/fold.

#include <vector>

#include "primo/primo_solver.h"
#include "primo/rigid_motion.h"

namespace cf::fold {

/// The motion of every unit of `solver`, by unit index.
std::vector<primo::RigidMotion> motions_of(const primo::PrimoSolver& solver);

/// Sets every unit of `solver` to its entry of `motions` (one per unit).
void set_unit_motions(primo::PrimoSolver& solver, const std::vector<primo::RigidMotion>& motions);

/// Poses every unit that is not fixed at its entry of `motions` (a finished
/// step's state).
void set_free_motions(primo::PrimoSolver& solver, const std::vector<primo::RigidMotion>& motions);

}  // namespace cf::fold
