#pragma once
// One fresh folder per test, for every module's tests. ctest runs each test
// in its own process, many at once (-j, --repeat), so nothing a test writes
// may have a name another test could also write: every file goes under
// test_dir(), which is unique to the running test and process.

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <string>

namespace cf::test {

namespace detail {

inline std::filesystem::path& current_test_dir() {
  static std::filesystem::path dir;
  return dir;
}

// Removes a passing test's folder when it ends; a failing test's stays, and
// its path is in the test's output, so it can be looked at.
class TestDirCleaner : public ::testing::EmptyTestEventListener {
  void OnTestEnd(const ::testing::TestInfo& info) override {
    std::filesystem::path& dir = current_test_dir();
    if (dir.empty()) return;
    std::error_code ec;
    if (info.result()->Passed()) std::filesystem::remove_all(dir, ec);
    dir.clear();
  }
};

inline const bool kCleanerRegistered = [] {
  ::testing::UnitTest::GetInstance()->listeners().Append(new TestDirCleaner);
  return true;
}();

}  // namespace detail

/// The running test's own folder, created empty on the first call of the
/// test and the same path on later calls: TMP/curvefold-tests/SUITE.TEST-PID-N
/// (N counts the process's tests, so a repeated test in one process is fresh too).
inline std::filesystem::path test_dir() {
  static std::atomic<int> counter{0};
  std::filesystem::path& dir = detail::current_test_dir();
  if (dir.empty()) {
    (void)detail::kCleanerRegistered;
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = info ? std::string(info->test_suite_name()) + "." + info->name() : "no-test";
    for (char& c : name)
      if (c == '/') c = '_';  // parameterised tests
    dir = std::filesystem::path(::testing::TempDir()) / "curvefold-tests" /
          (name + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
  }
  return dir;
}

/// test_dir() / name.
inline std::filesystem::path test_path(const std::string& name) { return test_dir() / name; }

/// A fresh empty folder test_dir() / name.
inline std::filesystem::path test_subdir(const std::string& name) {
  const std::filesystem::path dir = test_path(name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace cf::test
