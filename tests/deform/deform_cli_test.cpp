// curvefold-deform as a user runs it: bad input gives one line naming the
// file and item, exit 2 and no output; good runs are byte-deterministic.

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "test_dir.h"
#include "tool_run.h"
#include "util/atomic_file.h"

namespace fs = std::filesystem;

namespace {

using cf::ToolRun;

ToolRun deform(const std::string& args) {
  const fs::path err = cf::test::test_path("stderr.txt");
  return cf::run_tool(std::string(CF_BIN_DIR) + "/curvefold-deform " + args + " >/dev/null", err);
}

fs::path file(const std::string& name, const std::string& text) {
  const fs::path p = cf::test::test_path(name);
  cf::write_file_atomic(p, text);
  return p;
}

const std::string kQuad = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 1 3 4\n";

// Expects exit 2, exactly `line` (plus newline) on stderr, and neither output written.
void expect_bad(const std::string& args, const std::string& line) {
  SCOPED_TRACE(args);
  const fs::path out = cf::test::test_dir() / "out.obj", report = cf::test::test_dir() / "report.json";
  fs::remove(out);
  fs::remove(report);
  const ToolRun r = deform(args + " -o " + out.string() + " --report " + report.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "curvefold-deform: " + line + "\n");
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(report));
  for (const auto& e : fs::directory_iterator(cf::test::test_dir()))
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
}

}  // namespace

TEST(DeformCli, BadInputOneLineExit2NothingWritten) {
  const std::string missing = (cf::test::test_dir() / "missing.obj").string();
  expect_bad(missing, missing + ": cannot read: no such file");
  const fs::path fin =
      file("fin.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nf 1 2 3\nf 2 1 4\nf 1 2 5\n");
  expect_bad(fin.string(), fin.string() + ": non-manifold edge in 3 faces (edge 0-1, faces 0, 1, 2)");
  const fs::path flat = file("flat.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n2 0 0\n0 1 0\n3 0 1 3\n3 0 2 1\n");
  expect_bad(flat.string(), flat.string() + ": degenerate face: zero area (0, 2, 1) (face 1)");
  const fs::path quad = file("quad.obj", kQuad);

  const fs::path range = file("range.json", R"({"fixed": [{"vertices": [0, 1, 7]}]})");
  expect_bad(quad.string() + " --constraints " + range.string(),
             range.string() + ": vertex index 7 out of range (4 vertices) (fixed[0].vertices[2])");
  const fs::path frange = file("frange.json", R"({"handles": [{"faces": [2], "transform": {}}]})");
  expect_bad(quad.string() + " --constraints " + frange.string(),
             frange.string() + ": face index 2 out of range (2 faces) (handles[0].faces[0])");
  const fs::path overlap = file("overlap.json", R"({"fixed": [{"faces": [0]}],
      "handles": [{"vertices": [0, 1, 2, 3], "transform": {"translate": [0, 0, 1]}}]})");
  expect_bad(quad.string() + " --constraints " + overlap.string(),
             overlap.string() + ": handle overlaps a fixed region (handles[0] and fixed[0], face 0)");
  const fs::path malformed = file("malformed.json", "{\"fixed\": [}");
  {
    SCOPED_TRACE("malformed");
    const ToolRun r = deform(quad.string() + " --constraints " + malformed.string() + " -o " +
                             (cf::test::test_dir() / "m.obj").string());
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err.rfind("curvefold-deform: " + malformed.string() + ": malformed JSON: syntax error", 0), 0u)
        << r.err;
    EXPECT_NE(r.err.find(" (line 1)\n"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1);
    EXPECT_FALSE(fs::exists(cf::test::test_dir() / "m.obj"));
  }
  const fs::path unknown = file(
      "unknown.json",
      R"({"handles": [{"faces": [0], "transform": {"rotate": {"axis": [0,0,1], "angle_deg": 5, "centre": [0,0,0]}}}]})");
  expect_bad(quad.string() + " --constraints " + unknown.string(),
             unknown.string() + ": unknown key 'centre' (handles[0].transform.rotate.centre)");
  const std::string nofile = (cf::test::test_dir() / "nofile.json").string();
  expect_bad(quad.string() + " --constraints " + nofile, nofile + ": cannot read: no such file");
  expect_bad("", "give a MESH or --generate bar|plane|cylinder|sphere");
  expect_bad(quad.string() + " --generate bar", "give either a MESH or --generate, not both");
  expect_bad("--generate plane --segments 0", "--segments: must be a whole number in [1, 1000000], got \"0\"");
  {
    SCOPED_TRACE("bad option value");
    const ToolRun r = deform("--generate torus -o " + (cf::test::test_dir() / "t.obj").string());
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err.rfind("curvefold-deform: --generate: ", 0), 0u) << r.err;
    EXPECT_FALSE(fs::exists(cf::test::test_dir() / "t.obj"));
  }
}

