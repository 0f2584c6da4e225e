#include "fold/step_files.h"

#include <Eigen/Geometry>
#include <cstdio>

#include "util/number_format.h"

namespace cf::fold {

std::string step_file_name(int step) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "step_%03d.obj", step);
  return buf;
}

std::string step_title(int step, double angle_deg) {
  return "step " + std::to_string(step) + ", " + format_number(angle_deg) + "°";
}

Eigen::MatrixX3d vertex_normals(const Eigen::MatrixX3i& F, const Eigen::MatrixX3d& X) {
  Eigen::MatrixX3d N = Eigen::MatrixX3d::Zero(X.rows(), 3);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Eigen::Vector3d a = X.row(F(f, 0)), b = X.row(F(f, 1)), c = X.row(F(f, 2));
    const Eigen::RowVector3d n = (b - a).cross(c - a).transpose();  // length = 2 · area
    for (int k = 0; k < 3; ++k) N.row(F(f, k)) += n;
  }
  for (Eigen::Index v = 0; v < N.rows(); ++v) {
    const double len = N.row(v).norm();
    if (len > 0) N.row(v) /= len;
  }
  return N;
}

io::ObjMesh step_obj(const FoldMesh& mesh, const Eigen::MatrixX3d& X, int step, double angle_deg) {
  io::ObjMesh obj;
  obj.V = X;
  obj.UV = mesh.flat;
  obj.N = vertex_normals(mesh.F, X);
  obj.F = mesh.F;
  obj.FT = mesh.F;
  obj.FN = mesh.F;
  obj.comments = {"curvefold-fold " + step_title(step, angle_deg), "source " + mesh.name,
                  "vt: flat pattern position in mm"};
  return obj;
}

io::FoldDocument folded_document(const FoldMesh& mesh, const std::vector<Eigen::MatrixX3d>& frames,
                                 const std::vector<double>& angles_deg) {
  io::FoldDocument doc = mesh.source;
  doc.file_spec = 1.2;
  doc.file_creator = "curvefold-fold";
  doc.file_classes = {"animation"};
  if (doc.frame_classes.empty()) doc.frame_classes = {"creasePattern"};
  if (doc.frame_unit.empty()) doc.frame_unit = "mm";
  doc.frames.clear();
  for (size_t k = 0; k < frames.size(); ++k) {
    io::FoldFrame f;
    f.title = step_title(static_cast<int>(k), angles_deg[k]);
    f.frame_classes = {"foldedForm"};
    f.parent = 0;
    f.inherit = true;
    f.vertices_coords = frames[k];
    doc.frames.push_back(std::move(f));
  }
  return doc;
}

}  // namespace cf::fold
