// Rigid-foldable straight patterns drawn the way designers draw them (every
// crease M or V with its flat-folded target, 180°) fold along their rigid
// mode with default options: curvefold-mesh then curvefold-fold, the crease
// angles of report.json against the closed-form kinematics at every step.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>

#include "drawn_fold.h"
#include "test_dir.h"
#include "util/atomic_file.h"

namespace {

namespace fs = std::filesystem;

double rad(double deg) { return deg * std::numbers::pi / 180; }
double deg(double rad) { return rad * 180 / std::numbers::pi; }

// Meshes patterns/NAME.svg coarsely (the rigid mode does not need a fine
// mesh; it keeps the test fast) and folds it with default options.
nlohmann::json folded_report(const std::string& name, const fs::path& dir, const std::string& fold_args = "") {
  const fs::path svg = fs::path(CF_SOURCE_DIR) / "patterns" / (name + ".svg");
  const cf::test::DrawnFold run = cf::test::mesh_and_fold(svg, dir, " --max-edge 20", " " + fold_args);
  EXPECT_EQ(run.mesh.status, 0) << run.mesh.err;
  EXPECT_EQ(run.fold.status, 0) << run.fold.err;
  return nlohmann::json::parse(cf::read_file(dir / "out" / "report.json"));
}

// Per step: line id -> its figures.
std::map<std::string, nlohmann::json> lines_of(const nlohmann::json& step) {
  std::map<std::string, nlohmann::json> out;
  for (const auto& l : step["lines"]) out[l["id"].get<std::string>()] = l;
  return out;
}

// Largest |measured − expected| over a line's edges.
double line_error(const nlohmann::json& line, double expected) {
  return std::max(std::abs(line["min_deg"].get<double>() - expected),
                  std::abs(line["max_deg"].get<double>() - expected));
}

// Sectors 70°, 50°, 110°, 130° counter-clockwise from major-a: the majors
// fold equally, tan(ρ_minor/2) = cos((α+β)/2) / cos((α−β)/2) · tan(ρ_major/2).
TEST(Fidelity, DegreeFourVertexFollowsItsClosedFormAtEveryStep) {
  const nlohmann::json r = folded_report("degree4-vertex", cf::test::test_subdir("d4"));
  ASSERT_EQ(r["status"], "complete");
  ASSERT_EQ(r["steps"].size(), 91u);
  const double k = std::cos(rad(60)) / std::cos(rad(10));
  double worst = 0, strain = 0;
  for (const auto& step : r["steps"]) {
    auto L = lines_of(step);
    ASSERT_EQ(L.size(), 4u);
    const double major = step["angle_deg"].get<double>();  // major-a, the longest line, drives
    const double minor = deg(2 * std::atan(k * std::tan(rad(major) / 2)));
    const std::map<std::string, double> expected{
        {"major-a", major}, {"major-b", major}, {"minor-m", -minor}, {"minor-v", minor}};
    for (const auto& [id, angle] : expected) worst = std::max(worst, line_error(L.at(id), angle));
    strain = std::max(strain, step["strain"]["max"].get<double>());
  }
  std::printf("degree-4 vertex: worst crease error %.4g deg, max strain %.3g\n", worst, strain);
  EXPECT_LE(worst, 0.1);
  EXPECT_LE(strain, 1e-5);
}

// Zigzag lines at a = 60° to the straight lines: tan(ρ_straight/2) =
// cos(a) · tan(ρ_zigzag/2); every panel stays flat.
TEST(Fidelity, MiuraOriPatchFollowsItsKinematicsAtEveryStep) {
  const fs::path dir = cf::test::test_subdir("miura");
  const nlohmann::json r = folded_report("miura-4x4", dir);
  ASSERT_EQ(r["status"], "complete");
  ASSERT_EQ(r["steps"].size(), 91u);
  double worst = 0, strain = 0;
  for (const auto& step : r["steps"]) {
    const double zig = step["angle_deg"].get<double>();
    const double straight = deg(2 * std::atan(std::cos(rad(60)) * std::tan(rad(zig) / 2)));
    int n = 0;
    for (const auto& l : step["lines"]) {
      const std::string id = l["id"];
      const double sign = l["scheduled_deg"].get<double>() < 0 ? -1 : 1;
      worst = std::max(worst, line_error(l, sign * (id.rfind("zigzag", 0) == 0 ? zig : straight)));
      ++n;
    }
    ASSERT_EQ(n, 15);  // 3 zigzags, 3 straight lines of 4 segments
    strain = std::max(strain, step["strain"]["max"].get<double>());
  }
  std::printf("Miura-ori 4x4: worst crease error %.4g deg, max strain %.3g\n", worst, strain);
  EXPECT_LE(worst, 0.1);
  EXPECT_LE(strain, 1e-5);
  // Panels flat: every facet (triangulation) edge of the last frame within
  // 0.1° of flat.
  const nlohmann::json mesh = nlohmann::json::parse(cf::read_file(dir / "mesh.fold"));
  const nlohmann::json folded = nlohmann::json::parse(cf::read_file(dir / "out" / "folded.fold"));
  const auto& X = folded["file_frames"].back()["vertices_coords"];
  std::map<std::pair<int, int>, std::vector<int>> third;  // edge -> opposite vertices
  for (const auto& f : mesh["faces_vertices"])
    for (int i = 0; i < 3; ++i) {
      int a = f[i], b = f[(i + 1) % 3];
      third[{std::min(a, b), std::max(a, b)}].push_back(f[(i + 2) % 3]);
    }
  auto p = [&](int v) { return std::array<double, 3>{X[v][0], X[v][1], X[v][2]}; };
  double bend = 0;
  for (size_t e = 0; e < mesh["edges_vertices"].size(); ++e) {
    if (mesh["edges_assignment"][e] != "F") continue;
    const int a = mesh["edges_vertices"][e][0], b = mesh["edges_vertices"][e][1];
    const auto& t = third[{std::min(a, b), std::max(a, b)}];
    if (t.size() != 2) continue;
    // Angle between the two triangles' normals.
    auto normal = [&](int c) {
      const auto A = p(a), B = p(b), C = p(c);
      const double u[3] = {B[0] - A[0], B[1] - A[1], B[2] - A[2]}, w[3] = {C[0] - A[0], C[1] - A[1], C[2] - A[2]};
      std::array<double, 3> n{u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
      const double l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      for (double& x : n) x /= l;
      return n;
    };
    const auto n0 = normal(t[0]), n1 = normal(t[1]);
    // The faces lie on either side of a-b, so flat means opposite-facing cross products.
    const double c = -(n0[0] * n1[0] + n0[1] * n1[1] + n0[2] * n1[2]);
    bend = std::max(bend, deg(std::acos(std::min(1.0, std::max(-1.0, c)))));
  }
  std::printf("Miura-ori 4x4: largest facet-edge bend at 90 deg %.4g deg\n", bend);
  EXPECT_LE(bend, 0.1);
}

// Today's exact model stays available: with --creases rigid every crease is
// held at the driving angle (all four at 90° at the last step), which the
// vertex cannot take rigidly, so the sheet strains.
TEST(Fidelity, RigidCreasesHoldEveryCreaseAtTheDrivingAngle) {
  const nlohmann::json r =
      folded_report("degree4-vertex", cf::test::test_subdir("rigid"), "--creases rigid --max-angle 20");
  ASSERT_EQ(r["status"], "complete");
  EXPECT_EQ(r["model"]["crease_model"], "rigid");
  const auto last = lines_of(r["steps"].back());
  for (const auto& [id, l] : last) EXPECT_NEAR(std::abs(l["mean_deg"].get<double>()), 20, 0.5) << id;
  EXPECT_GT(r["steps"].back()["strain"]["max"].get<double>(), 1e-4);
}

}  // namespace
