#include "deform/deformed_shape.h"

#include "deform/rigid_alignment.h"
#include "deform/scramble.h"
#include "util/check.h"
#include "util/error.h"
#include "util/timer.h"

namespace cf::deform {
namespace {

constexpr int kNoFace = -3, kMixed = -4;

// Per vertex: the single role all its faces share, kMixed when they differ,
// kNoFace when it is in no face.
std::vector<int> vertex_roles(const TriangleMesh& mesh, const FaceRoles& roles) {
  std::vector<int> out(static_cast<size_t>(mesh.V.rows()), kNoFace);
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      int& r = out[static_cast<size_t>(mesh.F(f, k))];
      const int role = roles.role[static_cast<size_t>(f)];
      r = r == kNoFace ? role : (r == role ? r : kMixed);
    }
  return out;
}

}  // namespace

DeformResult deformed_shape(const TriangleMesh& mesh, const DeformConstraints& constraints,
                            const DeformOptions& options) {
  DeformResult result;
  result.roles = face_roles(constraints, mesh);
  result.bbox_diagonal = bounding_box_diagonal(mesh.V);
  const auto& role = result.roles.role;
  const int nf = static_cast<int>(mesh.F.rows());

  Timer setup;
  primo::PrimoSolver solver(mesh.V, mesh.F, options.solver);
  result.setup_s = setup.seconds();
  result.prism_half_height = solver.prism_half_height();
  CHECK_EQ(solver.num_faces(), nf);

  std::vector<primo::RigidMotion> handle_motion(constraints.handles.size());
  auto place_handles = [&](double fraction) {
    for (size_t h = 0; h < constraints.handles.size(); ++h)
      handle_motion[h] = constraints.handles[h].transform.motion(fraction);
    for (int f = 0; f < nf; ++f)
      if (role[f] >= 0) solver.set_motion(solver.unit_of_face(f), handle_motion[role[f]]);
  };
  // A handle is a fixed unit the caller places: the solver never moves it.
  for (int f = 0; f < nf; ++f)
    if (role[f] != FaceRoles::kFree) solver.set_fixed(solver.unit_of_face(f), true);

  if (options.scramble_seed) {
    place_handles(1);
    std::vector<bool> scramble(static_cast<size_t>(nf));
    for (int f = 0; f < nf; ++f) scramble[f] = role[f] == FaceRoles::kFree;
    const auto motions = scrambled_motions(mesh.V, mesh.F, scramble, *options.scramble_seed);
    for (int f = 0; f < nf; ++f)
      if (scramble[f]) solver.set_motion(solver.unit_of_face(f), motions[f]);
    result.solves.push_back({1, solver.solve()});
  } else {
    const int substeps = options.substeps > 0 ? options.substeps : std::max(1, constraints.substeps);
    // Without handles there is nothing to step through: one solve from rest.
    const int steps = constraints.handles.empty() ? 1 : substeps;
    for (int s = 1; s <= steps; ++s) {
      const double fraction = static_cast<double>(s) / steps;
      place_handles(fraction);
      result.solves.push_back({fraction, solver.solve()});
    }
  }

  result.V = solver.vertices();
  CHECK_EQ(result.V.rows(), mesh.V.rows());
  const auto vrole = vertex_roles(mesh, result.roles);
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v) {
    const int r = vrole[static_cast<size_t>(v)];
    if (r == kNoFace || r == FaceRoles::kFixed)
      result.V.row(v) = mesh.V.row(v);
    else if (r >= 0)
      result.V.row(v) = handle_motion[r].apply(mesh.V.row(v).transpose()).transpose();
  }
  if (!result.V.allFinite()) throw Error("the solve produced non-finite vertex positions");

  if (options.scramble_seed) {
    result.max_deviation_aligned = max_deviation_after_alignment(result.V, mesh.V);
    result.max_deviation = (result.V - mesh.V).rowwise().norm().maxCoeff();
  }
  return result;
}

}  // namespace cf::deform
