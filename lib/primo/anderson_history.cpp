#include "primo/anderson_history.h"

#include <Eigen/Cholesky>
#include <cmath>
#include <vector>

namespace cf::primo {

bool AndersonHistory::add(const Eigen::VectorXd& dx, const Eigen::VectorXd& df) {
  if (memory_ <= 0) return false;
  if (!(df.squaredNorm() > 0) || !dx.allFinite() || !df.allFinite()) return false;
  if (int(columns_.size()) == memory_) columns_.pop_front();
  columns_.push_back({dx, df});
  return true;
}

Eigen::VectorXd AndersonHistory::step(const Eigen::VectorXd& f,
                                      const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& weight) const {
  const int m = size();
  if (m == 0) return f;
  // Normal equations in the W inner product: G γ = b, G = ΔFᵀ W ΔF, b = ΔFᵀ W f.
  std::vector<Eigen::VectorXd> Wdf;
  Wdf.reserve(size_t(m));
  for (const Column& c : columns_) Wdf.push_back(weight(c.df));
  Eigen::MatrixXd G(m, m);
  Eigen::VectorXd b(m);
  for (int i = 0; i < m; ++i) {
    b(i) = Wdf[size_t(i)].dot(f);
    for (int j = 0; j <= i; ++j) G(i, j) = G(j, i) = Wdf[size_t(i)].dot(columns_[size_t(j)].df);
  }
  // A relative ridge of 1e-10 of the largest diagonal keeps nearly parallel
  // columns from producing huge, cancelling coefficients.
  const double ridge = 1e-10 * G.diagonal().maxCoeff();
  G.diagonal().array() += ridge;
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(G);
  if (ldlt.info() != Eigen::Success || !ldlt.isPositive()) return f;
  const Eigen::VectorXd gamma = ldlt.solve(b);
  if (!gamma.allFinite()) return f;
  Eigen::VectorXd d = f;
  for (int i = 0; i < m; ++i) d -= gamma(i) * (columns_[size_t(i)].dx + columns_[size_t(i)].df);
  return d;
}

void AndersonHistory::transform(const std::function<void(Eigen::VectorXd&)>& fn) {
  for (Column& c : columns_) {
    fn(c.dx);
    fn(c.df);
  }
}

}  // namespace cf::primo
