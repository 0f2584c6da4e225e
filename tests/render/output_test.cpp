// EXR and PNG files as other tools read them: channel names and types,
// display and data windows, pixels that round-trip, and atomic writing.

#include "render/exr_output.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "cli_runner.h"
#include "render/png_output.h"
#include "render/texture.h"
#include "test_dir.h"
#include "test_meshes.h"
#include "util/atomic_file.h"

namespace cf::render {
namespace {

using testing::folded_sheet_mesh;
using testing::run_render;

// A film whose every value says where it is, so misplaced pixels show.
Film numbered_film(int w, int h, PixelRect window) {
  Film f(w, h, window);
  for (int y = window.y0; y < window.y1; ++y)
    for (int x = window.x0; x < window.x1; ++x) {
      const size_t i = f.index(x, y);
      for (int c = 0; c < 3; ++c) {
        f.rgb[3 * i + c] = static_cast<float>(x + 0.001 * y + 0.25 * c);
        f.albedo[3 * i + c] = static_cast<float>(0.1 * c + 0.01 * x);
        f.normal[3 * i + c] = static_cast<float>(c == 2 ? 1 : 0.5 * c - 0.001 * y);
      }
      f.alpha[i] = static_cast<float>((x + y) % 2);
      f.depth[i] = static_cast<float>(100 + x * y);
    }
  return f;
}

struct ReadBack {
  Imath::Box2i display, data;
  std::set<std::string> channels;
  std::set<Imf::PixelType> types;
  std::map<std::string, std::vector<float>> pixels;  // data window, row-major
};

ReadBack read_exr_file(const std::filesystem::path& path) {
  Imf::InputFile file(path.c_str());
  ReadBack r;
  r.display = file.header().displayWindow();
  r.data = file.header().dataWindow();
  const int w = r.data.max.x - r.data.min.x + 1, h = r.data.max.y - r.data.min.y + 1;
  Imf::FrameBuffer fb;
  for (auto it = file.header().channels().begin(); it != file.header().channels().end(); ++it) {
    r.channels.insert(it.name());
    r.types.insert(it.channel().type);
    auto& buf = r.pixels[it.name()];
    buf.assign(static_cast<size_t>(w) * h, NAN);
    char* base = reinterpret_cast<char*>(buf.data()) -
                 (static_cast<std::ptrdiff_t>(r.data.min.x) + static_cast<std::ptrdiff_t>(r.data.min.y) * w) * 4;
    fb.insert(it.name(), Imf::Slice(Imf::FLOAT, base, 4, 4 * static_cast<size_t>(w)));
  }
  file.setFrameBuffer(fb);
  file.readPixels(r.data.min.y, r.data.max.y);
  return r;
}

const std::set<std::string> kChannels = {"R",        "G",        "B",        "A",        "albedo.R", "albedo.G",
                                         "albedo.B", "normal.X", "normal.Y", "normal.Z", "depth.Z"};

class OutputTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = cf::test::test_subdir(::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  void TearDown() override { std::filesystem::remove_all(dir); }
  std::filesystem::path dir;
};

TEST_F(OutputTest, ExrHasBeautyAndAovLayersAndKeepsTheDisplayWindow) {
  const PixelRect crop{3, 2, 11, 7};
  const Film film = numbered_film(16, 9, crop);
  for (const bool half : {false, true}) {
    const auto path = dir / (half ? "h.exr" : "f.exr");
    write_exr(path, film, {.half = half});
    const ReadBack r = read_exr_file(path);
    EXPECT_EQ(r.channels, kChannels);
    EXPECT_EQ(r.types, std::set<Imf::PixelType>{half ? Imf::HALF : Imf::FLOAT});
    EXPECT_EQ(r.display.min, Imath::V2i(0, 0));
    EXPECT_EQ(r.display.max, Imath::V2i(15, 8));
    EXPECT_EQ(r.data.min, Imath::V2i(3, 2));
    EXPECT_EQ(r.data.max, Imath::V2i(10, 6));
    const double tol = half ? 1e-3 : 0;  // relative
    for (int y = crop.y0; y < crop.y1; ++y)
      for (int x = crop.x0; x < crop.x1; ++x) {
        const size_t i = film.index(x, y);
        auto near = [&](const char* ch, float expected) {
          const float got = r.pixels.at(ch)[i];
          EXPECT_LE(std::abs(got - expected), tol * std::abs(expected)) << ch << " at " << x << "," << y;
        };
        near("R", film.rgb[3 * i]);
        near("G", film.rgb[3 * i + 1]);
        near("B", film.rgb[3 * i + 2]);
        near("A", film.alpha[i]);
        near("albedo.G", film.albedo[3 * i + 1]);
        near("normal.Y", film.normal[3 * i + 1]);
        near("normal.Z", film.normal[3 * i + 2]);
        near("depth.Z", film.depth[i]);
      }
  }
}

TEST_F(OutputTest, PngIsAnSrgbPreviewWithExposure) {
  Film film(6, 4, {0, 0, 6, 4});
  for (size_t i = 0; i < film.rgb.size(); ++i) film.rgb[i] = 0.15f;
  film.rgb[0] = 50.f;  // clamps
  write_png(dir / "a.png", film);
  write_png(dir / "b.png", film, {.exposure = 2});
  const Image a = read_image(dir / "a.png"), b = read_image(dir / "b.png");
  EXPECT_EQ(a.width, 6);
  EXPECT_EQ(a.height, 4);
  // Decoding the sRGB bytes gives the linear value back to 8-bit precision.
  EXPECT_NEAR(a.at(3, 2)[1], 0.15, 0.004);
  EXPECT_NEAR(b.at(3, 2)[1], 0.6, 0.01);
  EXPECT_EQ(a.at(0, 0)[0], 1.0f);
  const Image raw = read_image(dir / "a.png", true);
  EXPECT_NEAR(raw.at(3, 2)[0], (1.055 * std::pow(0.15, 1 / 2.4) - 0.055), 0.5 / 255);
}

TEST_F(OutputTest, WritingLeavesNoTemporaryFiles) {
  const Film film = numbered_film(4, 4, {0, 0, 4, 4});
  write_exr(dir / "x.exr", film);
  write_png(dir / "x.png", film);
  std::set<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir)) names.insert(e.path().filename().string());
  EXPECT_EQ(names, (std::set<std::string>{"x.exr", "x.png"}));
}