TEST(DeformCli, ScrambleSameSeedSameBytesAnyThreads) {
  const std::string base = "--generate sphere --segments 24,12 --scramble 11 --iterations 20";
  const fs::path a = cf::test::test_dir() / "a.obj", b = cf::test::test_dir() / "b.obj",
                 c = cf::test::test_dir() / "c.obj", in = cf::test::test_dir() / "in.obj",
                 report = cf::test::test_dir() / "scramble.json";
  ASSERT_EQ(deform(base + " --threads 1 -o " + a.string() + " --write-input " + in.string() + " --report " +
                   report.string())
                .status,
            0);
  ASSERT_EQ(deform(base + " --threads 2 -o " + b.string()).status, 0);
  ASSERT_EQ(deform(base + " --threads 1 -o " + c.string()).status, 0);
  const std::string ta = cf::read_file(a);
  EXPECT_EQ(ta, cf::read_file(b));
  EXPECT_EQ(ta, cf::read_file(c));
  // Output keeps the input's vertex and face lists (faces byte-identical).
  const std::string tin = cf::read_file(in);
  EXPECT_EQ(std::count(ta.begin(), ta.end(), 'v'), std::count(tin.begin(), tin.end(), 'v'));
  EXPECT_EQ(ta.substr(ta.find("\nf ")), tin.substr(tin.find("\nf ")));

  const auto j = nlohmann::json::parse(cf::read_file(report));
  EXPECT_EQ(j["faces"], 24 * 11 * 2);
  ASSERT_EQ(j["solves"].size(), 1u);
  const auto& its = j["solves"][0]["iterations"];
  ASSERT_GE(its.size(), 1u);
  for (const auto& it : its)
    for (const char* k : {"iteration", "energy", "lambda", "halvings", "refactored", "assembly_s",
                          "factorization_s", "solve_s", "projection_s"})
      EXPECT_TRUE(it.contains(k)) << k;
  EXPECT_EQ(j["scramble"]["seed"], 11);
  // The shape came back (ShapeEdit tests the 3,000-face case), and the
  // figure is consistent with the two it is made of.
  EXPECT_LE(j["scramble"]["max_deviation_aligned_relative"].get<double>(), 1e-3);
  EXPECT_NEAR(j["scramble"]["max_deviation_aligned_relative"].get<double>(),
              j["scramble"]["max_deviation_aligned"].get<double>() / j["bbox_diagonal"].get<double>(), 1e-15);
  EXPECT_LE(j["scramble"]["max_deviation_aligned"].get<double>(), j["scramble"]["max_deviation"].get<double>());
}

TEST(DeformCli, BendDemoFromTheReadme) {
  const fs::path out = cf::test::test_dir() / "bend.obj";
  const ToolRun r = deform("--generate bar --constraints " + std::string(CF_SOURCE_DIR) +
                           "/scenes/deform/bend-bar.json -o " + out.string());
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(out));
  EXPECT_NE(r.err.find("converged"), std::string::npos) << r.err;
}
