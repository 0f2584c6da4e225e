// curvefold-bench-deform [--task bend|twist] [--max-faces N] [--trace]: PriMo
// against CGAL's Surface_mesh_deformation (ARAP and SRE_ARAP) on the same
// handle tasks: a 10 × 1 × 1 bar, the end x <= 0.5 fixed, the end x >= 9.5
// rotated 90° (and moved) so that the bar between would form a quarter circle
// (bend), or turned 90° about the bar's axis (twist). Each method is first run to its own converged
// shape; the figure is the wall time of setup plus the fewest iterations that
// bring its shape within 1% of the bounding-box diagonal (max vertex
// distance) of that converged shape (CGAL: found by a scan, then timed in one
// deform(k) call; PriMo: one iteration per solve(), the check off the clock).
// Sizes of about 2k, 8k and 32k faces; the last line is the JSON summary of
// every task and size. --trace prints PriMo's reference iterations (energy,
// Newton decrement, step size, factorisations). Options are checked before
// any work (--help lists them); a bad one is a line on stderr and exit 2.
//
// A benchmark, not a test: only curvefold's benchmarks may see CGAL outside
// lib/mesh, and this one does so to measure the baseline in the same run.

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_deformation.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "common/app_main.h"
#include "common/option_checks.h"
#include "deform/demo_meshes.h"
#include "primo/primo_solver.h"
#include "util/number_format.h"
#include "util/timer.h"

namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;
using VertexIndex = SurfaceMesh::Vertex_index;

constexpr double kLength = 10, kEnd = 0.5, kWithin = 0.01;
// Wall-time budget of each converged reference run, so the whole benchmark
// stays within a few minutes; a reference stopped by it is flagged.
constexpr double kReferenceBudgetS = 60;

struct Task {
  cf::deform::TriangleMesh mesh;
  std::vector<char> fixed_vertex, handle_vertex;  // per vertex
  cf::primo::RigidMotion handle;
  double diagonal = 0;
};

bool g_trace = false;

Task bar_task(const Eigen::Vector3i& segments) {
  Task t;
  t.mesh = cf::deform::demo_mesh({cf::deform::DemoShape::kBar, Eigen::Vector3d(kLength, 1, 1), 1, segments});
  const auto& V = t.mesh.V;
  t.fixed_vertex.resize(V.rows());
  t.handle_vertex.resize(V.rows());
  for (Eigen::Index v = 0; v < V.rows(); ++v) {
    t.fixed_vertex[v] = V(v, 0) <= kEnd;
    t.handle_vertex[v] = V(v, 0) >= kLength - kEnd;
  }
  t.diagonal = (V.colwise().maxCoeff() - V.colwise().minCoeff()).norm();
  return t;
}

Task bend_task(const Eigen::Vector3i& segments) {
  Task t = bar_task(segments);
  // Quarter circle between x = s0 and x = s1: the section at s1 goes to
  // (s0 + R, 0, R) facing +z. Rotation by -90° about y, then translation.
  const double s0 = kEnd, s1 = kLength - kEnd, R = (s1 - s0) / (std::numbers::pi / 2);
  t.handle =
      cf::primo::RigidMotion::about_axis(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, -1, 0), std::numbers::pi / 2);
  t.handle.t = Eigen::Vector3d(s0 + R, 0, R) - t.handle.R * Eigen::Vector3d(s1, 0, 0);
  return t;
}

// The handle end turned 90° about the bar's axis (y = z = 0).
Task twist_task(const Eigen::Vector3i& segments) {
  Task t = bar_task(segments);
  t.handle =
      cf::primo::RigidMotion::about_axis(Eigen::Vector3d::Zero(), Eigen::Vector3d(1, 0, 0), std::numbers::pi / 2);
  return t;
}

double max_distance(const Eigen::MatrixX3d& a, const Eigen::MatrixX3d& b) {
  return (a - b).rowwise().norm().maxCoeff();
}

struct Outcome {
  double setup_s = 0;        // building / preprocessing (factorisation for CGAL)
  double to_within_s = NAN;  // setup + iterations until within 1% of the converged shape
  int iterations_to_within = 0;
  int reference_iterations = 0;
  bool reference_converged = false;
  double per_iteration_s = 0;  // mean over the timed iterations
};

