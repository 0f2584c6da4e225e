#include "fold/fold_metrics.h"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "util/check.h"

namespace cf::fold {
namespace {
// max that keeps the first NaN it sees, so a non-finite figure is reported, not hidden.
bool raise_max(double& m, double x) {
  if (std::isnan(m) || x <= m) return false;
  m = x;
  return true;
}
}  // namespace

int third_vertex(const Eigen::MatrixX3i& F, int f, int p, int q) {
  for (int k = 0; k < 3; ++k)
    if (F(f, k) != p && F(f, k) != q) return F(f, k);
  CHECK(false);
  return -1;
}

double fold_angle_deg(const Eigen::MatrixX3d& X, int p, int q, int ra, int rb) {
  const Eigen::Vector3d P = X.row(p), Q = X.row(q), A = X.row(ra), B = X.row(rb);
  const Eigen::Vector3d d = (Q - P).normalized();
  // Face a is (p, q, ra) counter-clockwise; face b holds q→p, so it is (q, p, rb).
  const Eigen::Vector3d na = (Q - P).cross(A - P).normalized();
  const Eigen::Vector3d nb = (P - Q).cross(B - Q).normalized();
  // Valley: n_a is n_b turned by +θ about p→q (face a rose by +θ/2, b by −θ/2).
  return std::atan2(nb.cross(na).dot(d), na.dot(nb)) * 180.0 / std::numbers::pi;
}

StepFigures step_figures(const FoldMesh& mesh, const CreaseUnits& units, const Eigen::MatrixX3d& X,
                         const Eigen::MatrixX3d& corners, const std::vector<double>& target_deg) {
  CHECK_EQ(target_deg.size(), units.creases.size());
  StepFigures s;
  double sum = 0;
  for (size_t i = 0; i < units.creases.size(); ++i) {
    const DrivenCrease& c = units.creases[i];
    const double measured = fold_angle_deg(X, c.p, c.q, third_vertex(mesh.F, c.face_a, c.p, c.q),
                                           third_vertex(mesh.F, c.face_b, c.p, c.q));
    s.crease_angle_deg.push_back(measured);
    double err = std::abs(measured - target_deg[i]);
    if (err > 180) err = 360 - err;  // angles wrap at ±180
    raise_max(s.crease_error_max_deg, err);
    sum += err;
  }
  s.crease_error_mean_deg = units.creases.empty() ? 0 : sum / static_cast<double>(units.creases.size());

  double mean_l0 = 0;
  for (Eigen::Index e = 0; e < mesh.E.rows(); ++e)
    mean_l0 += (mesh.V.row(mesh.E(e, 1)) - mesh.V.row(mesh.E(e, 0))).norm();
  if (mesh.E.rows() > 0) mean_l0 /= static_cast<double>(mesh.E.rows());
  double ssum = 0, gmax = 0;
  std::vector<double> vsum(static_cast<size_t>(mesh.V.rows()), 0.0);
  std::vector<int> vcount(static_cast<size_t>(mesh.V.rows()), 0);
  for (Eigen::Index e = 0; e < mesh.E.rows(); ++e) {
    const int p = mesh.E(e, 0), q = mesh.E(e, 1);
    const double l0 = (mesh.V.row(q) - mesh.V.row(p)).norm();
    const double l = (X.row(q) - X.row(p)).norm();
    const double strain = std::abs(l / l0 - 1);
    ssum += strain;
    for (int v : {p, q}) {
      vsum[static_cast<size_t>(v)] += strain;
      ++vcount[static_cast<size_t>(v)];
    }
    if (raise_max(s.strain_max, strain)) s.strain_max_edge = static_cast<int>(e);
    if (raise_max(s.guard_strain_max, std::abs(l - l0) / std::max(l0, mean_l0)))
      s.guard_strain_max_edge = static_cast<int>(e);
    const int a = mesh.edge_faces(e, 0), b = mesh.edge_faces(e, 1);
    if (a < 0 || b < 0) continue;
    for (int v : {p, q}) {
      int ka = -1, kb = -1;
      for (int k = 0; k < 3; ++k) {
        if (mesh.F(a, k) == v) ka = k;
        if (mesh.F(b, k) == v) kb = k;
      }
      const double g = (corners.row(a * 3 + ka) - corners.row(b * 3 + kb)).norm() / l0;
      raise_max(gmax, g);
    }
  }
  s.strain_mean = mesh.E.rows() ? ssum / static_cast<double>(mesh.E.rows()) : 0;
  s.gap_max = gmax;
  double vtotal = 0;
  int vn = 0;
  for (size_t v = 0; v < vsum.size(); ++v)
    if (vcount[v] > 0) {
      vtotal += vsum[v] / vcount[v];
      ++vn;
    }
  s.vertex_error_mean = vn ? vtotal / vn : 0;
  return s;
}

std::vector<LineFigures> line_figures(const FoldMesh& mesh, const CreaseUnits& units,
                                      const std::vector<CreaseLine>& lines,
                                      const std::vector<double>& measured_deg,
                                      const std::vector<double>& scheduled_deg) {
  CHECK_EQ(measured_deg.size(), units.creases.size());
  CHECK_EQ(scheduled_deg.size(), units.creases.size());
  std::vector<LineFigures> out(lines.size());
  std::vector<double> weight(lines.size(), 0.0), within(lines.size(), 0.0), longest(lines.size(), -1.0);
  std::vector<bool> seen(lines.size(), false);
  for (size_t i = 0; i < units.creases.size(); ++i) {
    const DrivenCrease& c = units.creases[i];
    if (c.line < 0) continue;
    const size_t l = static_cast<size_t>(c.line);
    const double len = (mesh.V.row(c.q) - mesh.V.row(c.p)).norm();
    const double a = measured_deg[i];
    LineFigures& f = out[l];
    if (!seen[l]) {
      f.min_deg = f.max_deg = a;
      seen[l] = true;
    }
    f.min_deg = std::min(f.min_deg, a);
    f.max_deg = std::max(f.max_deg, a);
    f.mean_deg += len * a;
    weight[l] += len;
    if (len > longest[l]) {
      longest[l] = len;
      f.scheduled_deg = scheduled_deg[i];
    }
    double err = std::abs(a - scheduled_deg[i]);
    if (err > 180) err = 360 - err;
    if (err <= 1) within[l] += len;
  }
  for (size_t l = 0; l < out.size(); ++l)
    if (weight[l] > 0) {
      out[l].mean_deg /= weight[l];
      out[l].within_1deg = within[l] / weight[l];
    }
  return out;
}

}  // namespace cf::fold