TEST_F(OutputTest, CommandLineCropsAssembleIntoTheFullFrame) {
  io::write_obj(dir / "step.obj", folded_sheet_mesh(16, 8, 3, 35));
  write_file_atomic(dir / "scene.json", R"({
    "camera": {"auto": true, "fov_deg": 30},
    "film": {"width": 64, "height": 48, "spp": 64, "max_depth": 4},
    "environment": {"constant": [0.5, 0.6, 0.7]},
    "lights": [{"type": "sun", "direction": [0.3, -0.5, 1], "irradiance": 3, "angle_deg": 4}],
    "materials": {"m": {"type": "diffuse", "albedo": 0.7}},
    "objects": [{"mesh": "placeholder.obj", "material": "m"}],
    "ground": {"material": "m"}})");
  const std::string common = "'" + (dir / "scene.json").string() + "' --mesh '" + (dir / "step.obj").string() +
                             "' --size 20x14 --spp 2 --seed 3 ";
  auto r = run_render(
      common + "-o '" + (dir / "full.exr").string() + "' --png '" + (dir / "full.png").string() + "'", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const ReadBack full = read_exr_file(dir / "full.exr");
  EXPECT_EQ(full.display.max, Imath::V2i(19, 13));
  EXPECT_EQ(full.data, full.display);
  const Image png = read_image(dir / "full.png");
  EXPECT_EQ(png.width, 20);
  EXPECT_EQ(png.height, 14);

  // Four tiles, rendered apart (different thread counts), cover the frame exactly.
  const char* tiles[] = {"0,0,7,5", "7,0,20,5", "0,5,7,14", "7,5,20,14"};
  size_t covered = 0;
  for (int t = 0; t < 4; ++t) {
    const auto out = dir / ("tile" + std::to_string(t) + ".exr");
    r = run_render(
        common + "--crop " + tiles[t] + " --threads " + std::to_string(1 + t % 2) + " -o '" + out.string() + "'",
        dir);
    ASSERT_EQ(r.status, 0) << r.err;
    const ReadBack tile = read_exr_file(out);
    EXPECT_EQ(tile.display, full.display);
    EXPECT_EQ(tile.channels, kChannels);
    const int tw = tile.data.max.x - tile.data.min.x + 1;
    int diffs = 0;
    for (int y = tile.data.min.y; y <= tile.data.max.y; ++y)
      for (int x = tile.data.min.x; x <= tile.data.max.x; ++x) {
        ++covered;
        for (const auto& ch : kChannels)
          diffs += tile.pixels.at(ch)[static_cast<size_t>((y - tile.data.min.y) * tw + (x - tile.data.min.x))] !=
                   full.pixels.at(ch)[static_cast<size_t>(y * 20 + x)];
      }
    EXPECT_EQ(diffs, 0) << tiles[t];
  }
  EXPECT_EQ(covered, 20u * 14u);
}

// --depfile: a make rule naming both outputs and every file the scene read,
// with the blank in a folder name escaped, written only after the frame.
TEST_F(OutputTest, DepfileNamesTheOutputsAndEveryFileRead) {
  const auto sub = dir / "my scans";
  std::filesystem::create_directories(sub);
  io::write_obj(sub / "step 1.obj", folded_sheet_mesh(4, 2, 1, 30));
  Film film(2, 2, {0, 0, 2, 2});
  film.rgb.assign(film.rgb.size(), 0.5f);
  write_exr(sub / "grain.exr", film);
  write_file_atomic(sub / "scene.json", R"({
    "camera": {"auto": true}, "film": {"width": 8, "height": 6, "spp": 1},
    "environment": {"constant": [1, 1, 1]},
    "materials": {"m": {"type": "diffuse", "front_texture": "grain.exr"}},
    "objects": [{"mesh": "placeholder.obj", "material": "m"}]})");
  const auto r = run_render("'" + (sub / "scene.json").string() + "' --mesh '" + (sub / "step 1.obj").string() +
                                "' -o '" + (sub / "f.exr").string() + "' --png '" + (sub / "f.png").string() +
                                "' --depfile '" + (sub / "f.d").string() + "'",
                            dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string esc = (dir / "my").string() + "\\ scans/";
  EXPECT_EQ(read_file(sub / "f.d"), esc + "f.exr " + esc + "f.png: \\\n  " + esc + "scene.json \\\n  " + esc +
                                        "step\\ 1.obj \\\n  " + esc + "grain.exr\n\n" + esc + "scene.json:\n\n" +
                                        esc + "step\\ 1.obj:\n\n" + esc + "grain.exr:\n");
}

}  // namespace
}  // namespace cf::render
