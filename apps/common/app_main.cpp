#include "app_main.h"

#include <cstdio>
#include <new>

#include "util/error.h"

namespace cf::app {
namespace {

std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

}  // namespace

void say(const std::string& tool, const std::string& message) {
  std::fprintf(stderr, "%s: %s\n", tool.c_str(), one_line(message).c_str());
}

int run_app(const std::string& tool, CLI::App& app, int argc, char** argv, const std::function<int()>& body) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    say(tool, e.what());
    return kExitBadInput;
  } catch (const Error& e) {  // a file check: "FILE: cannot read: ..."
    say(tool, e.what());
    return kExitBadInput;
  }
  try {
    return body();
  } catch (const RunFailed& e) {
    say(tool, e.what());
    return kExitFailed;
  } catch (const Error& e) {
    say(tool, e.what());
    return kExitBadInput;
  } catch (const std::bad_alloc&) {
    say(tool, "out of memory");
    return kExitBadInput;
  } catch (const std::exception& e) {
    say(tool, e.what());
    return kExitBadInput;
  } catch (...) {
    say(tool, "unknown error");
    return kExitBadInput;
  }
}

}  // namespace cf::app
