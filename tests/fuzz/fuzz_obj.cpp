// libFuzzer target: Wavefront OBJ meshes (io::parse_obj).
#include <cstddef>
#include <cstdint>
#include <string>

#include "io/obj_file.h"
#include "util/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)cf::io::parse_obj(text, "fuzz.obj");
  } catch (const cf::Error&) {
  }
  return 0;
}
