// Scene files: what each key does, and that every malformed input is one
// line naming the file and the JSON path, exit 2, nothing written.

#include "render/scene.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "cli_runner.h"
#include "render/camera.h"
#include "render/exr_output.h"
#include "render/film.h"
#include "test_dir.h"
#include "test_meshes.h"
#include "util/atomic_file.h"
#include "util/error.h"

namespace cf::render {
namespace {

using testing::folded_sheet_mesh;
using testing::last_line;
using testing::run_render;
using testing::sphere_mesh;

const char* kGood = R"({
  "camera": {"eye": [0, -4, 2], "target": [0, 0, 0], "up": [0, 0, 1], "fov_deg": 35},
  "film": {"width": 16, "height": 12, "spp": 2, "seed": 0, "max_depth": 3},
  "environment": {"constant": [1, 1, 1]},
  "lights": [{"type": "quad", "corner": [0, 0, 3], "u": [1, 0, 0], "v": [0, 1, 0], "radiance": [5, 5, 5]}],
  "materials": {"paper": {"type": "paper"}, "grey": {"type": "diffuse", "albedo": [0.6, 0.6, 0.6]}},
  "objects": [{"mesh": "sheet.obj", "material": "grey"}]})";

class SceneTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = cf::test::test_subdir(::testing::UnitTest::GetInstance()->current_test_info()->name());
    io::write_obj(dir / "sheet.obj", folded_sheet_mesh(10, 6, 2, 30));
    io::write_obj(dir / "sphere.obj", sphere_mesh(2, 8, 16));
  }
  void TearDown() override { std::filesystem::remove_all(dir); }
  std::filesystem::path write(const std::string& name, const std::string& text) {
    write_file_atomic(dir / name, text);
    return dir / name;
  }
  // The scene text with `from` replaced by `to` (which must occur).
  static std::string edit(std::string s, const std::string& from, const std::string& to) {
    const auto p = s.find(from);
    EXPECT_NE(p, std::string::npos) << from;
    if (p != std::string::npos) s.replace(p, from.size(), to);
    return s;
  }
  std::filesystem::path dir;
};

// What the renderer reports it read (for --depfile): the scene, each mesh,
// each image texture and the environment map, and the --mesh replacement in
// place of objects[0].mesh.
TEST_F(SceneTest, ListsEveryFileItRead) {
  Film film(2, 2, {0, 0, 2, 2});
  film.rgb.assign(film.rgb.size(), 0.5f);
  write_exr(dir / "paper.exr", film);
  write_exr(dir / "sky.exr", film);
  std::string text = edit(kGood, R"("constant": [1, 1, 1])", R"("map": "sky.exr")");
  text = edit(text, R"("albedo": [0.6, 0.6, 0.6])", R"("front_texture": "paper.exr")");
  text = edit(text, R"([{"mesh": "sheet.obj", "material": "grey"}])",
              R"([{"mesh": "sheet.obj", "material": "grey"}, {"mesh": "sphere.obj", "material": "paper"}])");
  const auto scene = write("scene.json", text);
  const std::vector<std::filesystem::path> read = load_scene(scene).inputs;
  const std::vector<std::filesystem::path> expected{scene, dir / "paper.exr", dir / "sheet.obj",
                                                    dir / "sphere.obj", dir / "sky.exr"};
  EXPECT_EQ(std::vector<std::filesystem::path>(read.begin(), read.begin() + 1), std::vector{scene});
  auto sorted = [](std::vector<std::filesystem::path> v) {
    std::sort(v.begin(), v.end());
    return v;
  };
  EXPECT_EQ(sorted(read), sorted(expected));

  SceneOverrides ov;
  ov.mesh = dir / "step.obj";
  io::write_obj(*ov.mesh, folded_sheet_mesh(10, 6, 2, 45));
  const auto replaced = load_scene(scene, ov).inputs;
  EXPECT_EQ(std::count(replaced.begin(), replaced.end(), dir / "sheet.obj"), 0) << "objects[0].mesh is not read";
  EXPECT_EQ(std::count(replaced.begin(), replaced.end(), dir / "step.obj"), 1);
  EXPECT_EQ(replaced.size(), read.size());
}

