#pragma once
// The robustness demo of PriMo (the seed's Fig. 8): every free prism is given
// a random rotation and all are moved onto one point, a state as far from the
// rest shape as it gets; the solver then has to find the shape again.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "primo/rigid_motion.h"

namespace cf::deform {

/// A uniformly distributed random rotation per face (Shoemake's method on a
/// seeded 64-bit Mersenne twister, own float conversion so the numbers are
/// the same with any standard library), combined with the translation that
/// puts the face's rest centroid on the centre of V's bounding box. Faces with
/// scramble[f] == false get the identity and draw no numbers. V: #V by 3,
/// F: #F by 3, scramble: #F. Same seed, same motions, bit for bit.
std::vector<primo::RigidMotion> scrambled_motions(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F,
                                                  const std::vector<bool>& scramble, std::uint64_t seed);

}  // namespace cf::deform
