// curvefold-fold as a user runs it: the files it writes, what they agree on,
// resume and thread invariance byte for byte, divergence and bad input.
#include "fold/fold_run.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <thread>

#include "fold/fold_metrics.h"
#include "fold/fold_state.h"
#include "fold/step_files.h"
#include "fold_test_meshes.h"
#include "io/obj_file.h"
#include "test_dir.h"
#include "tool_run.h"
#include "util/atomic_file.h"

namespace cf::fold {
namespace {

namespace fs = std::filesystem;
using testing::arc_crease_sheet;
using testing::straight_crease_sheet;

const fs::path kTool = fs::path(CF_BIN_DIR) / "curvefold-fold";

class FoldRun : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(kTool)) GTEST_SKIP() << kTool << " is not built";
    m_dir = cf::test::test_dir();
  }

  fs::path write_mesh(const std::string& name, const io::FoldDocument& doc) {
    io::write_fold(m_dir / name, doc);
    return m_dir / name;
  }
  fs::path arc_mesh() {
    return write_mesh("arc.fold", arc_crease_sheet(6, 16, 60, 140, 90, {{2, 'V'}, {4, 'M'}}, 90));
  }

  // Runs the tool; returns its exit status and keeps its stderr in m_err.
  int run(const std::string& args) {
    const ToolRun r = run_tool(kTool.string() + " " + args, m_dir / "stderr.txt");
    m_err = r.err;
    return r.status;
  }

  fs::path m_dir;
  std::string m_err;
};

// Every file of a fold output folder, name -> bytes; report.json without its
// timings (per-step "seconds" and "run"), which differ between runs.
std::map<std::string, std::string> outputs(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    std::string bytes = read_file(e.path());
    if (name == "report.json") {
      nlohmann::json j = nlohmann::json::parse(bytes);
      j.erase("run");
      j.erase("input");
      for (auto& s : j["steps"]) s.erase("seconds");
      bytes = j.dump();
    }
    out[name] = bytes;
  }
  return out;
}

TEST_F(FoldRun, WritesOneObjPerStepAndAFoldFrameThatAgreesWithIt) {
  const fs::path mesh = write_mesh("straight.fold", straight_crease_sheet(6, 4, 60, 40, 'V', 90));
  ASSERT_EQ(
      run(mesh.string() + " -o " + (m_dir / "out").string() + " --max-angle 10 --tolerance 1e-14 --creases rigid"),
      0)
      << m_err;
  const FoldMesh m = read_fold_mesh(mesh);
  const io::FoldDocument folded = io::read_fold(m_dir / "out" / "folded.fold");
  ASSERT_EQ(folded.frames.size(), 11u);
  EXPECT_EQ(folded.file_creator, "curvefold-fold");
  EXPECT_EQ(folded.faces_vertices, m.source.faces_vertices);
  const nlohmann::json report = nlohmann::json::parse(read_file(m_dir / "out" / "report.json"));
  EXPECT_EQ(report["status"], "complete");
  EXPECT_EQ(report["model"]["constraint"]["rigid_pairs"], 4);
  EXPECT_EQ(report["model"]["constraint"]["soft_hinges"], 0);
  ASSERT_EQ(report["steps"].size(), 11u);
  for (int k = 0; k <= 10; ++k) {
    const io::ObjMesh obj = io::read_obj(m_dir / "out" / step_file_name(k));
    const io::FoldFrame& frame = folded.frames[static_cast<size_t>(k)];
    EXPECT_EQ(frame.title, "step " + std::to_string(k) + ", " + std::to_string(k) + "°");
    EXPECT_EQ(frame.frame_classes, std::vector<std::string>{"foldedForm"});
    EXPECT_EQ(frame.parent, 0);
    EXPECT_TRUE(frame.inherit);
    ASSERT_EQ(obj.V.rows(), m.V.rows());
    ASSERT_EQ(frame.vertices_coords.cols(), 3);
    // Same numbers in both files, vertex i of mesh.fold is vertex i of both.
    EXPECT_TRUE((obj.V.array() == frame.vertices_coords.array()).all()) << "step " << k;
    EXPECT_TRUE((obj.UV.array() == m.flat.array()).all());
    EXPECT_TRUE((obj.F.array() == m.F.array()).all());
    EXPECT_TRUE((obj.FT.array() == m.F.array()).all());
    EXPECT_TRUE((obj.FN.array() == m.F.array()).all());
    ASSERT_EQ(obj.N.rows(), m.V.rows());
    EXPECT_LT((obj.N.rowwise().norm().array() - 1).abs().maxCoeff(), 1e-12);
    const std::string text = read_file(m_dir / "out" / step_file_name(k));
    EXPECT_EQ(text.rfind("# curvefold-fold " + frame.title + "\n", 0), 0u) << text.substr(0, 80);
    // The figures in the report are those of the written mesh.
    const auto& s = report["steps"][static_cast<size_t>(k)];
    EXPECT_EQ(s["step"], k);
    EXPECT_EQ(s["angle_deg"], k);
    double err_max = 0, strain_max = 0;
    for (Eigen::Index e = 0; e < m.E.rows(); ++e) {
      const int p = m.E(e, 0), q = m.E(e, 1);
      strain_max = std::max(strain_max,
                            std::abs((obj.V.row(q) - obj.V.row(p)).norm() / (m.V.row(q) - m.V.row(p)).norm() - 1));
      if (m.role[static_cast<size_t>(e)] != EdgeRole::kDriven) continue;
      const int a = m.edge_faces(e, 0), b = m.edge_faces(e, 1);
      const double angle = fold_angle_deg(obj.V, p, q, third_vertex(m.F, a, p, q), third_vertex(m.F, b, p, q));
      err_max = std::max(err_max, std::abs(angle - k));
    }
    EXPECT_DOUBLE_EQ(s["crease_angle_error_deg"]["max"].get<double>(), err_max) << "step " << k;
    EXPECT_DOUBLE_EQ(s["strain"]["max"].get<double>(), strain_max) << "step " << k;
    EXPECT_LE(err_max, 0.01);
    EXPECT_LE(strain_max, 1e-9);
  }
  EXPECT_FALSE(fs::exists(m_dir / "out" / step_file_name(11)));
}

