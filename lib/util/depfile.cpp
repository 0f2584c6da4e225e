// GNU make splits rule lines at blanks and ':' and starts comments at '#';
// a backslash before any of them makes it part of the name, and "$$" is a
// literal '$'. A backslash that precedes one of these characters in the name
// itself is doubled, so it is not read as the escape.

#include "util/depfile.h"

#include <algorithm>

#include "util/atomic_file.h"
#include "util/error.h"

namespace cf {

std::string make_escaped(const std::string& name) {
  auto special = [](char c) { return c == ' ' || c == '\t' || c == '#' || c == ':'; };
  std::string out;
  out.reserve(name.size() + 8);
  for (size_t i = 0; i < name.size(); ++i) {
    const char c = name[i];
    if (c == '\n' || c == '\r')
      throw Error(name, "a file name with a line break cannot be written to a make rule");
    if (c == '$') {
      out += "$$";
    } else if (special(c)) {
      out += '\\';
      out += c;
    } else if (c == '\\') {
      // Backslashes before a special character escape themselves.
      size_t j = i;
      while (j < name.size() && name[j] == '\\') ++j;
      const bool before_special = j < name.size() && special(name[j]);
      out.append(before_special ? 2 * (j - i) : j - i, '\\');
      i = j - 1;
    } else {
      out += c;
    }
  }
  return out;
}

std::string make_rule(const std::vector<std::filesystem::path>& targets,
                      const std::vector<std::filesystem::path>& prerequisites) {
  std::string rule;
  for (const auto& t : targets) rule += (rule.empty() ? "" : " ") + make_escaped(t.string());
  rule += ':';
  std::vector<std::filesystem::path> seen;
  for (const auto& p : prerequisites) {
    if (std::find(seen.begin(), seen.end(), p) != seen.end()) continue;
    seen.push_back(p);
    rule += " \\\n  " + make_escaped(p.string());
  }
  rule += "\n";
  for (const auto& p : seen) rule += "\n" + make_escaped(p.string()) + ":\n";
  return rule;
}

void write_depfile(const std::filesystem::path& depfile, const std::vector<std::filesystem::path>& targets,
                   const std::vector<std::filesystem::path>& prerequisites) {
  write_file_atomic(depfile, make_rule(targets, prerequisites));
}

}  // namespace cf
