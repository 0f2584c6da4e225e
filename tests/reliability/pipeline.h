#pragma once
// What the reliability tests share: the built tools, a small curved-crease
// mesh to fold and render, tool runs in the foreground or as a child to kill,
// and output folders read back as name -> bytes.

#include <fcntl.h>
#include <signal.h>
#include <sys/inotify.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "test_dir.h"
#include "tool_run.h"
#include "util/atomic_file.h"

namespace cf::test {

namespace fs = std::filesystem;

/// The built tool `name` (curvefold-mesh, ...).
inline std::string tool(const std::string& name) { return std::string(CF_BIN_DIR) + "/" + name; }

/// Quotes `s` for the shell.
inline std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

/// Every regular file under `dir`, relative name -> bytes.
inline std::map<std::string, std::string> files_in(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file())
      // Huge (sparse) inputs of the bad-input tests by size: they are never written.
      out[fs::relative(e.path(), dir).string()] =
          e.file_size() > (64u << 20) ? "size " + std::to_string(e.file_size()) : read_file(e.path());
  return out;
}

/// files_in() of a fold folder, report.json without what differs between
/// equal runs (timings, the input's path).
inline std::map<std::string, std::string> fold_outputs(const fs::path& dir) {
  auto out = files_in(dir);
  if (auto it = out.find("report.json"); it != out.end()) {
    nlohmann::json j = nlohmann::json::parse(it->second);
    j.erase("run");
    j.erase("input");
    j.erase("seconds_total");
    for (auto& s : j["steps"]) s.erase("seconds");
    it->second = j.dump();
  }
  return out;
}

/// A small mesh of patterns/curved-crease.svg (coarse, so folds are quick),
/// made once per test in the test's folder.
inline fs::path curved_mesh() {
  const fs::path mesh = test_path("curved.fold");
  if (fs::exists(mesh)) return mesh;
  const ToolRun r =
      run_tool(tool("curvefold-mesh") + " " + q(fs::path(CF_SOURCE_DIR) / "patterns/curved-crease.svg") + " -o " +
                   q(mesh) + " --max-edge 25",
               test_path("mesh-stderr.txt"));
  EXPECT_EQ(r.status, 0) << r.err;
  return mesh;
}

/// Starts `args` (args[0] the program) as a child with stdout and stderr
/// sent to /dev/null.
inline pid_t spawn(const std::vector<std::string>& args) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int devnull = ::open("/dev/null", O_WRONLY);
    ::dup2(devnull, 1);
    ::dup2(devnull, 2);
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return pid;
}

/// SIGKILLs `pid` and reaps it; true when it was still running (it had not
/// finished before the kill).
inline bool kill_now(pid_t pid) {
  int status = 0;
  if (::waitpid(pid, &status, WNOHANG) != 0) return false;  // already ended (and reaped)
  ::kill(pid, SIGKILL);
  ::waitpid(pid, &status, 0);
  return true;
}

/// Waits until the `nth` (1-based) file whose name contains `part` is
/// created in `dir` (inotify, so the kill lands while that file is being
/// written), then SIGKILLs `pid`. True when the kill came before the child
/// ended.
inline bool kill_at_creation(pid_t pid, const fs::path& dir, const std::string& part, int nth) {
  const int fd = ::inotify_init1(IN_NONBLOCK);
  const int wd = fd >= 0 ? ::inotify_add_watch(fd, dir.c_str(), IN_CREATE) : -1;
  int seen = 0;
  bool hit = false;
  alignas(inotify_event) char buf[4096];
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (wd >= 0 && !hit && std::chrono::steady_clock::now() < until) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n <= 0) {
      int status = 0;
      if (::waitpid(pid, &status, WNOHANG) == pid) {  // ended before the file came
        ::close(fd);
        return false;
      }
      std::this_thread::sleep_for(std::chrono::microseconds(50));
      continue;
    }
    for (char* p = buf; p < buf + n;) {
      const auto* e = reinterpret_cast<const inotify_event*>(p);
      if (e->len && std::string(e->name).find(part) != std::string::npos && ++seen == nth) hit = true;
      p += sizeof(inotify_event) + e->len;
    }
  }
  const bool running = kill_now(pid);
  if (fd >= 0) ::close(fd);
  return hit && running;
}

}  // namespace cf::test