TEST_F(SceneTest, ReadsTheIssueFormAndFramesMeshesAutomatically) {
  const Scene s = load_scene(write("scene.json", kGood));
  EXPECT_EQ(s.film.width, 16);
  EXPECT_EQ(s.quads.size(), 1u);
  EXPECT_EQ(s.materials.size(), 2u);
  EXPECT_FALSE(s.camera.auto_frame);

  // Auto-framing: every vertex of the mesh lies inside the field of view.
  for (const std::string cam : {R"("camera": {"auto": true, "fov_deg": 30})",
                                R"("camera": {"direction": [1, 0.2, 0.1], "fov_deg": 50})"}) {
    const std::string text =
        edit(kGood, R"("camera": {"eye": [0, -4, 2], "target": [0, 0, 0], "up": [0, 0, 1], "fov_deg": 35})", cam);
    for (const char* mesh : {"sheet.obj", "sphere.obj"}) {
      const Scene a = load_scene(write("auto.json", edit(text, "sheet.obj", mesh)));
      ASSERT_TRUE(a.camera.auto_frame);
      const Eigen::Vector3d fwd = (a.camera.target - a.camera.eye).normalized();
      const Eigen::Vector3d right = fwd.cross(a.camera.up).normalized(), up = right.cross(fwd);
      const double tv = std::tan(a.camera.fov_deg * std::numbers::pi / 360),
                   th = tv * a.film.width / a.film.height;
      double fill = 0;
      for (Eigen::Index i = 0; i < a.meshes[0].V.rows(); ++i) {
        const Eigen::Vector3d d = a.meshes[0].V.row(i).transpose() - a.camera.eye;
        const double z = d.dot(fwd);
        ASSERT_GT(z, 0);
        EXPECT_LE(std::abs(d.dot(right) / z), th);
        EXPECT_LE(std::abs(d.dot(up) / z), tv);
        fill = std::max({fill, std::abs(d.dot(up) / z) / tv, std::abs(d.dot(right) / z) / th});
      }
      EXPECT_GT(fill, 0.4) << "the mesh should fill a good part of the frame";
    }
  }
}

TEST_F(SceneTest, PaperKeysMirrorPaperParams) {
  const Scene s = parse_scene(edit(kGood, R"("paper": {"type": "paper"})",
                                   R"("paper": {"type": "paper", "thickness": 0.5, "sigma_s": 40, "sigma_a": 0.2,
                                      "g_forward": 0.5, "g_backward": -0.5, "forward_weight": 0.9, "ior_front": 1.4,
                                      "ior_back": 1.6, "roughness_front": 0.3, "roughness_back": 0.6,
                                      "tint_front": [1, 0.9, 0.8], "tint_back": 0.7})"),
                              dir / "scene.json");
  // Named materials are kept in name order: "grey", "paper".
  ASSERT_EQ(s.materials[1].name, "paper");
  const PaperParams& p = s.materials[1].paper;
  EXPECT_EQ(s.materials[1].type, MaterialDesc::Type::kPaper);
  EXPECT_EQ(p.thickness, 0.5);
  EXPECT_EQ(p.sigma_s, 40);
  EXPECT_EQ(p.sigma_a, 0.2);
  EXPECT_EQ(p.g_forward, 0.5);
  EXPECT_EQ(p.g_backward, -0.5);
  EXPECT_EQ(p.forward_weight, 0.9);
  EXPECT_EQ(p.ior_front, 1.4);
  EXPECT_EQ(p.ior_back, 1.6);
  EXPECT_EQ(p.roughness_front, 0.3);
  EXPECT_EQ(p.roughness_back, 0.6);
  EXPECT_EQ(p.tint_front[2], 0.8);
  EXPECT_EQ(p.tint_back[1], 0.7);
  // Defaults are PaperParams' own.
  const Scene d = parse_scene(kGood, dir / "scene.json");
  EXPECT_EQ(d.materials[1].paper.thickness, PaperParams{}.thickness);
  EXPECT_EQ(d.materials[1].paper.roughness_back, PaperParams{}.roughness_back);
}

