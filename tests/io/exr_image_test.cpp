#include "io/exr_image.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "io/exr_tiles.h"
#include "io/output_diff.h"
#include "test_dir.h"
#include "util/error.h"

namespace {

// A 7×5 image with a float channel and a half channel; values differ per pixel.
cf::io::ExrImage image(cf::io::ExrWindow data) {
  cf::io::ExrImage im;
  im.display_window = {0, 0, 7, 5};
  im.data_window = data;
  cf::io::ExrChannel r{"R", false, {}}, z{"depth.Z", true, {}};
  for (int y = data.y0; y < data.y1; ++y)
    for (int x = data.x0; x < data.x1; ++x) {
      r.values.push_back(std::sin(1.0f + static_cast<float>(x * 5 + y)) / 3.0f);
      z.values.push_back(static_cast<float>(x + 10 * y) * 0.25f);  // exact in half
    }
  im.channels = {r, z};
  return im;
}

bool same_bits(const cf::io::ExrImage& a, const cf::io::ExrImage& b) {
  if (!(a.data_window == b.data_window) || a.channels.size() != b.channels.size()) return false;
  for (size_t c = 0; c < a.channels.size(); ++c)
    if (a.channels[c].values.size() != b.channels[c].values.size() ||
        std::memcmp(a.channels[c].values.data(), b.channels[c].values.data(),
                    a.channels[c].values.size() * sizeof(float)) != 0)
      return false;
  return true;
}

}  // namespace

TEST(ExrImage, RoundTripKeepsWindowsTypesAndBits) {
  const auto path = cf::test::test_path("crop.exr");
  const cf::io::ExrImage a = image({2, 1, 6, 4});
  cf::io::write_exr(path, a);
  const cf::io::ExrImage b = cf::io::read_exr(path);
  EXPECT_EQ(b.display_window, a.display_window);
  EXPECT_EQ(b.data_window, a.data_window);
  ASSERT_EQ(b.channels.size(), 2u);
  EXPECT_EQ(b.channels[0].name, "R");  // OpenEXR keeps channels in name order
  EXPECT_FALSE(b.channels[0].half);
  EXPECT_EQ(b.channels[1].name, "depth.Z");
  EXPECT_TRUE(b.channels[1].half);
  EXPECT_TRUE(same_bits(a, b));
}

TEST(ExrImage, UnreadableFileIsAnErrorNamingIt) {
  const auto path = cf::test::test_path("not.exr");
  std::FILE* f = std::fopen(path.c_str(), "w");
  std::fputs("not an exr", f);
  std::fclose(f);
  try {
    cf::io::read_exr(path);
    FAIL() << "no error";
  } catch (const cf::Error& e) {
    EXPECT_EQ(e.file(), path.string());
  }
}

TEST(ExrTiles, StripsAndColumnsAssembleToTheWholeImageBitForBit) {
  const cf::io::ExrImage whole = image({0, 0, 7, 5});
  // Three uneven strips, given out of order, and a 2×2 grid.
  const auto strips = cf::io::assemble_tiles({image({0, 3, 7, 5}), image({0, 0, 7, 1}), image({0, 1, 7, 3})});
  EXPECT_TRUE(same_bits(strips, whole));
  const auto grid =
      cf::io::assemble_tiles({image({0, 0, 3, 2}), image({3, 0, 7, 2}), image({0, 2, 3, 5}), image({3, 2, 7, 5})});
  EXPECT_TRUE(same_bits(grid, whole));
}

TEST(ExrTiles, OverlapsGapsAndMismatchedChannelsAreRefused) {
  EXPECT_THROW(cf::io::assemble_tiles({image({0, 0, 7, 3}), image({0, 2, 7, 5})}),
               cf::Error);  // overlap
  EXPECT_THROW(cf::io::assemble_tiles({image({0, 0, 7, 2}), image({0, 3, 7, 5})}),
               cf::Error);  // gap
  cf::io::ExrImage other = image({0, 2, 7, 5});
  other.channels[1].half = false;
  EXPECT_THROW(cf::io::assemble_tiles({image({0, 0, 7, 2}), other}), cf::Error);
  EXPECT_THROW(cf::io::assemble_tiles({}), cf::Error);
}

TEST(ExrDiff, ReportsLargestChannelDifferenceAndPixel) {
  const auto a = cf::test::test_path("a.exr"), b = cf::test::test_path("b.exr");
  cf::io::ExrImage im = image({0, 0, 7, 5});
  cf::io::write_exr(a, im);
  EXPECT_TRUE(cf::io::diff_outputs(a, a).equal);
  im.channels[0].values[2 * 7 + 4] += 0.5f;  // pixel (4, 2)
  cf::io::write_exr(b, im);
  const auto r = cf::io::diff_outputs(a, b);
  EXPECT_FALSE(r.equal);
  ASSERT_EQ(r.findings.size(), 1u);
  EXPECT_NE(r.findings[0].find("channel R pixel 4,2 differs by 0.5"), std::string::npos) << r.findings[0];
  EXPECT_NEAR(r.pixel.value, 0.5, 1e-6);
  EXPECT_NE(cf::io::diff_summary(r).find("max pixel difference 0.5 at a.exr channel R pixel 4,2"),
            std::string::npos)
      << cf::io::diff_summary(r);
  cf::io::DiffOptions loose;
  loose.pixel_tolerance = 0.6;
  loose.pixel_rmse_tolerance = 0.1;  // 0.5 / sqrt(35) = 0.085
  EXPECT_TRUE(cf::io::diff_outputs(a, b, loose).equal);
  loose.pixel_rmse_tolerance = 0.08;
  EXPECT_FALSE(cf::io::diff_outputs(a, b, loose).equal);
  // Another data window is a difference by itself.
  cf::io::write_exr(b, image({0, 1, 7, 5}));
  const auto w = cf::io::diff_outputs(a, b);
  EXPECT_FALSE(w.equal);
  EXPECT_NE(w.findings.at(0).find("data window"), std::string::npos);
}
