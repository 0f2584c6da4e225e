#include "util/atomic_file.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "test_dir.h"
#include "util/error.h"

namespace fs = std::filesystem;

namespace {
fs::path scratch(const std::string& name) {
  fs::path d = cf::test::test_path(name);
  fs::create_directories(d);
  return d;
}
size_t file_count(const fs::path& d) {
  return static_cast<size_t>(std::distance(fs::directory_iterator(d), fs::directory_iterator()));
}
}  // namespace

TEST(AtomicFile, WritesAndReadsBack) {
  const fs::path d = scratch("write");
  cf::write_file_atomic(d / "a.txt", "hello");
  EXPECT_EQ(cf::read_file(d / "a.txt"), "hello");
  EXPECT_EQ(file_count(d), 1u);  // no temporary left beside it
}

TEST(AtomicFile, UncommittedTempIsRemoved) {
  const fs::path d = scratch("abandon");
  {
    cf::AtomicPath p(d / "out.exr");
    EXPECT_EQ(p.temp().extension(), ".exr");
    cf::write_file_atomic(p.temp(), "partial");
    EXPECT_TRUE(fs::exists(p.temp()));
  }
  EXPECT_EQ(file_count(d), 0u);
  EXPECT_FALSE(fs::exists(d / "out.exr"));
}

TEST(AtomicFile, ReadMissingNamesFile) {
  try {
    cf::read_file("/nonexistent/x.fold");
    FAIL();
  } catch (const cf::Error& e) {
    EXPECT_EQ(e.file(), "/nonexistent/x.fold");
    EXPECT_NE(std::string(e.what()).find("/nonexistent/x.fold: cannot read"), std::string::npos);
  }
}

TEST(Error, FormatsFileWhatWhere) {
  const cf::Error e("p.svg", "bad colour", "path12");
  EXPECT_STREQ(e.what(), "p.svg: bad colour (path12)");
}