TEST_F(SceneTest, TextureCoordinatesMapTheFlatPatternToTheUnitSquare) {
  const Scene s = parse_scene(kGood, dir / "scene.json");
  const auto& uv = s.meshes[0].UV;
  ASSERT_EQ(uv.rows(), 3 * s.meshes[0].F.rows());
  EXPECT_DOUBLE_EQ(uv.col(0).minCoeff(), 0);
  EXPECT_DOUBLE_EQ(uv.col(0).maxCoeff(), 1);
  EXPECT_DOUBLE_EQ(uv.col(1).minCoeff(), 0);
  EXPECT_DOUBLE_EQ(uv.col(1).maxCoeff(), 1);
  const Scene k = parse_scene(
      edit(kGood, R"("material": "grey"})", R"("material": "grey", "texture_scale": 0.01})"), dir / "scene.json");
  EXPECT_DOUBLE_EQ(k.meshes[0].UV.col(0).maxCoeff(), 2.0);  // 200 mm · 0.01
  const Scene t = parse_scene(
      edit(kGood, R"("material": "grey"})", R"("material": "grey", "uv_transform": [0, 0.01, 0.5, -0.01, 0, 0]})"),
      dir / "scene.json");
  EXPECT_DOUBLE_EQ(t.meshes[0].UV.col(0).maxCoeff(), 0.5 + 1.4);  // v up to 140 mm
  EXPECT_DOUBLE_EQ(t.meshes[0].UV.col(1).minCoeff(), -2.0);
}

TEST_F(SceneTest, LightsGroundAndOverrides) {
  const std::string text = edit(edit(kGood, R"("lights": [)", R"("lights": [
      {"type": "sun", "direction": [0, 0, 2], "irradiance": [3, 3, 3], "angle_deg": 10},
      {"type": "sun", "direction": [0, 1, 1], "radiance": 100, "angle_deg": 1},
      {"type": "quad", "space": "bounds", "corner": [1, 0, 0], "u": [0, 2, 0], "v": [0, 0, 1], "radiance": 1},)"),
                                R"("objects": [)", R"("ground": {"material": "grey"}, "objects": [)");
  SceneOverrides ov;
  ov.mesh = dir / "sphere.obj";
  ov.width = 33;
  ov.height = 7;
  ov.spp = 5;
  ov.seed = 99;
  ov.max_depth = 2;
  const Scene s = parse_scene(text, dir / "scene.json", ov);
  ASSERT_EQ(s.suns.size(), 2u);
  EXPECT_NEAR(s.suns[0].direction.z(), 1, 1e-15);
  // E = L π sin²(angle/2) both ways.
  const double h0 = 5 * std::numbers::pi / 180, h1 = 0.5 * std::numbers::pi / 180;
  EXPECT_NEAR(s.suns[0].radiance[0] * std::numbers::pi * std::sin(h0) * std::sin(h0), 3, 1e-12);
  EXPECT_NEAR(s.suns[1].irradiance[0], 100 * std::numbers::pi * std::sin(h1) * std::sin(h1), 1e-12);
  // "bounds" space: radii about the bounding-sphere centre (the sphere mesh, radius 2).
  ASSERT_EQ(s.quads.size(), 2u);
  EXPECT_NEAR((s.quads[0].corner - s.bounds_center - Eigen::Vector3d(2, 0, 0)).norm(), 0, 1e-9);
  EXPECT_NEAR(s.quads[0].u.norm(), 4, 1e-9);
  EXPECT_NEAR(s.bounds_radius, 2, 1e-9);
  // The ground defaults to the bottom of the meshes.
  ASSERT_EQ(s.planes.size(), 1u);
  EXPECT_NEAR(s.planes[0].height, -2, 1e-9);
  EXPECT_EQ(s.meshes[0].source, (dir / "sphere.obj").string());
  EXPECT_EQ(s.film.width, 33);
  EXPECT_EQ(s.film.height, 7);
  EXPECT_EQ(s.film.spp, 5);
  EXPECT_EQ(s.film.seed, 99u);
  EXPECT_EQ(s.film.max_depth, 2);
}