// ---------------------------------------------------------------- PriMo
struct PrimoSplit {
  double assembly = 0, factorization = 0, solve = 0, projection = 0;
  int iterations = 0, factorizations = 0;
};

cf::primo::PrimoSolver primo_for(const Task& t, const cf::primo::PrimoOptions& o) {
  cf::primo::PrimoSolver s(t.mesh.V, t.mesh.F, o);
  for (Eigen::Index f = 0; f < t.mesh.F.rows(); ++f) {
    bool fixed = true, handle = true;
    for (int k = 0; k < 3; ++k) {
      fixed = fixed && t.fixed_vertex[t.mesh.F(f, k)];
      handle = handle && t.handle_vertex[t.mesh.F(f, k)];
    }
    if (handle) s.set_motion(s.unit_of_face(static_cast<int>(f)), t.handle);
    if (fixed || handle) s.set_fixed(s.unit_of_face(static_cast<int>(f)), true);
  }
  return s;
}

Outcome run_primo(const Task& t, PrimoSplit& split, double budget_s) {
  cf::primo::PrimoOptions o;
  o.max_iterations = 10;
  o.tolerance = 1e-12;
  Outcome out;
  Eigen::MatrixX3d reference;
  {
    // Solved in chunks of ten iterations so a time budget can stop it.
    cf::primo::PrimoSolver s = primo_for(t, o);
    cf::Timer budget;
    while (!out.reference_converged && out.reference_iterations < 1000 && budget.seconds() < budget_s) {
      const auto st = s.solve();
      out.reference_iterations += static_cast<int>(st.iterations.size());
      out.reference_converged = st.converged;
      for (const auto& it : st.iterations) {
        split.assembly += it.assembly_s;
        split.factorization += it.factorization_s;
        split.solve += it.solve_s;
        split.projection += it.projection_s;
      }
      split.iterations += static_cast<int>(st.iterations.size());
      split.factorizations += st.factorizations;
      if (g_trace)
        for (const auto& it : st.iterations)
          std::printf(
              "    it %3d  E %.6e  lambda %-6g halvings %d  sweeps %d  refactored %d  max rotation "
              "%.3g  curv %d  indef %d  decrement %.3g  neg %.3g/%.3g\n",
              split.iterations - static_cast<int>(st.iterations.size()) + it.iteration, it.energy, it.lambda,
              it.halvings, it.local_sweeps, it.refactored ? 1 : 0, it.max_rotation, it.curvature, it.indefinite,
              it.decrement, it.negative_ratio, it.negative_step);
      if (st.iterations.empty()) break;
    }
    reference = s.vertices();
  }
  // Timed: from rest, one iteration per solve() (as an interactive editor
  // steps), the distance check outside the clock.
  o.max_iterations = 1;
  cf::Timer setup;
  cf::primo::PrimoSolver s = primo_for(t, o);
  out.setup_s = setup.seconds();
  double elapsed = out.setup_s, iter_s = 0;
  for (int it = 1; it <= out.reference_iterations; ++it) {
    cf::Timer step;
    const auto st = s.solve();
    const double dt = step.seconds();
    elapsed += dt;
    iter_s += dt;
    out.iterations_to_within = it;
    if (max_distance(s.vertices(), reference) <= kWithin * t.diagonal) {
      out.to_within_s = elapsed;
      break;
    }
    if (st.iterations.empty()) break;
  }
  out.per_iteration_s = iter_s / std::max(1, out.iterations_to_within);
  return out;
}

// ---------------------------------------------------------------- CGAL
SurfaceMesh cgal_mesh(const Task& t) {
  SurfaceMesh m;
  for (Eigen::Index v = 0; v < t.mesh.V.rows(); ++v)
    m.add_vertex(Kernel::Point_3(t.mesh.V(v, 0), t.mesh.V(v, 1), t.mesh.V(v, 2)));
  for (Eigen::Index f = 0; f < t.mesh.F.rows(); ++f)
    m.add_face(VertexIndex(t.mesh.F(f, 0)), VertexIndex(t.mesh.F(f, 1)), VertexIndex(t.mesh.F(f, 2)));
  return m;
}