TEST_F(FoldRun, ThreadCountGivesTheSameBytes) {
  const fs::path mesh = arc_mesh();
  ASSERT_EQ(run(mesh.string() + " -o " + (m_dir / "t1").string() + " --max-angle 6 --threads 1"), 0) << m_err;
  ASSERT_EQ(run(mesh.string() + " -o " + (m_dir / "t2").string() + " --max-angle 6 --threads 2"), 0) << m_err;
  const auto a = outputs(m_dir / "t1"), b = outputs(m_dir / "t2");
  ASSERT_EQ(a.size(), 7u + 3u);
  EXPECT_TRUE(a == b);
}

TEST_F(FoldRun, ResumeAfterAStopOrAKillGivesTheSameBytes) {
  const fs::path mesh = arc_mesh();
  const std::string opts = " --max-angle 8";
  ASSERT_EQ(run(mesh.string() + " -o " + (m_dir / "whole").string() + opts), 0) << m_err;
  const auto whole = outputs(m_dir / "whole");

  // A run that stops after step 3, then resumes.
  const std::string sliced = (m_dir / "sliced").string();
  ASSERT_EQ(run(mesh.string() + " -o " + sliced + opts + " --stop-after 3"), 0) << m_err;
  EXPECT_NE(m_err.find("stopped after step 3"), std::string::npos) << m_err;
  EXPECT_FALSE(fs::exists(fs::path(sliced) / step_file_name(4)));
  EXPECT_EQ(nlohmann::json::parse(read_file(fs::path(sliced) / "report.json"))["status"], "running");
  ASSERT_EQ(run(mesh.string() + " -o " + sliced + opts + " --resume"), 0) << m_err;
  EXPECT_TRUE(outputs(sliced) == whole);

  // A run killed wherever it happens to be, then resumed.
  const std::string killed = (m_dir / "killed").string();
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const int devnull = ::open("/dev/null", O_WRONLY);
    ::dup2(devnull, 2);
    const std::string m = mesh.string();
    ::execl(kTool.c_str(), kTool.c_str(), m.c_str(), "-o", killed.c_str(), "--max-angle", "8", nullptr);
    ::_exit(127);
  }
  for (int i = 0; i < 2000 && !fs::exists(fs::path(killed) / step_file_name(2)); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_EQ(run(mesh.string() + " -o " + killed + opts + " --resume"), 0) << m_err;
  EXPECT_TRUE(outputs(killed) == whole);

  // Resuming a finished run changes nothing.
  ASSERT_EQ(run(mesh.string() + " -o " + killed + opts + " --resume"), 0) << m_err;
  EXPECT_TRUE(outputs(killed) == whole);
}

