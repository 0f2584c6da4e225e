// curvefold-fold and curvefold-render killed (SIGKILL) early, in the middle
// and while writing: what is left never holds a partial file under a final
// name, and a rerun (--resume for fold) ends with the bytes of a run that
// was never interrupted; the rerun removes the killed run's temporary files
// but not those of a writer still running.

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <regex>

#include "io/fold_document.h"
#include "io/obj_file.h"
#include "pipeline.h"

namespace cf::test {
namespace {

// AtomicPath's temporary names: NAME.tmp-HOST-PID-tSTART-N.EXT.
const std::regex kTemp(R"(.*\.tmp-.+-\d+-t\d+-\d+.*)");

// The temporary file of `stem` + `ext` that process `pid` of this host,
// started at `start` (clock ticks after boot), would write in `dir`, made now.
fs::path temp_of(pid_t pid, std::uint64_t start, const fs::path& dir, const std::string& stem,
                 const std::string& ext) {
  char host[256] = {};
  gethostname(host, sizeof host - 1);
  const fs::path p =
      dir / (stem + ".tmp-" + host + "-" + std::to_string(pid) + "-t" + std::to_string(start) + "-0" + ext);
  write_file_atomic(p, "being written");
  return p;
}

// The pid of a process that has ended (and was reaped).
pid_t ended_pid() {
  const pid_t pid = fork();
  if (pid == 0) _exit(0);
  waitpid(pid, nullptr, 0);
  return pid;
}

// The temporary files in `dir`, by name.
std::vector<std::string> temps_in(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (std::regex_match(e.path().filename().string(), kTemp)) out.push_back(e.path().filename().string());
  return out;
}

// Every file under a final name in a killed fold folder reads back whole.
void expect_fold_files_whole(const fs::path& dir, int vertices) {
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (std::regex_match(name, kTemp)) continue;  // never looks finished
    SCOPED_TRACE(name);
    if (name.rfind("step_", 0) == 0) {
      EXPECT_EQ(io::read_obj(e.path()).V.rows(), vertices);
    } else if (name == "folded.fold") {
      EXPECT_GE(io::read_fold(e.path()).frames.size(), 1u);
    } else if (name == "report.json" || name == "state.json") {
      EXPECT_NO_THROW((void)nlohmann::json::parse(read_file(e.path())));
    } else {
      ADD_FAILURE() << "unexpected file " << name;
    }
  }
}

TEST(KilledRun, FoldKilledEarlyMidStepAndWhileWritingResumesToTheSameBytes) {
  const fs::path mesh = curved_mesh();
  const int vertices = static_cast<int>(io::read_fold(mesh).vertices_coords.rows());
  const std::string angle = "12";
  const fs::path whole = test_subdir("whole");
  ASSERT_EQ(run_tool(tool("curvefold-fold") + " " + q(mesh) + " -o " + q(whole) + " --max-angle " + angle,
                     test_path("whole.txt"))
                .status,
            0);
  const auto golden = fold_outputs(whole);
  ASSERT_GE(golden.size(), 5u);

  struct Kill {
    std::string name;
    std::string part;  // kill when the nth file whose name has this is created; "" = after a delay
    int nth;
    int delay_ms;
  };
  const std::vector<Kill> kills = {
      {"early", "", 0, 0},                 // before it has read its input
      {"first temp file", ".tmp-", 1, 0},  // writing step_000.obj
      {"mid-run", "step_", 4, 0},          // step 3 being written, others done
      {"writing folded.fold", "folded.tmp-", 3, 0},
      {"writing state.json", "state.tmp-", 5, 0},
  };
  int hit = 0;
  for (const Kill& k : kills) {
    SCOPED_TRACE(k.name);
    const fs::path out = test_subdir("killed-" + std::to_string(&k - kills.data()));
    const pid_t pid = spawn({tool("curvefold-fold"), mesh.string(), "-o", out.string(), "--max-angle", angle});
    ASSERT_GT(pid, 0);
    bool killed = false;
    if (k.part.empty()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(k.delay_ms));
      killed = kill_now(pid);
    } else {
      killed = kill_at_creation(pid, out, k.part, k.nth);
    }
    hit += killed;
    expect_fold_files_whole(out, vertices);
    // Resume where a state was saved, else start again (nothing to resume).
    const std::string resume = fs::exists(out / "state.json") ? " --resume" : "";
    // Beside what the kill left, a temp of a writer that ended, one of a
    // writer that ended long ago and whose pid is now this test's (another
    // start time), and one of a writer still running (this test).
    temp_of(ended_pid(), 1, out, "report", ".json");
    const std::uint64_t started = process_start_time(getpid());
    temp_of(getpid(), started + 1, out, "report", ".json");
    const fs::path live = temp_of(getpid(), started, out, "report", ".json");
    const ToolRun r =
        run_tool(tool("curvefold-fold") + " " + q(mesh) + " -o " + q(out) + " --max-angle " + angle + resume,
                 test_path("rerun.txt"));
    ASSERT_EQ(r.status, 0) << r.err;
    // The ended writers' temporary files are gone, the live writer's stays;
    // every file under a final name equals the uninterrupted run's.
    EXPECT_EQ(temps_in(out), std::vector<std::string>{live.filename().string()});
    fs::remove(live);
    EXPECT_TRUE(fold_outputs(out) == golden);
  }
  // The kills must have landed while the tool ran, or the test shows nothing.
  EXPECT_GE(hit, 4) << "kills that came before the tool ended";
}

