// curvefold-deform MESH -o OUT.obj: PriMo shape editing with fixed regions
// and rigid handles (--constraints), or the robustness demo (--scramble SEED).
// Exit 0 on success, 2 on bad input or options (nothing written), 1 when the
// solve itself fails.

#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "common/app_main.h"
#include "common/option_checks.h"
#include "deform/deform_constraints.h"
#include "deform/deform_report.h"
#include "deform/deformed_shape.h"
#include "deform/demo_meshes.h"
#include "deform/triangle_mesh_file.h"
#include "util/atomic_file.h"
#include "util/error.h"
#include "util/timer.h"

namespace {

namespace deform = cf::deform;
const char* const kTool = "curvefold-deform";

// Everything the command line gives.
struct Args {
  std::string mesh_path, out_path, constraints_path, report_path, generate, write_input;
  std::optional<std::uint64_t> scramble;
  std::vector<double> size;
  std::vector<int> segments;
  double resolution = 4;
  deform::DeformOptions options;
};

void add_options(CLI::App& app, Args& a) {
  using namespace cf::app;
  a.options.solver.max_iterations = 50;
  app.add_option("MESH", a.mesh_path, "input mesh (OBJ, OFF, PLY, STL, OM); omit with --generate")
      ->check(existing_file());
  app.add_option("-o,--output", a.out_path, "output OBJ (input's vertex order)")
      ->required()
      ->check(writable_file());
  app.add_option("--constraints", a.constraints_path, "constraints JSON (fixed regions, handles)")
      ->check(existing_file());
  app.add_option("--scramble", a.scramble,
                 "robustness demo: scramble every free prism with this seed, then recover");
  app.add_option("--iterations", a.options.solver.max_iterations, "Newton-type iterations per solve at most")
      ->capture_default_str()
      ->check(integer_in(1, 100000));
  app.add_option("--tolerance", a.options.solver.tolerance,
                 "stop when the relative energy decrease falls below this")
      ->capture_default_str()
      ->check(non_negative());
  app.add_option("--substeps", a.options.substeps,
                 "move handles in this many steps (0: the constraints' value, default 1)")
      ->check(integer_in(0, 10000));
  app.add_option("--prism-half-height,--prism-height", a.options.solver.prism_half_height,
                 "prism half-height in mesh units (0: half the mean edge length)")
      ->check(non_negative());
  app.add_option("--threads", a.options.solver.threads,
                 "threads for assembly and projection (same result for any)")
      ->capture_default_str()
      ->check(integer_in(1, 1024));
  app.add_option("--report", a.report_path, "per-iteration report JSON")->check(writable_file());
  app.add_option("--generate", a.generate, "use a generated demo mesh instead of MESH")
      ->check(CLI::IsMember({"bar", "plane", "cylinder", "sphere"}));
  app.add_option("--size", a.size,
                 "demo mesh extent X,Y,Z (bar 8,1,1; plane 4,4; cylinder diameter,_,height 1,1,4; "
                 "sphere diameter 2)")
      ->delimiter(',')
      ->expected(1, 3)
      ->check(positive());
  app.add_option("--resolution", a.resolution, "demo mesh segments per unit length")
      ->capture_default_str()
      ->check(positive());
  app.add_option("--segments", a.segments,
                 "demo mesh segment counts (bar x,y,z; plane x,y; cylinder around,along; sphere "
                 "around,rings)")
      ->delimiter(',')
      ->expected(1, 3)
      ->check(integer_in(1, 1000000));
  app.add_option("--write-input", a.write_input, "also write the (generated) input mesh as OBJ")
      ->check(writable_file());
}

// The mesh to deform, generated or read, and the name reports give it.
deform::TriangleMesh input_mesh(const CLI::App& app, const Args& a, std::string& name) {
  if (a.generate.empty() == a.mesh_path.empty())
    throw cf::Error(a.generate.empty() ? "give a MESH or --generate bar|plane|cylinder|sphere"
                                       : "give either a MESH or --generate, not both");
  if (a.generate.empty()) {
    if (!a.size.empty() || !a.segments.empty() || app.count("--resolution"))
      throw cf::Error("--size, --segments and --resolution only apply with --generate");
    name = a.mesh_path;
    return deform::read_triangle_mesh(a.mesh_path);
  }
  deform::DemoMeshOptions demo;
  demo.shape = deform::demo_shape_named(a.generate);
  for (size_t k = 0; k < a.size.size(); ++k) demo.size[static_cast<int>(k)] = a.size[k];
  for (size_t k = 0; k < a.segments.size(); ++k) demo.segments[static_cast<int>(k)] = a.segments[k];
  demo.resolution = a.resolution;
  name = "generated " + a.generate;
  deform::TriangleMesh mesh = deform::demo_mesh(demo);
  deform::check_triangle_mesh(mesh, name);
  return mesh;
}

void write_outputs(const Args& a, const deform::TriangleMesh& mesh, const std::string& name,
                   const deform::DeformResult& result, double seconds) {
  if (!a.write_input.empty())
    deform::write_triangle_mesh_obj(a.write_input, mesh, {"curvefold-deform input: " + name});
  deform::write_triangle_mesh_obj(a.out_path, {result.V, mesh.F}, {"curvefold-deform"});
  if (a.report_path.empty()) return;
  deform::DeformReportInfo info;
  info.mesh = name;
  info.vertices = static_cast<int>(mesh.V.rows());
  info.faces = static_cast<int>(mesh.F.rows());
  info.scramble_seed = a.scramble;
  info.total_s = seconds;
  cf::write_file_atomic(a.report_path, deform::deform_report_json(result, info));
}

// "N faces (F fixed, H handle), S solve(s), I iterations, converged, T s".
std::string summary(const deform::TriangleMesh& mesh, const deform::DeformResult& result, bool scrambled,
                    double seconds) {
  int iterations = 0;
  bool converged = true;
  for (const auto& s : result.solves) {
    iterations += static_cast<int>(s.stats.iterations.size());
    converged = converged && s.stats.converged;
  }
  char buf[512];
  std::snprintf(buf, sizeof buf, "%d faces (%d fixed, %d handle), %zu solve(s), %d iterations%s",
                static_cast<int>(mesh.F.rows()), result.roles.fixed_faces, result.roles.handle_faces,
                result.solves.size(), iterations, converged ? ", converged" : ", stopped at the iteration cap");
  std::string line = buf;
  if (scrambled) {
    std::snprintf(buf, sizeof buf, ", max deviation after rigid alignment %.3g of the bbox diagonal",
                  result.max_deviation_aligned / result.bbox_diagonal);
    line += buf;
  }
  std::snprintf(buf, sizeof buf, ", %.2f s", seconds);
  return line + buf;
}

}  // namespace

int main(int argc, char** argv) {
  const cf::Timer total;
  CLI::App app{
      "PriMo shape editing: deform a triangle mesh with fixed regions and rigid handles, "
      "or scramble its prisms and recover the shape (robustness demo)."};
  Args a;
  add_options(app, a);
  return cf::app::run_app(kTool, app, argc, argv, [&] {
    std::string name;
    const deform::TriangleMesh mesh = input_mesh(app, a, name);
    deform::DeformConstraints constraints;
    if (!a.constraints_path.empty()) constraints = deform::read_deform_constraints(a.constraints_path);
    // Validate the constraints against the mesh before any work or output.
    (void)deform::face_roles(constraints, mesh);
    a.options.scramble_seed = a.scramble;
    deform::DeformResult result;
    try {
      result = deform::deformed_shape(mesh, constraints, a.options);
    } catch (const cf::Error& e) {
      throw cf::app::RunFailed(e.what());
    }
    write_outputs(a, mesh, name, result, total.seconds());
    cf::app::say(kTool, summary(mesh, result, a.scramble.has_value(), total.seconds()));
    return 0;
  });
}
