// The same job twice, and with one thread and with all of them, writes the
// same bytes: mesh, fold (timings aside) and render, on a curved pattern.

#include <gtest/gtest.h>

#include <algorithm>
#include <thread>

#include "io/fold_document.h"
#include "io/obj_file.h"
#include "pipeline.h"

namespace cf::test {
namespace {

std::string all_threads() { return std::to_string(std::max(2u, std::thread::hardware_concurrency())); }

TEST(Determinism, MeshTwiceSameBytes) {
  // curvefold-mesh has no thread option (CGAL refinement is sequential): twice.
  const std::string pattern = q(fs::path(CF_SOURCE_DIR) / "patterns/curved-crease.svg");
  for (const char* name : {"a", "b"}) {
    const fs::path dir = test_subdir(name);
    const ToolRun r = run_tool(
        tool("curvefold-mesh") + " " + pattern + " -o " + q(dir / "mesh.fold") + " --obj " + q(dir / "mesh.obj"),
        test_path("stderr.txt"));
    ASSERT_EQ(r.status, 0) << r.err;
  }
  const auto a = files_in(test_path("a")), b = files_in(test_path("b"));
  ASSERT_EQ(a.size(), 2u);
  EXPECT_TRUE(a == b);
  EXPECT_GT(io::read_obj(test_path("a") / "mesh.obj").F.rows(), 100);
}

TEST(Determinism, FoldTwiceAndAnyThreadCountSameBytes) {
  const fs::path mesh = curved_mesh();
  std::vector<std::map<std::string, std::string>> runs;
  for (const std::string& threads : {std::string("1"), all_threads(), std::string("1")}) {
    const fs::path dir = test_subdir("t" + std::to_string(runs.size()));
    const ToolRun r =
        run_tool(tool("curvefold-fold") + " " + q(mesh) + " -o " + q(dir) + " --max-angle 6 --threads " + threads,
                 test_path("stderr.txt"));
    ASSERT_EQ(r.status, 0) << r.err;
    runs.push_back(fold_outputs(dir));
  }
  ASSERT_EQ(runs[0].size(), 7u + 3u);  // step_000..006, folded.fold, report.json, state.json
  EXPECT_TRUE(runs[0] == runs[1]) << "1 thread against " << all_threads();
  EXPECT_TRUE(runs[0] == runs[2]) << "twice";
}

TEST(Determinism, RenderTwiceAndAnyThreadCountSameBytes) {
  // A folded step of the curved pattern, so the image has curved paper in it.
  const fs::path mesh = curved_mesh();
  const fs::path folded = test_subdir("folded");
  ASSERT_EQ(run_tool(tool("curvefold-fold") + " " + q(mesh) + " -o " + q(folded) + " --max-angle 20 --step 10",
                     test_path("fold.txt"))
                .status,
            0);
  const fs::path scene = test_path("scene.json");
  write_file_atomic(scene, R"({"camera": {"auto": true}, "film": {"width": 64, "height": 48, "spp": 8, "seed": 7},
    "environment": {"constant": [0.4, 0.45, 0.5]},
    "lights": [{"type": "sun", "direction": [1, 0.6, 1.4], "irradiance": [2, 2, 2], "angle_deg": 10}],
    "materials": {"paper": {"type": "paper"}}, "objects": [{"mesh": "folded/step_002.obj", "material": "paper"}]})");
  std::vector<std::map<std::string, std::string>> runs;
  for (const std::string& threads : {std::string("1"), std::string("0"), std::string("1")}) {
    const fs::path dir = test_subdir("r" + std::to_string(runs.size()));
    const ToolRun r = run_tool(tool("curvefold-render") + " " + q(scene) + " -o " + q(dir / "frame.exr") +
                                   " --png " + q(dir / "frame.png") + " --threads " + threads,
                               test_path("stderr.txt"));
    ASSERT_EQ(r.status, 0) << r.err;
    runs.push_back(files_in(dir));
  }
  ASSERT_EQ(runs[0].size(), 2u);
  EXPECT_TRUE(runs[0] == runs[1]) << "1 thread against all";
  EXPECT_TRUE(runs[0] == runs[2]) << "twice";
}

}  // namespace
}  // namespace cf::test
