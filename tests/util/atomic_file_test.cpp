#include "util/atomic_file.h"

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "test_dir.h"
#include "util/error.h"

namespace fs = std::filesystem;

namespace {
fs::path scratch(const std::string& name) {
  fs::path d = cf::test::test_path(name);
  fs::create_directories(d);
  return d;
}
size_t file_count(const fs::path& d) {
  return static_cast<size_t>(std::distance(fs::directory_iterator(d), fs::directory_iterator()));
}
}  // namespace

TEST(AtomicFile, WritesAndReadsBack) {
  const fs::path d = scratch("write");
  cf::write_file_atomic(d / "a.txt", "hello");
  EXPECT_EQ(cf::read_file(d / "a.txt"), "hello");
  EXPECT_EQ(file_count(d), 1u);  // no temporary left beside it
}

TEST(AtomicFile, UncommittedTempIsRemoved) {
  const fs::path d = scratch("abandon");
  {
    cf::AtomicPath p(d / "out.exr");
    EXPECT_EQ(p.temp().extension(), ".exr");
    cf::write_file_atomic(p.temp(), "partial");
    EXPECT_TRUE(fs::exists(p.temp()));
  }
  EXPECT_EQ(file_count(d), 0u);
  EXPECT_FALSE(fs::exists(d / "out.exr"));
}

// A child process that leaves the temporary file of `target` as a killed
// writer would (no destructor runs), then waits until `release` is closed
// (hold = true) or ends at once. Returns its pid once the temporary exists.
pid_t child_writing(const fs::path& target, bool hold, int release[2]) {
  int ready[2];
  if (pipe(ready) != 0 || pipe(release) != 0) return -1;
  const pid_t pid = fork();
  if (pid == 0) {
    close(ready[0]);
    close(release[1]);
    auto* p = new cf::AtomicPath(target);  // never destroyed: the temp stays
    std::ofstream(p->temp()) << "partial";
    char c = 1;
    (void)!write(ready[1], &c, 1);
    if (hold) (void)!read(release[0], &c, 1);  // returns when the parent closes its end
    _exit(0);
  }
  close(ready[1]);
  close(release[0]);
  char c = 0;
  (void)!read(ready[0], &c, 1);
  close(ready[0]);
  return pid;
}

TEST(AtomicFile, StaleTempsOfEndedWritersGoLiveOnesStay) {
  const fs::path d = scratch("stale");
  int dead_release[2], live_release[2];
  const pid_t dead = child_writing(d / "out.exr", false, dead_release);
  ASSERT_GT(dead, 0);
  ASSERT_EQ(waitpid(dead, nullptr, 0), dead);  // ended and reaped
  close(dead_release[1]);
  const pid_t live = child_writing(d / "out.exr", true, live_release);
  ASSERT_GT(live, 0);
  cf::write_file_atomic(d / "other.txt", "kept");  // no temp, a final name
  cf::AtomicPath mine(d / "out.exr");              // this process's own temp
  std::ofstream(mine.temp()) << "mine";
  ASSERT_EQ(file_count(d), 4u);

  // Only the ended writer's temp goes; a target the caller did not name is not looked at.
  EXPECT_TRUE(cf::remove_stale_temps(d, [](const std::string& n) { return n == "x.exr"; }).empty());
  const auto removed = cf::remove_stale_temps(d / "out.exr");
  ASSERT_EQ(removed.size(), 1u);
  EXPECT_NE(removed[0].filename().string().find("-" + std::to_string(dead) + "-"), std::string::npos)
      << removed[0];
  EXPECT_EQ(file_count(d), 3u);
  EXPECT_TRUE(fs::exists(mine.temp()));

  // Killed, not yet reaped (a zombie): its writer has ended too.
  kill(live, SIGKILL);
  siginfo_t info{};
  ASSERT_EQ(waitid(P_PID, static_cast<id_t>(live), &info, WEXITED | WNOWAIT), 0);
  EXPECT_EQ(cf::remove_stale_temps(d / "out.exr").size(), 1u);
  waitpid(live, nullptr, 0);
  close(live_release[1]);
  EXPECT_EQ(file_count(d), 2u);  // other.txt and this process's temp
  EXPECT_TRUE(fs::exists(mine.temp()));
}

