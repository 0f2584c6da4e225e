// libFuzzer target: FOLD crease patterns (pattern::read_fold_pattern).
#include <cstddef>
#include <cstdint>
#include <string>

#include "pattern/fold_reader.h"
#include "util/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)cf::pattern::read_fold_pattern(text, "fuzz.fold", {});
  } catch (const cf::Error&) {
  }
  return 0;
}
