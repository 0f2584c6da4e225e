#pragma once
// Runs the built curvefold-render with arguments and captures its exit
// status and stderr, for tests of what a user sees.

#include <filesystem>
#include <string>

#include "tool_run.h"

namespace cf::render::testing {

using CliResult = ToolRun;

inline CliResult run_render(const std::string& args, const std::filesystem::path& dir) {
  const auto err_file = dir / "stderr.txt";
  CliResult r = run_tool(std::string(CF_BIN_DIR) + "/curvefold-render " + args, err_file);
  std::filesystem::remove(err_file);
  return r;
}

/// The last line of text (without its newline).
inline std::string last_line(const std::string& text) {
  std::string t = text;
  while (!t.empty() && t.back() == '\n') t.pop_back();
  const auto nl = t.rfind('\n');
  return nl == std::string::npos ? t : t.substr(nl + 1);
}

}  // namespace cf::render::testing
