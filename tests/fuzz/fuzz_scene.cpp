// libFuzzer target: scene files (render::parse_scene), read as if they sat in
// a folder holding a small sheet.obj, so the seeds' "mesh" entries load and
// the fuzzer reaches past them.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "render/scene.h"
#include "util/error.h"

namespace {
std::filesystem::path g_scene;

// The folder goes when the run ends (libFuzzer exits through exit() at its
// time or run limit), so smoke runs leave nothing in the temporary folder;
// a crash keeps it beside the crash input.
void remove_folder() {
  std::error_code ignored;
  std::filesystem::remove_all(g_scene.parent_path(), ignored);
}
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const auto dir = std::filesystem::temp_directory_path() / ("curvefold-fuzz-scene-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "sheet.obj") << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
                                      "f 1/1 2/2 3/3\nf 1/1 3/3 4/4\n";
  g_scene = dir / "fuzz.json";
  std::atexit(remove_folder);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)cf::render::parse_scene(text, g_scene);
  } catch (const cf::Error&) {
  }
  return 0;
}
