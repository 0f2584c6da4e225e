#include "fold/sheet_thickness.h"

#include "util/check.h"

namespace cf::fold {

double sheet_diagonal(const Eigen::MatrixX2d& flat) {
  CHECK_GT(flat.rows(), 0);
  return (flat.colwise().maxCoeff() - flat.colwise().minCoeff()).norm();
}

double sheet_half_height(const Eigen::MatrixX2d& flat, double requested) {
  return requested > 0 ? requested : kHalfHeightPerDiagonal * sheet_diagonal(flat);
}

}  // namespace cf::fold
