#include <gtest/gtest.h>

#include <string>

#include "io/output_diff.h"
#include "test_dir.h"
#include "util/atomic_file.h"

namespace {

std::string report(const std::string& status, double strain, int steps, double seconds) {
  std::string s = R"({"input": "/somewhere/mesh.fold", "status": ")" + status + R"(", "steps": [)";
  for (int k = 0; k < steps; ++k)
    s += std::string(k ? "," : "") + R"({"step": )" + std::to_string(k) + R"(, "strain": {"max": )" +
         std::to_string(strain * k) + R"(}, "converged": true, "seconds": )" + std::to_string(seconds) + "}";
  return s + R"(], "run": {"threads": 1, "seconds_total": )" + std::to_string(seconds) + "}}";
}

cf::io::DiffResult compare(const std::string& a, const std::string& b, const cf::io::DiffOptions& o = {}) {
  const auto pa = cf::test::test_path("a/report.json"), pb = cf::test::test_path("b/report.json");
  std::filesystem::create_directories(pa.parent_path());
  std::filesystem::create_directories(pb.parent_path());
  cf::write_file_atomic(pa, a);
  cf::write_file_atomic(pb, b);
  return cf::io::diff_outputs(pa, pb, o);
}

}  // namespace

TEST(ReportDiff, TimingsAndInputPathAreNotCompared) {
  const auto r = compare(report("complete", 1e-3, 3, 1.5), report("complete", 1e-3, 3, 9.0));
  EXPECT_TRUE(r.equal) << (r.findings.empty() ? "" : r.findings[0]);
}

TEST(ReportDiff, FiguresWithinTheRelativeTolerance) {
  cf::io::DiffOptions o;
  o.report_rel_tolerance = 1e-3;
  EXPECT_TRUE(compare(report("complete", 1e-3, 3, 0), report("complete", 1.0005e-3, 3, 0), o).equal);
  const auto r = compare(report("complete", 1e-3, 3, 0), report("complete", 1.01e-3, 3, 0), o);
  EXPECT_FALSE(r.equal);
  ASSERT_EQ(r.findings.size(), 2u);  // steps 1 and 2
  EXPECT_EQ(r.findings[1].rfind("report.json: steps[2].strain.max 0.002 vs 0.00202", 0), 0u) << r.findings[1];
  // steps 1 and 2 differ by the same 1% (which is reported first depends on rounding).
  EXPECT_NE(cf::io::diff_summary(r).find("(relative) 0.0099"), std::string::npos) << cf::io::diff_summary(r);
  EXPECT_NE(cf::io::diff_summary(r).find("].strain.max"), std::string::npos) << cf::io::diff_summary(r);
}

TEST(ReportDiff, StatusAndStepCountExactly) {
  const auto s = compare(report("complete", 1e-3, 3, 0), report("failed", 1e-3, 3, 0));
  EXPECT_FALSE(s.equal);
  EXPECT_EQ(s.findings.at(0), R"(report.json: status "complete" vs "failed")");
  const auto n = compare(report("complete", 1e-3, 3, 0), report("complete", 1e-3, 2, 0));
  EXPECT_FALSE(n.equal);
  EXPECT_EQ(n.findings.at(0), "report.json: steps 3 vs 2 entries");
}

TEST(ReportDiff, IgnoredKeysAreLeftOutWhereverTheyOccur) {
  // The same figures but another "converged" at step 1 and strain everywhere:
  // ignoring "strain" leaves "converged" to be found, ignoring both passes.
  std::string b = report("complete", 2e-3, 3, 0);
  const auto at = b.find(R"("converged": true)", b.find(R"("step": 1)"));
  b.replace(at, 17, R"("converged": false)");
  cf::io::DiffOptions o;
  o.ignored_keys = {"strain"};
  const auto r = compare(report("complete", 1e-3, 3, 0), b, o);
  EXPECT_FALSE(r.equal);
  ASSERT_EQ(r.findings.size(), 1u) << r.findings[0];
  EXPECT_EQ(r.findings[0], "report.json: steps[1].converged true vs false");
  o.ignored_keys.push_back("converged");
  EXPECT_TRUE(compare(report("complete", 1e-3, 3, 0), b, o).equal);
}