TEST(KilledRun, RenderKilledEarlyMidRenderAndWhileWritingRerunsToTheSameBytes) {
  const fs::path dir = test_dir();
  const fs::path scene = dir / "scene.json";
  io::ObjMesh sheet;
  sheet.V.resize(4, 3);
  sheet.V << -1, -1, 0, 1, -1, 0, 1, 1, 0.5, -1, 1, 0;
  sheet.F.resize(2, 3);
  sheet.F << 0, 1, 2, 0, 2, 3;
  io::write_obj(dir / "sheet.obj", sheet);
  write_file_atomic(scene,
                    R"({"camera": {"auto": true}, "film": {"width": 160, "height": 120, "spp": 16},
    "environment": {"constant": [0.5, 0.5, 0.5]},
    "lights": [{"type": "quad", "corner": [-1, -1, 3], "u": [2, 0, 0], "v": [0, 2, 0], "radiance": [5, 5, 5]}],
    "materials": {"paper": {"type": "paper"}}, "objects": [{"mesh": "sheet.obj", "material": "paper"}]})");
  auto render_args = [&](const fs::path& out) {
    return std::vector<std::string>{tool("curvefold-render"),     scene.string(), "-o",
                                    (out / "frame.exr").string(), "--png",        (out / "frame.png").string()};
  };
  auto command = [](const std::vector<std::string>& a) {
    std::string c;
    for (const auto& s : a) c += q(s) + " ";
    return c;
  };
  const fs::path whole = test_subdir("whole");
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(run_tool(command(render_args(whole)), test_path("whole.txt")).status, 0);
  const int ms = static_cast<int>(
      std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - t0).count());
  const auto golden = files_in(whole);
  ASSERT_EQ(golden.size(), 2u);

  struct Kill {
    std::string name;
    std::string part;
    int delay_ms;
  };
  const std::vector<Kill> kills = {{"early", "", 0},
                                   {"mid-render", "", ms / 2},
                                   {"writing the EXR", "frame.tmp-", 0},
                                   {"writing the PNG", "frame.tmp-", 0}};
  int hit = 0;
  for (const Kill& k : kills) {
    SCOPED_TRACE(k.name);
    const fs::path out = test_subdir("killed-" + std::to_string(&k - kills.data()));
    const pid_t pid = spawn(render_args(out));
    ASSERT_GT(pid, 0);
    const bool killed = k.part.empty()
                            ? (std::this_thread::sleep_for(std::chrono::milliseconds(k.delay_ms)), kill_now(pid))
                            : kill_at_creation(pid, out, k.part, k.name == "writing the PNG" ? 2 : 1);
    hit += killed;
    // Under the final names only whole files: the golden bytes or nothing.
    for (const auto& [name, bytes] : files_in(out))
      if (!std::regex_match(name, kTemp)) EXPECT_EQ(bytes, golden.at(name)) << name;
    // Beside what the kill left, a temp of a writer that ended, one of a
    // writer that ended long ago and whose pid is now this test's (another
    // start time), and one of a writer still running (this test).
    temp_of(ended_pid(), 1, out, "frame", ".exr");
    const std::uint64_t started = process_start_time(getpid());
    temp_of(getpid(), started + 1, out, "frame", ".exr");
    const fs::path live = temp_of(getpid(), started, out, "frame", ".exr");
    ASSERT_EQ(run_tool(command(render_args(out)), test_path("rerun.txt")).status, 0);
    EXPECT_EQ(temps_in(out), std::vector<std::string>{live.filename().string()});
    fs::remove(live);
    EXPECT_TRUE(files_in(out) == golden);
  }
  EXPECT_GE(hit, 3) << "kills that came before the tool ended";
}

}  // namespace
}  // namespace cf::test
