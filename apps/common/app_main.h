#pragma once
// The frame of every curvefold tool: parses the command line, runs the tool's
// body and turns whatever ends it into one line on stderr and an exit status.
//
//   0  the body returned 0 (or --help)
//   1  the run failed on good input: the body threw RunFailed or returned 1
//   2  bad input or options: cf::Error, a CLI11 parse or check error, or any
//      other std::exception (out of memory, an unforeseen filesystem error)
//
// Every line reads "TOOL: message" with any line breaks in the message folded.

#include <CLI/CLI.hpp>
#include <functional>
#include <stdexcept>
#include <string>

namespace cf::app {

/// Thrown by a tool's body when the computation failed on good input (a fold
/// step diverged): exit 1; the message is the line printed.
class RunFailed : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Parses argv into `app`, then runs `body` and returns the exit status above.
int run_app(const std::string& tool, CLI::App& app, int argc, char** argv, const std::function<int()>& body);

/// Prints "TOOL: message" on stderr (one line) for a tool's own reports.
void say(const std::string& tool, const std::string& message);

}  // namespace cf::app