TEST_F(SceneTest, LibraryErrorsNameFileAndJsonPath) {
  const std::string file = (dir / "s.json").string();
  auto message = [&](const std::string& text) {
    try {
      parse_scene(text, file);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(edit(kGood, R"("u": [1, 0, 0])", R"("u": [1, 0])")),
            file + ": expected an array of 3 numbers (lights[0].u)");
  EXPECT_EQ(message(edit(kGood, R"("radiance": [5, 5, 5])", R"("radiance": [5, -5, 5])")),
            file + ": colour must not be negative (lights[0].radiance)");
  EXPECT_EQ(message(edit(kGood, R"("type": "quad")", R"("type": "spot")")),
            file + ": unknown light type \"spot\" (quad, sun) (lights[0].type)");
  EXPECT_EQ(message(edit(kGood, R"("type": "paper")", R"("type": "paper", "sigma": 3)")),
            file + ": unknown key 'sigma' (materials.paper.sigma)");
  EXPECT_EQ(message(edit(kGood, R"("width": 16)", R"("width": 0)")), file + ": must be at least 1 (film.width)");
  EXPECT_EQ(message(edit(kGood, R"("fov_deg": 35)", R"("fov_deg": 180)")),
            file + ": must be in (0, 180) (camera.fov_deg)");
  EXPECT_EQ(message(edit(kGood, R"("constant": [1, 1, 1])", R"("constant": [1, 1, 1], "map": "sky.exr")")),
            file + ": give constant or map, not both (environment.map)");
  EXPECT_EQ(message(edit(kGood, R"("mesh": "sheet.obj", )", "")), file + ": missing key 'mesh' (objects[0])");
  EXPECT_EQ(message(edit(kGood, R"("grey": {"type": "diffuse", "albedo": [0.6, 0.6, 0.6]})",
                         R"("grey": {"type": "diffuse", "front_texture": {"type": "checker", "cells": "8"}})")),
            file + ": expected a number or two numbers (materials.grey.front_texture.cells)");
  EXPECT_EQ(message("[1, 2]"), file + ": expected an object, found array (top level)");
}

// The command line: exact one-line messages, exit 2, no output file.
class CliErrorTest : public SceneTest {
 protected:
  void expect_rejected(const std::string& scene_text, const std::string& extra, const std::string& expected) {
    const auto scene = write("scene.json", scene_text);
    const auto out = dir / "out.exr";
    const auto r = run_render(
        "'" + scene.string() + "' -o '" + out.string() + "' --png '" + (dir / "out.png").string() + "' " + extra,
        dir);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(r.err, "curvefold-render: " + expected + "\n");
    EXPECT_FALSE(std::filesystem::exists(out));
    EXPECT_FALSE(std::filesystem::exists(dir / "out.png"));
    for (const auto& e : std::filesystem::directory_iterator(dir))
      EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
  }
  std::string scene_path() const { return (dir / "scene.json").string(); }
};

TEST_F(CliErrorTest, UnknownKey) {
  expect_rejected(edit(kGood, R"("fov_deg": 35)", R"("fov_deg": 35, "fovy": 20)"), "",
                  scene_path() + ": unknown key 'fovy' (camera.fovy)");
  expect_rejected(edit(kGood, R"("seed": 0,)", R"("seed": 0, "samples": 3,)"), "",
                  scene_path() + ": unknown key 'samples' (film.samples)");
}

TEST_F(CliErrorTest, BadTypes) {
  expect_rejected(edit(kGood, R"("spp": 2)", R"("spp": "many")"), "",
                  scene_path() + ": expected an integer, found string (film.spp)");
  expect_rejected(edit(kGood, R"("fov_deg": 35)", R"("fov_deg": "wide")"), "",
                  scene_path() + ": expected a number, found string (camera.fov_deg)");
  expect_rejected(
      edit(kGood, R"("objects": [{"mesh": "sheet.obj", "material": "grey"}])", R"("objects": {"a": 1})"), "",
      scene_path() + ": expected a non-empty array (objects)");
}

TEST_F(CliErrorTest, MissingMesh) {
  // The first mesh is the one --mesh replaces, so its message says to pass one.
  expect_rejected(edit(kGood, "sheet.obj", "nope.obj"), "",
                  scene_path() + ": cannot read mesh \"" + (dir / "nope.obj").string() +
                      "\"; a fold step's OBJ can stand in for it (objects[0].mesh)");
  // A later mesh is not replaced by --mesh: no such advice, with or without it.
  const std::string two =
      edit(kGood, R"({"mesh": "sheet.obj", "material": "grey"})",
           R"({"mesh": "sheet.obj", "material": "grey"}, {"mesh": "nope.obj", "material": "grey"})");
  const std::string second =
      scene_path() + ": cannot read mesh \"" + (dir / "nope.obj").string() + "\" (objects[1].mesh)";
  expect_rejected(two, "", second);
  expect_rejected(two, "--mesh '" + (dir / "sphere.obj").string() + "'", second);
  expect_rejected(kGood, "--mesh '" + (dir / "gone.obj").string() + "'",
                  (dir / "gone.obj").string() + ": cannot read: no such file");
}

// The scenes in scenes/ ship without their default mesh (sheet.obj is made
// by scenes/make_sheet.py, not kept in git). Each is copied into the test's
// directory, so nothing is written to the source tree: without the mesh the
// tool says what to do; with --mesh, or once the sheet is generated, it renders.
TEST_F(CliErrorTest, ShippedScenesNeedAGivenOrGeneratedMesh) {
  const auto out = dir / "out.exr";
  const std::string small = " --size 24x16 --spp 1 --threads 1";
  io::write_obj(dir / "step.obj", folded_sheet_mesh(10, 6, 2, 30));  // with vt, for backlit's texture
  const bool have_python = std::system("python3 --version > /dev/null 2>&1") == 0;
  for (const char* name : {"studio.json", "backlit.json"}) {
    SCOPED_TRACE(name);
    const auto scene = dir / name;
    std::filesystem::copy_file(std::filesystem::path(CF_SOURCE_DIR) / "scenes" / name, scene,
                               std::filesystem::copy_options::overwrite_existing);
    std::filesystem::remove(dir / "sheet.obj");  // SetUp's sheet is not the shipped one
    const std::string args = "'" + scene.string() + "' -o '" + out.string() + "'" + small;

    auto r = run_render(args, dir);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(r.err, "curvefold-render: " + scene.string() + ": cannot read mesh \"" +
                         (dir / "sheet.obj").string() +
                         "\"; a fold step's OBJ can stand in for it (objects[0].mesh)\n");
    EXPECT_FALSE(std::filesystem::exists(out));

    r = run_render(args + " --mesh '" + (dir / "step.obj").string() + "'", dir);
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(std::filesystem::remove(out));

    if (!have_python) continue;
    const std::string make = "python3 '" + std::string(CF_SOURCE_DIR) + "/scenes/make_sheet.py' > '" +
                             (dir / "sheet.obj").string() + "'";
    ASSERT_EQ(std::system(make.c_str()), 0) << make;
    r = run_render(args, dir);
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(std::filesystem::remove(out));
  }
  if (!have_python)
    GTEST_SKIP() << "python3 not found: the scenes were not rendered with scenes/make_sheet.py's sheet";
}

TEST_F(CliErrorTest, NanVertices) {
  write("nan.obj", "v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n");
  expect_rejected(kGood, "--mesh '" + (dir / "nan.obj").string() + "'",
                  (dir / "nan.obj").string() + ": number is not finite (line 3)");
}

TEST_F(CliErrorTest, UnknownMaterial) {
  expect_rejected(edit(kGood, R"("material": "grey")", R"("material": "gold")"), "",
                  scene_path() + ": unknown material \"gold\" (objects[0].material)");
  expect_rejected(edit(kGood, R"("type": "diffuse")", R"("type": "metal")"), "",
                  scene_path() + ": unknown material type \"metal\" (paper, diffuse) (materials.grey.type)");
}

TEST_F(CliErrorTest, MalformedJson) {
  const auto scene = write("scene.json", R"({"camera": {"eye": [0, -4, 2],}})");
  const auto r = run_render("'" + scene.string() + "' -o '" + (dir / "out.exr").string() + "'", dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err.rfind("curvefold-render: " + scene.string() + ": malformed JSON: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("(line 1)"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line";
  EXPECT_FALSE(std::filesystem::exists(dir / "out.exr"));
}

TEST_F(CliErrorTest, ZeroAreaImageAndBadCrop) {
  expect_rejected(kGood, "--size 0x10", "--size: must be WxH in whole pixels, got \"0x10\"");
  expect_rejected(kGood, "--size 20by10", "--size: must be WxH in whole pixels, got \"20by10\"");
  expect_rejected(kGood, "--crop 4,4,4,8", "--crop: crop 4,4,4,8 has zero area (X1, Y1 are exclusive)");
  expect_rejected(kGood, "--crop 0,0,17,12", "--crop: crop 0,0,17,12 outside the 16x12 image");
  expect_rejected(kGood, "--crop 1,2,3", "--crop: expected X0,Y0,X1,Y1 (pixels), got \"1,2,3\"");
}

TEST_F(CliErrorTest, ReportsSamplesPerSecondWhenItWorks) {
  const auto scene = write("scene.json", kGood);
  const auto r = run_render("'" + scene.string() + "' -o '" + (dir / "out.exr").string() + "' --threads 1", dir);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "out.exr"));
  const std::string last = last_line(r.err);
  EXPECT_EQ(last.rfind("curvefold-render: 384 samples in ", 0), 0u) << last;
  EXPECT_NE(last.find(" samples/s, "), std::string::npos) << last;
  EXPECT_NE(last.find(" rays/s"), std::string::npos) << last;
}

}  // namespace
}  // namespace cf::render
