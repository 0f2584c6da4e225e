#pragma once
// Outputs appear complete or not at all: write to a temporary name beside the
// target (NAME.tmp-HOST-PID-tSTART-N.EXT, START the writer's start time in
// clock ticks after boot), rename over it when done. A killed job leaves only
// such files, which never look finished; remove_stale_temps() clears those
// whose writer has ended, even when its pid has since been reused.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace cf {

/// A temporary path beside `target`; commit() renames it onto `target`, and
/// destruction without commit() removes whatever was written.
class AtomicPath {
 public:
  explicit AtomicPath(std::filesystem::path target);
  ~AtomicPath();
  AtomicPath(const AtomicPath&) = delete;
  AtomicPath& operator=(const AtomicPath&) = delete;

  /// Where to write (same folder and extension as the target, so libraries
  /// that pick a format from the extension still do).
  const std::filesystem::path& temp() const { return m_temp; }
  const std::filesystem::path& target() const { return m_target; }
  /// Renames temp() onto target(); throws cf::Error naming the target on failure.
  void commit();

 private:
  std::filesystem::path m_target, m_temp;
  bool m_committed = false;
};

/// Removes AtomicPath's temporary files in `folder` whose target file name
/// `is_target` accepts and whose writer has ended: a process of this host
/// that no longer runs, is a zombie, or whose pid now belongs to a process
/// started at another time than the one in the name. Temporaries of running
/// writers and of other hosts (a shared folder) are left alone. Returns the
/// paths removed.
std::vector<std::filesystem::path> remove_stale_temps(const std::filesystem::path& folder,
                                                      const std::function<bool(const std::string&)>& is_target);

/// remove_stale_temps() of the one file `target` in its folder.
std::vector<std::filesystem::path> remove_stale_temps(const std::filesystem::path& target);

/// When process `pid` of this host started, clock ticks after boot (field 22
/// of /proc/PID/stat): with the pid, it names one process; 0 when none runs.
std::uint64_t process_start_time(long pid);

/// Writes `bytes` to `target` atomically; throws cf::Error on I/O failure.
void write_file_atomic(const std::filesystem::path& target, std::string_view bytes);

/// Throws cf::Error "target: cannot write: reason" unless a file can be
/// created beside `target` (its folder exists and takes new files) and
/// `target` itself is not a folder. Creates and removes a temporary file.
void check_writable(const std::filesystem::path& target);

/// Reads a whole regular file; throws cf::Error naming it when it cannot be
/// read, is a folder or device, or is larger than max_input_bytes().
std::string read_file(const std::filesystem::path& path);

/// Throws what read_file() throws for a folder, a device or an oversized
/// file, without reading it (for readers that open files themselves).
void check_input_file(const std::filesystem::path& path);

/// The largest input read_file() accepts, bytes: 1024 MB, or CF_MAX_INPUT_MB.
std::uintmax_t max_input_bytes();

}  // namespace cf