// A temp named as the writer `pid` started at `start` would name it, beside `target`.
fs::path temp_named(const fs::path& target, long pid, std::uint64_t start) {
  char host[256] = {};
  gethostname(host, sizeof host - 1);
  const fs::path p = target.parent_path() / (target.stem().string() + ".tmp-" + host + "-" + std::to_string(pid) +
                                             "-t" + std::to_string(start) + "-0" + target.extension().string());
  std::ofstream(p) << "partial";
  return p;
}

TEST(AtomicFile, StaleTempsOfAReusedPidGo) {
  const fs::path d = scratch("reused-pid");
  int release[2];
  const pid_t live = child_writing(d / "out.exr", true, release);
  ASSERT_GT(live, 0);
  const std::uint64_t started = cf::process_start_time(live);
  ASSERT_GT(started, 0u);
  EXPECT_EQ(cf::process_start_time(live), started);  // one process, one start time
  // The live child's own temp names its start time.
  ASSERT_EQ(file_count(d), 1u);
  const fs::path childs = fs::directory_iterator(d)->path();
  EXPECT_NE(childs.filename().string().find("-" + std::to_string(live) + "-t" + std::to_string(started) + "-"),
            std::string::npos)
      << childs;
  // Temps of writers that ended long ago and whose pids are now the live
  // child's and this process's: their start times differ from the running ones.
  const fs::path reused = temp_named(d / "out.exr", live, started + 1);
  const fs::path reused_self = temp_named(d / "out.exr", ::getpid(), cf::process_start_time(::getpid()) + 1);
  cf::AtomicPath mine(d / "out.exr");  // this process's own temp, in use
  std::ofstream(mine.temp()) << "mine";
  ASSERT_EQ(file_count(d), 4u);

  auto removed = cf::remove_stale_temps(d / "out.exr");
  std::sort(removed.begin(), removed.end());
  std::vector<fs::path> expected = {reused, reused_self};
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(removed, expected);
  EXPECT_TRUE(fs::exists(childs));
  EXPECT_TRUE(fs::exists(mine.temp()));
  close(release[1]);
  ASSERT_EQ(waitpid(live, nullptr, 0), live);
  EXPECT_EQ(cf::process_start_time(live), 0u);  // ended: no start time
  // Now ended, the child's temp goes too.
  EXPECT_EQ(cf::remove_stale_temps(d / "out.exr"), std::vector<fs::path>{childs});
}

TEST(AtomicFile, StaleTempsWithoutAStartTimeAreJudgedByThePid) {
  const fs::path d = scratch("no-start-time");
  const pid_t dead = fork();
  if (dead == 0) _exit(0);
  ASSERT_EQ(waitpid(dead, nullptr, 0), dead);
  char host[256] = {};
  gethostname(host, sizeof host - 1);
  // NAME.tmp-HOST-PID-N.EXT, as written before the start time was recorded.
  const fs::path ended = d / ("out.tmp-" + std::string(host) + "-" + std::to_string(dead) + "-0.exr");
  const fs::path live = d / ("out.tmp-" + std::string(host) + "-" + std::to_string(::getpid()) + "-0.exr");
  std::ofstream(ended) << "partial";
  std::ofstream(live) << "partial";
  EXPECT_EQ(cf::remove_stale_temps(d / "out.exr"), std::vector<fs::path>{ended});
  EXPECT_TRUE(fs::exists(live));
}

TEST(AtomicFile, StaleTempsOfAnotherHostStay) {
  const fs::path d = scratch("other-host");
  // A temp written on another machine sharing the folder: its pid says nothing here.
  const fs::path foreign = d / "out.tmp-some-other-host.example-999999-t12345-0.exr";
  const fs::path foreign_old = d / "out.tmp-some-other-host.example-999999-0.exr";  // without a start time
  std::ofstream(foreign) << "partial";
  std::ofstream(foreign_old) << "partial";
  EXPECT_TRUE(cf::remove_stale_temps(d / "out.exr").empty());
  EXPECT_TRUE(fs::exists(foreign));
  EXPECT_TRUE(fs::exists(foreign_old));
}

TEST(AtomicFile, ReadMissingNamesFile) {
  try {
    cf::read_file("/nonexistent/x.fold");
    FAIL();
  } catch (const cf::Error& e) {
    EXPECT_EQ(e.file(), "/nonexistent/x.fold");
    EXPECT_NE(std::string(e.what()).find("/nonexistent/x.fold: cannot read"), std::string::npos);
  }
}

TEST(Error, FormatsFileWhatWhere) {
  const cf::Error e("p.svg", "bad colour", "path12");
  EXPECT_STREQ(e.what(), "p.svg: bad colour (path12)");
}