Eigen::MatrixX3d cgal_vertices(const SurfaceMesh& m) {
  Eigen::MatrixX3d V(m.number_of_vertices(), 3);
  for (VertexIndex v : m.vertices()) {
    const auto& p = m.point(v);
    V.row(v.idx()) << p.x(), p.y(), p.z();
  }
  return V;
}

template <CGAL::Deformation_algorithm_tag Tag>
struct Cgal {
  using Deform = CGAL::Surface_mesh_deformation<SurfaceMesh, CGAL::Default, CGAL::Default, Tag>;
  SurfaceMesh mesh;
  Deform deform;
  // Fixed vertices stay outside the region of interest (CGAL keeps those
  // where they are); the handle vertices are control vertices.
  Cgal(const Task& t) : mesh(cgal_mesh(t)), deform(mesh) {
    for (VertexIndex v : mesh.vertices())
      if (!t.fixed_vertex[v.idx()]) deform.insert_roi_vertex(v);
    for (VertexIndex v : mesh.vertices())
      if (t.handle_vertex[v.idx()]) deform.insert_control_vertex(v);
    if (!deform.preprocess()) std::fprintf(stderr, "CGAL preprocess failed\n");
    for (VertexIndex v : mesh.vertices())
      if (t.handle_vertex[v.idx()]) {
        const Eigen::Vector3d p = t.handle.apply(t.mesh.V.row(v.idx()).transpose());
        deform.set_target_position(v, Kernel::Point_3(p[0], p[1], p[2]));
      }
  }
};

template <CGAL::Deformation_algorithm_tag Tag>
Outcome run_cgal(const Task& t, int max_iterations) {
  Outcome out;
  Eigen::MatrixX3d reference;
  {
    Cgal<Tag> c(t);
    // Converged: the shape moved less than 1e-6 of the diagonal over the
    // last ten iterations (CGAL's energy() is private to the class).
    Eigen::MatrixX3d before = cgal_vertices(c.mesh);
    cf::Timer budget;
    for (int it = 1; it <= max_iterations && budget.seconds() < kReferenceBudgetS; ++it) {
      c.deform.deform(1, 0);
      out.reference_iterations = it;
      if (it % 10 == 0) {
        Eigen::MatrixX3d now = cgal_vertices(c.mesh);
        if (max_distance(now, before) <= 1e-6 * t.diagonal) {
          out.reference_converged = true;
          break;
        }
        before = std::move(now);
      }
    }
    reference = cgal_vertices(c.mesh);
  }
  int k = 0;
  {
    Cgal<Tag> c(t);
    for (int it = 1; it <= out.reference_iterations; ++it) {
      c.deform.deform(1, 0);
      if (max_distance(cgal_vertices(c.mesh), reference) <= kWithin * t.diagonal) {
        k = it;
        break;
      }
    }
  }
  if (k == 0) return out;  // never within 1% under the cap
  // The timed run: setup, then k iterations in one call, as a user would.
  cf::Timer total;
  Cgal<Tag> c(t);
  out.setup_s = total.seconds();
  cf::Timer iterations;
  c.deform.deform(static_cast<unsigned>(k), 0);
  out.per_iteration_s = iterations.seconds() / k;
  out.to_within_s = total.seconds();
  out.iterations_to_within = k;
  return out;
}

std::string num(double x) { return std::isfinite(x) ? cf::format_number(x) : "null"; }

void print_outcome(const char* name, const Outcome& o) {
  std::printf(
      "  %-9s setup %8.4f s  to 1%%: %s s in %d iterations (%.4f s each)  reference %d "
      "iterations%s\n",
      name, o.setup_s, std::isfinite(o.to_within_s) ? cf::format_number(o.to_within_s).c_str() : "never",
      o.iterations_to_within, o.per_iteration_s, o.reference_iterations,
      o.reference_converged ? ", converged" : ", NOT converged (iteration cap or time budget)");
}

