#pragma once
// Runs a built tool's command line, as tests of what a user sees do: its
// exit status and its stderr, captured through a file. Shared by every
// module's tests (cf_add_module_test puts tests/ on their include path).

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "util/atomic_file.h"

namespace cf {

struct ToolRun {
  int status = -1;  ///< exit status; -1 when the tool did not exit normally
  std::string err;  ///< stderr, whole
};

/// Runs `command` through the shell with its stderr sent to `err_file`
/// (overwritten, left in place).
inline ToolRun run_tool(const std::string& command, const std::filesystem::path& err_file) {
  const int raw = std::system((command + " 2> '" + err_file.string() + "'").c_str());
  ToolRun r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.err = read_file(err_file);
  return r;
}

}  // namespace cf
