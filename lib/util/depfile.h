#pragma once
// Make dependency files (as `cc -MD` writes them): "TARGETS: PREREQUISITES",
// so a Makefile that includes them reruns a tool when any file it read
// changed. Names are escaped the way GNU make reads them back.

#include <filesystem>
#include <string>
#include <vector>

namespace cf {

/// `name` as one word of a make rule: space, tab, '#', ':' and '\' before
/// them escaped with '\', '$' doubled. Throws cf::Error for a newline, which
/// make cannot read in a file name.
std::string make_escaped(const std::string& name);

/// The rule "t1 t2: p1 p2 ...\n" (a repeated prerequisite listed once), then
/// an empty rule "p:" for each prerequisite (as `cc -MP`), so that a file the
/// scene no longer reads, once deleted, makes the targets stale rather than
/// stopping make with "no rule to make target".
std::string make_rule(const std::vector<std::filesystem::path>& targets,
                      const std::vector<std::filesystem::path>& prerequisites);

/// Writes make_rule() to `depfile` atomically; throws cf::Error naming it.
void write_depfile(const std::filesystem::path& depfile, const std::vector<std::filesystem::path>& targets,
                   const std::vector<std::filesystem::path>& prerequisites);

}  // namespace cf
