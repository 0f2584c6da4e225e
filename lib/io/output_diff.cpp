#include "io/output_diff.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "io/fold_document.h"
#include "io/obj_file.h"
#include "io/output_diff_kinds.h"
#include "util/error.h"
#include "util/number_format.h"

namespace cf::io {
namespace fs = std::filesystem;
namespace {

double diagonal(const Eigen::MatrixXd& V) {
  if (V.rows() == 0) return 0;
  return (V.colwise().maxCoeff() - V.colwise().minCoeff()).norm();
}

// Compares two coordinate matrices row by row; records the worst offender.
void compare_coords(const std::string& what, const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double tol,
                    DiffResult& r) {
  if (A.rows() != B.rows() || A.cols() != B.cols()) {
    r.equal = false;
    r.findings.push_back(what + ": " + std::to_string(A.rows()) + "x" + std::to_string(A.cols()) + " vs " +
                         std::to_string(B.rows()) + "x" + std::to_string(B.cols()) + " coordinates");
    return;
  }
  if (A.rows() == 0) return;
  const Eigen::VectorXd d = (A - B).rowwise().norm();
  Eigen::Index worst = 0;
  const double m = d.maxCoeff(&worst);
  r.max_coordinate_diff = std::max(r.max_coordinate_diff, m);
  r.coordinate.offer(m, what + " vertex " + std::to_string(worst));
  if (!(m <= tol)) {  // NaN counts as a difference
    r.equal = false;
    r.findings.push_back(what + ": vertex " + std::to_string(worst) + " differs by " + format_number(m) +
                         " (tolerance " + format_number(tol) + ")");
  }
}

template <typename M>
void compare_exact(const std::string& what, const M& a, const M& b, DiffResult& r) {
  if (a.rows() != b.rows() || a.cols() != b.cols() || a != b) {
    r.equal = false;
    r.findings.push_back(what + " differ");
  }
}

void diff_obj(const fs::path& a, const fs::path& b, const DiffOptions& o, const std::string& name, DiffResult& r) {
  const ObjMesh A = read_obj(a), B = read_obj(b);
  const double tol = o.relative ? o.tolerance * diagonal(A.V) : o.tolerance;
  compare_exact(name + ": faces", A.F, B.F, r);
  compare_coords(name + ": positions", A.V, B.V, tol, r);
  compare_coords(name + ": texture coordinates", A.UV, B.UV, tol, r);
}

void diff_fold(const fs::path& a, const fs::path& b, const DiffOptions& o, const std::string& name,
               DiffResult& r) {
  const FoldDocument A = read_fold(a), B = read_fold(b);
  const double tol = o.relative ? o.tolerance * diagonal(A.vertices_coords) : o.tolerance;
  compare_coords(name + ": vertices_coords", A.vertices_coords, B.vertices_coords, tol, r);
  compare_exact(name + ": edges_vertices", A.edges_vertices, B.edges_vertices, r);
  if (A.edges_assignment != B.edges_assignment) {
    r.equal = false;
    r.findings.push_back(name + ": edges_assignment differ");
  }
  if (A.edges_foldAngle.size() != B.edges_foldAngle.size() ||
      (A.edges_foldAngle.size() && (A.edges_foldAngle - B.edges_foldAngle).cwiseAbs().maxCoeff() > 1e-9)) {
    r.equal = false;
    r.findings.push_back(name + ": edges_foldAngle differ");
  }
  if (A.faces_vertices != B.faces_vertices) {
    r.equal = false;
    r.findings.push_back(name + ": faces_vertices differ");
  }
  if (A.frames.size() != B.frames.size()) {
    r.equal = false;
    r.findings.push_back(name + ": " + std::to_string(A.frames.size()) + " vs " + std::to_string(B.frames.size()) +
                         " frames");
    return;
  }
  for (size_t f = 0; f < A.frames.size(); ++f)
    compare_coords(name + ": frame " + std::to_string(f), A.frames[f].vertices_coords, B.frames[f].vertices_coords,
                   tol, r);
}

void diff_file(const fs::path& a, const fs::path& b, const DiffOptions& o, const std::string& name,
               DiffResult& r) {
  const std::string ext = a.extension().string();
  if (ext == ".obj")
    diff_obj(a, b, o, name, r);
  else if (ext == ".fold")
    diff_fold(a, b, o, name, r);
  else if (ext == ".exr")
    detail::diff_exr(a, b, o, name, r);
  else if (ext == ".json")
    detail::diff_report(a, b, o, name, r);
  else
    throw Error(a.string(), "cannot compare files of this kind (expected .obj, .fold, .exr or report.json)");
}

// The kinds a folder comparison takes: meshes, frames and fold reports.
bool compared(const fs::path& p) {
  const std::string ext = p.extension().string();
  return ext == ".obj" || ext == ".fold" || ext == ".exr" || p.filename() == "report.json";
}

}  // namespace

void LargestDiff::offer(double v, const std::string& at) {
  if (where.empty() || v > value || (std::isnan(v) && !std::isnan(value))) {
    value = v;
    where = at;
  }
}

std::string diff_summary(const DiffResult& r) {
  std::string line = r.equal ? "equal" : "different";
  auto part = [&](const char* what, const LargestDiff& d) {
    if (d.where.empty()) return;
    line += std::string(line.find(':') == std::string::npos ? ": " : "; ") + what + " " + format_number(d.value) +
            (d.value > 0 ? " at " + d.where : "");
  };
  part("max vertex difference", r.coordinate);
  part("max report figure difference (relative)", r.figure);
  part("max pixel difference", r.pixel);
  if (line.find(':') == std::string::npos) line += ": max vertex difference 0";
  return line;
}

DiffResult diff_outputs(const fs::path& a, const fs::path& b, const DiffOptions& o) {
  for (const fs::path& p : {a, b})
    if (!fs::exists(p)) throw Error(p.string(), "no such file or folder");
  DiffResult r;
  if (fs::is_directory(a) != fs::is_directory(b))
    throw Error(b.string(), "one side is a folder and the other a file");
  if (!fs::is_directory(a)) {
    diff_file(a, b, o, a.filename().string(), r);
    return r;
  }
  // Folders: compare the .obj and .fold files both hold, by name, in name order.
  auto names = [](const fs::path& d) {
    std::set<std::string> s;
    for (const auto& e : fs::directory_iterator(d)) {
      if (e.is_regular_file() && compared(e.path())) s.insert(e.path().filename().string());
    }
    return s;
  };
  const auto na = names(a), nb = names(b);
  for (const auto& n : na)
    if (!nb.count(n)) {
      r.equal = false;
      r.findings.push_back(n + ": only in " + a.string());
    }
  for (const auto& n : nb)
    if (!na.count(n)) {
      r.equal = false;
      r.findings.push_back(n + ": only in " + b.string());
    }
  for (const auto& n : na)
    if (nb.count(n)) diff_file(a / n, b / n, o, n, r);
  return r;
}

}  // namespace cf::io
