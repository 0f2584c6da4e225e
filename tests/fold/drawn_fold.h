#pragma once
// What the end-to-end fold tests share: a drawing meshed by curvefold-mesh
// into DIR/mesh.fold and folded by curvefold-fold into DIR/out, each tool's
// stderr kept beside it (mesh.log, fold.log). The callers assert on the runs.

#include <filesystem>
#include <string>

#include "tool_run.h"

namespace cf::test {

struct DrawnFold {
  ToolRun mesh, fold;  ///< fold is not run (status -1) when the mesh failed
};

/// Meshes svg with mesh_args into dir/mesh.fold, then folds it with
/// fold_args into dir/out.
inline DrawnFold mesh_and_fold(const std::filesystem::path& svg, const std::filesystem::path& dir,
                               const std::string& mesh_args, const std::string& fold_args) {
  const std::filesystem::path bin(CF_BIN_DIR);
  DrawnFold r;
  r.mesh = run_tool(
      (bin / "curvefold-mesh").string() + " " + svg.string() + mesh_args + " -o " + (dir / "mesh.fold").string(),
      dir / "mesh.log");
  if (r.mesh.status != 0) return r;
  r.fold = run_tool((bin / "curvefold-fold").string() + " " + (dir / "mesh.fold").string() + " -o " +
                        (dir / "out").string() + fold_args,
                    dir / "fold.log");
  return r;
}

}  // namespace cf::test
