// libFuzzer target: SVG crease patterns (pattern::read_svg).
#include <cstddef>
#include <cstdint>
#include <string>

#include "pattern/svg_reader.h"
#include "util/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)cf::pattern::read_svg(text, "fuzz.svg", {});
  } catch (const cf::Error&) {
  }
  return 0;
}
