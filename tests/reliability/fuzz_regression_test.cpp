// Every input the fuzzers ever crashed a reader with (tests/fuzz/regressions/
// READER/*), read again: the reader must answer with a result or a cf::Error,
// never a crash or another exception. The fuzz build runs the same files
// under the sanitizers (scripts/fuzz).

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <map>
#include <string>

#include "io/obj_file.h"
#include "pattern/fold_reader.h"
#include "pattern/svg_reader.h"
#include "render/scene.h"
#include "test_dir.h"
#include "util/atomic_file.h"
#include "util/error.h"

namespace {

namespace fs = std::filesystem;

const std::map<std::string, std::function<void(const std::string&, const fs::path&)>>& readers() {
  static const std::map<std::string, std::function<void(const std::string&, const fs::path&)>> r = {
      {"svg", [](const std::string& t, const fs::path& p) { (void)cf::pattern::read_svg(t, p.string(), {}); }},
      {"fold",
       [](const std::string& t, const fs::path& p) { (void)cf::pattern::read_fold_pattern(t, p.string(), {}); }},
      {"obj", [](const std::string& t, const fs::path& p) { (void)cf::io::parse_obj(t, p.string()); }},
      {"scene", [](const std::string& t,
                   const fs::path& p) { (void)cf::render::parse_scene(t, cf::test::test_path("scene.json")); }},
  };
  return r;
}

TEST(FuzzRegression, EveryFindingIsReadOrRefusedCleanly) {
  const fs::path root = fs::path(CF_SOURCE_DIR) / "tests/fuzz/regressions";
  int files = 0;
  for (const auto& [name, read] : readers()) {
    if (!fs::is_directory(root / name)) continue;
    for (const auto& e : fs::directory_iterator(root / name)) {
      if (!e.is_regular_file()) continue;
      ++files;
      const std::string text = cf::read_file(e.path());
      try {
        read(text, e.path());
      } catch (const cf::Error& err) {
        EXPECT_EQ(std::string(err.what()).find('\n'), std::string::npos) << e.path() << ": " << err.what();
      } catch (const std::exception& other) {
        ADD_FAILURE() << e.path() << ": not a cf::Error: " << other.what();
      }
    }
  }
  EXPECT_GT(files, 0) << "no regression inputs found under " << root;
  std::printf("%d regression inputs replayed\n", files);
}

}  // namespace