// The whole benchmark over `tasks` (bend, twist) and the bars of at most
// `max_faces` faces: exit status 0.
int deform_bench(const std::vector<std::string>& tasks, long long max_faces) {
  const std::vector<Eigen::Vector3i> sizes = {{50, 5, 5}, {100, 10, 10}, {200, 20, 20}};
  std::string runs;
  double worst = 0;
  bool all_converged = true;
  for (const std::string& task : tasks) {
    double last_faces = 0, last_iter = 0;
    for (const auto& seg : sizes) {
      const Task t = task == "twist" ? twist_task(seg) : bend_task(seg);
      const auto faces = static_cast<long long>(t.mesh.F.rows());
      if (faces > max_faces) continue;
      std::printf("bar 10x1x1, %lld faces, %lld vertices: %s 90 degrees, one end fixed\n", faces,
                  static_cast<long long>(t.mesh.V.rows()), task.c_str());
      std::fflush(stdout);
      PrimoSplit split;
      const Outcome primo = run_primo(t, split, kReferenceBudgetS);
      const int n = std::max(1, split.iterations);
      const double per_iter = (split.assembly + split.factorization + split.solve + split.projection) / n;
      std::printf(
          "  PriMo per iteration (%d iterations, %d factorisations): assembly %.4f s, "
          "factorisation %.4f s "
          "(%.4f s per factorisation), solve %.4f s, projection %.4f s, total %.4f s",
          split.iterations, split.factorizations, split.assembly / n, split.factorization / n,
          split.factorization / std::max(1, split.factorizations), split.solve / n, split.projection / n,
          per_iter);
      if (last_faces > 0)
        std::printf("; grows as faces^%.2f", std::log(per_iter / last_iter) / std::log(faces / last_faces));
      std::printf("\n");
      last_faces = static_cast<double>(faces);
      last_iter = per_iter;
      print_outcome("PriMo", primo);
      std::fflush(stdout);
      const int cap = 3000;
      const Outcome arap = run_cgal<CGAL::ORIGINAL_ARAP>(t, cap);
      print_outcome("ARAP", arap);
      std::fflush(stdout);
      const Outcome sre = run_cgal<CGAL::SRE_ARAP>(t, cap);
      print_outcome("SRE_ARAP", sre);
      const std::string line =
          "{\"task\":\"" + task + "\",\"faces\":" + std::to_string(faces) +
          ",\"primo_s\":" + num(primo.to_within_s) + ",\"cgal_arap_s\":" + num(arap.to_within_s) +
          ",\"cgal_sre_arap_s\":" + num(sre.to_within_s) +
          ",\"primo_over_cgal_arap\":" + num(primo.to_within_s / arap.to_within_s) +
          ",\"primo_over_cgal_sre_arap\":" + num(primo.to_within_s / sre.to_within_s) +
          ",\"primo_iteration_s\":" + num(per_iter) + ",\"primo_assembly_s\":" + num(split.assembly / n) +
          ",\"primo_factorization_s\":" + num(split.factorization / n) +
          ",\"primo_solve_s\":" + num(split.solve / n) + ",\"primo_projection_s\":" + num(split.projection / n) +
          ",\"primo_iterations_to_within\":" + std::to_string(primo.iterations_to_within) +
          ",\"primo_reference_converged\":" + (primo.reference_converged ? "true" : "false") + "}";
      std::printf("%s\n", line.c_str());
      std::fflush(stdout);
      runs += (runs.empty() ? "" : ",") + line;
      const double ratio = primo.to_within_s / arap.to_within_s;
      worst = std::isfinite(ratio) ? std::max(worst, ratio) : INFINITY;
      all_converged = all_converged && primo.reference_converged;
    }
  }
  std::printf(
      "{\"bench\":\"deform\",\"max_primo_over_cgal_arap\":%s,\"primo_converged_everywhere\":%s,"
      "\"runs\":[%s]}\n",
      num(worst).c_str(), all_converged ? "true" : "false", runs.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"PriMo against CGAL's ARAP and SRE_ARAP on bending and twisting bars; the last line is JSON."};
  std::string task;
  long long max_faces = 1LL << 40;
  app.add_option("--task", task, "run only this task (default: bend, then twist)")
      ->check(CLI::IsMember({"bend", "twist"}));
  app.add_option("--max-faces", max_faces, "skip the bars of more faces (they have 2.1k, 8.4k and 33.6k)")
      ->check(cf::app::integer_in(1, 1LL << 40));
  app.add_flag("--trace", g_trace, "print PriMo's reference iterations (energy, decrement, step, factorisations)");
  return cf::app::run_app("curvefold-bench-deform", app, argc, argv, [&] {
    return deform_bench(task.empty() ? std::vector<std::string>{"bend", "twist"} : std::vector<std::string>{task},
                        max_faces);
  });
}
