#include "pattern/read_pattern.h"

#include "pattern/fold_reader.h"
#include "pattern/svg_reader.h"
#include "util/atomic_file.h"
#include "util/error.h"
#include "util/text.h"

namespace cf::pattern {

CreasePattern read_pattern(const std::filesystem::path& path, const PatternOptions& options) {
  const std::string name = path.string();
  const std::string ext = lowercase(path.extension().string());
  const std::string text = read_file(path);
  if (ext == ".svg") return read_svg(text, name, options);
  if (ext == ".fold") return read_fold_pattern(text, name, options);
  // No telling extension: the first significant character says which.
  const std::string_view content = trim(text);
  if (content.empty()) throw Error(name, "empty file");
  if (content.front() == '<') return read_svg(text, name, options);
  if (content.front() == '{') return read_fold_pattern(text, name, options);
  throw Error(name, "neither SVG nor FOLD (expected a .svg or .fold file, or content starting with '<' or '{')");
}

}  // namespace cf::pattern
