#include "primo/bilinear_energy.h"

#include <cstdlib>

namespace cf::primo {

double bilinear_patch_energy(const PatchCorners& d) {
  // 2^-(|k−m|+|l−n|) / 9: 1/9 same corner, 1/18 one index differs, 1/36 both.
  double e = 0;
  for (int k = 0; k < 2; ++k)
    for (int l = 0; l < 2; ++l)
      for (int m = 0; m < 2; ++m)
        for (int n = 0; n < 2; ++n) {
          const int steps = std::abs(k - m) + std::abs(l - n);
          e += d[k][l].dot(d[m][n]) / (9.0 * double(1 << steps));
        }
  return e;
}

double linear_segment_energy(const Eigen::Vector3d& d0, const Eigen::Vector3d& d1) {
  return (d0.squaredNorm() + d1.squaredNorm()) / 3.0 + d0.dot(d1) / 3.0;
}

}  // namespace cf::primo