TEST_F(FoldRun, ResumeRefusesOtherOptionsOrInput) {
  const fs::path mesh = arc_mesh();
  const std::string out = (m_dir / "out").string();
  ASSERT_EQ(run(mesh.string() + " -o " + out + " --max-angle 4 --stop-after 2"), 0) << m_err;
  const auto before = outputs(out);
  EXPECT_EQ(run(mesh.string() + " -o " + out + " --max-angle 5 --resume"), 2);
  EXPECT_NE(m_err.find("different options"), std::string::npos) << m_err;
  const fs::path other = write_mesh("other.fold", arc_crease_sheet(6, 16, 60, 140, 90, {{3, 'V'}}, 90));
  EXPECT_EQ(run(other.string() + " -o " + out + " --max-angle 4 --resume"), 2);
  EXPECT_NE(m_err.find("different input"), std::string::npos) << m_err;
  EXPECT_EQ(run(mesh.string() + " -o " + (m_dir / "empty").string() + " --resume"), 2);
  EXPECT_NE(m_err.find("nothing to resume"), std::string::npos) << m_err;
  EXPECT_TRUE(outputs(out) == before);
  // Threads may differ.
  EXPECT_EQ(run(mesh.string() + " -o " + out + " --max-angle 4 --resume --threads 2"), 0) << m_err;
}

TEST_F(FoldRun, ADivergingStepStopsTheRunAndKeepsTheStepsBefore) {
  const fs::path mesh = arc_mesh();
  const std::string out = (m_dir / "out").string();
  EXPECT_EQ(run(mesh.string() + " -o " + out + " --max-strain 1e-7"), 1);
  // One line naming the input, the step and what diverged.
  EXPECT_EQ(std::count(m_err.begin(), m_err.end(), '\n'), 1) << m_err;
  EXPECT_EQ(m_err.rfind("curvefold-fold: " + mesh.string() + ": step ", 0), 0u) << m_err;
  EXPECT_NE(m_err.find("strain exploded"), std::string::npos) << m_err;
  const nlohmann::json report = nlohmann::json::parse(read_file(fs::path(out) / "report.json"));
  EXPECT_EQ(report["status"], "failed");
  const int stopped = report["stopped_at"].get<int>();
  EXPECT_GE(stopped, 1);
  EXPECT_EQ(report["steps"].size(), static_cast<size_t>(stopped));
  EXPECT_EQ(report["last_complete_step"].get<int>(), stopped - 1);
  EXPECT_NE(report["message"].get<std::string>().find("step " + std::to_string(stopped)), std::string::npos);
  EXPECT_TRUE(fs::exists(fs::path(out) / step_file_name(stopped - 1)));
  EXPECT_FALSE(fs::exists(fs::path(out) / step_file_name(stopped)));
  EXPECT_EQ(io::read_fold(fs::path(out) / "folded.fold").frames.size(), static_cast<size_t>(stopped));
}

TEST_F(FoldRun, BadInputIsOneLineAndWritesNothing) {
  const std::string out = (m_dir / "out").string();
  auto expect_bad = [&](const std::string& args, const std::string& file, const std::string& what) {
    EXPECT_EQ(run(args + " -o " + out), 2) << args;
    EXPECT_EQ(std::count(m_err.begin(), m_err.end(), '\n'), 1) << m_err;
    EXPECT_EQ(m_err.rfind("curvefold-fold: " + file, 0), 0u) << m_err;
    EXPECT_NE(m_err.find(what), std::string::npos) << m_err;
    EXPECT_FALSE(fs::exists(out)) << args;
  };
  const std::string missing = (m_dir / "missing.fold").string();
  expect_bad(missing, missing, "cannot read");
  const fs::path junk = m_dir / "junk.fold";
  write_file_atomic(junk, "{\"vertices_coords\": [[0,0],");
  expect_bad(junk.string(), junk.string(), "malformed JSON");
  io::FoldDocument quads = straight_crease_sheet(2, 2, 20, 20, 'V', 90);
  quads.faces_vertices[0] = {0, 1, 4, 3};
  const fs::path q = write_mesh("quads.fold", quads);
  expect_bad(q.string(), q.string(), "must be triangles");
  io::FoldDocument none = straight_crease_sheet(2, 2, 20, 20, 'V', 90);
  for (char& a : none.edges_assignment)
    if (a == 'V') a = 'F';
  const fs::path n = write_mesh("none.fold", none);
  expect_bad(n.string(), n.string(), "nothing to fold");
  const fs::path good = write_mesh("good.fold", straight_crease_sheet(2, 2, 20, 20, 'V', 90));
  expect_bad(good.string() + " --step 0", "--step", "must be a number in (0, 180] degrees, got \"0\"");
  expect_bad(good.string() + " --step nan", "--step", "must be a number in (0, 180] degrees, got \"nan\"");
  expect_bad(good.string() + " --max-angle 200", "--max-angle", "(0, 180]");
  expect_bad(good.string() + " --stretch-weight -1", "--stretch-weight", "positive");
  expect_bad(good.string() + " --strain-bar -0.01", "--strain-bar", "a number >= 0");
  expect_bad(good.string() + " --threads 0", "--threads", "must be a whole number in [1, 1024]");
}

}  // namespace
}  // namespace cf::fold
