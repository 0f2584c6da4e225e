#include "primo/secant_history.h"

#include <cmath>
#include <vector>

namespace cf::primo {

bool SecantHistory::add(const Eigen::VectorXd& s, const Eigen::VectorXd& y) {
  if (memory_ <= 0) return false;
  const double sy = s.dot(y);
  if (!(sy > 1e-12 * s.norm() * y.norm()) || !std::isfinite(sy)) return false;
  if (int(pairs_.size()) == memory_) pairs_.pop_front();
  pairs_.push_back({s, y, 1 / sy});
  return true;
}

// Nocedal & Wright, Algorithm 7.4, with H0 = h0 instead of a scaled identity.
Eigen::VectorXd SecantHistory::apply(const Eigen::VectorXd& g,
                                     const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& h0) const {
  Eigen::VectorXd q = g;
  std::vector<double> alpha(pairs_.size());
  for (size_t i = pairs_.size(); i-- > 0;) {
    alpha[i] = pairs_[i].rho * pairs_[i].s.dot(q);
    q -= alpha[i] * pairs_[i].y;
  }
  Eigen::VectorXd r = h0(q);
  for (size_t i = 0; i < pairs_.size(); ++i) {
    const double beta = pairs_[i].rho * pairs_[i].y.dot(r);
    r += (alpha[i] - beta) * pairs_[i].s;
  }
  return r;
}

}  // namespace cf::primo
