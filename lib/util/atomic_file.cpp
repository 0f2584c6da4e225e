#include "util/atomic_file.h"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>
#include <system_error>
#include <vector>

#include "util/error.h"

namespace cf {
namespace {

// This host's name as it goes into temporary names ("-" is fine, "/" cannot occur).
const std::string& host_name() {
  static const std::string name = [] {
    char buf[256] = {};
    if (::gethostname(buf, sizeof buf - 1) != 0 || buf[0] == '\0') return std::string("localhost");
    return std::string(buf);
  }();
  return name;
}

// The fields of /proc/PID/stat after "pid (comm) ", from STATE on (comm may
// hold ')' and spaces, so split after the last ')'); empty when unreadable.
std::vector<std::string> stat_fields(long pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(stat, line)) return {};
  const size_t paren = line.rfind(')');
  if (paren == std::string::npos) return {};
  std::istringstream rest(line.substr(paren + 1));
  std::vector<std::string> fields;
  for (std::string f; rest >> f;) fields.push_back(f);
  return fields;
}

// This process's start time, read once (the name of every temp it writes holds it).
std::uint64_t own_start_time() {
  static const std::uint64_t start = process_start_time(::getpid());
  return start;
}

std::filesystem::path temp_beside(const std::filesystem::path& target) {
  static std::atomic<unsigned> counter{0};
  std::filesystem::path t = target;
  // name.tmp-HOST-PID-tSTART-N.ext keeps the extension last for format sniffing libraries.
  t.replace_filename(target.stem().string() + ".tmp-" + host_name() + "-" + std::to_string(::getpid()) + "-t" +
                     std::to_string(own_start_time()) + "-" + std::to_string(counter++) +
                     target.extension().string());
  return t;
}

// Whether the writer of a temp, process `pid` of this host started at `start`
// (0: unknown, names written before the start time was recorded), has ended:
// gone, a zombie nobody reaped yet, or its pid now belongs to a process that
// started at another time.
bool writer_ended(pid_t pid, std::uint64_t start) {
  if (pid <= 0) return false;
  if (pid == ::getpid()) return start != 0 && start != own_start_time();  // an earlier process with our pid
  if (::kill(pid, 0) != 0 && errno == ESRCH) return true;                 // EPERM: someone else's live process
  const std::vector<std::string> fields = stat_fields(pid);
  if (fields.empty()) return false;  // cannot tell: keep it
  if (fields[0] == "Z") return true;
  const std::uint64_t now = process_start_time(pid);
  return start != 0 && now != 0 && now != start;
}

}  // namespace

std::uint64_t process_start_time(long pid) {
  const std::vector<std::string> fields = stat_fields(pid);
  constexpr size_t kStartTime = 22 - 3;  // field 22 of the stat line, counted from STATE (field 3)
  if (fields.size() <= kStartTime) return 0;
  char* end = nullptr;
  const unsigned long long v = std::strtoull(fields[kStartTime].c_str(), &end, 10);
  return *end == '\0' ? v : 0;
}

std::vector<std::filesystem::path> remove_stale_temps(const std::filesystem::path& folder,
                                                      const std::function<bool(const std::string&)>& is_target) {
  // STEM.tmp-HOST-PID-tSTART-N[.EXT], or STEM.tmp-HOST-PID-N[.EXT] as written
  // before the start time was recorded; the host may itself hold '-' and '.'.
  static const std::regex temp_name(R"((.*)\.tmp-(.+)-(\d{1,9})-t(\d{1,20})-\d+(\.[^.]*)?)");
  static const std::regex old_temp_name(R"((.*)\.tmp-(.+)-(\d{1,9})-()\d+(\.[^.]*)?)");
  std::vector<std::filesystem::path> removed;
  std::error_code ec;
  std::filesystem::directory_iterator it(folder, ec);
  if (ec) return removed;
  for (; it != std::filesystem::directory_iterator(); it.increment(ec)) {
    if (ec) break;
    const std::string name = it->path().filename().string();
    std::smatch m;
    const bool ours = (std::regex_match(name, m, temp_name) && m[2].str() == host_name()) ||
                      (std::regex_match(name, m, old_temp_name) && m[2].str() == host_name());
    if (!ours || !is_target(m[1].str() + m[5].str())) continue;
    const pid_t pid = static_cast<pid_t>(std::stol(m[3].str()));
    const std::uint64_t start = m[4].length() > 0 ? std::strtoull(m[4].str().c_str(), nullptr, 10) : 0;
    if (writer_ended(pid, start)) removed.push_back(it->path());
  }
  for (const auto& p : removed) std::filesystem::remove(p, ec);
  return removed;
}

std::vector<std::filesystem::path> remove_stale_temps(const std::filesystem::path& target) {
  const std::string name = target.filename().string();
  const std::filesystem::path folder = target.parent_path().empty() ? "." : target.parent_path();
  return remove_stale_temps(folder, [&](const std::string& n) { return n == name; });
}

AtomicPath::AtomicPath(std::filesystem::path target)
    : m_target(std::move(target)), m_temp(temp_beside(m_target)) {}

AtomicPath::~AtomicPath() {
  if (!m_committed) {
    std::error_code ec;
    std::filesystem::remove(m_temp, ec);
  }
}

void AtomicPath::commit() {
  std::error_code ec;
  std::filesystem::rename(m_temp, m_target, ec);
  if (ec) throw Error(m_target.string(), "cannot write: " + ec.message());
  m_committed = true;
}

void write_file_atomic(const std::filesystem::path& target, std::string_view bytes) {
  AtomicPath out(target);
  {
    std::ofstream f(out.temp(), std::ios::binary);
    if (!f) throw Error(target.string(), "cannot open for writing");
    f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    f.flush();
    if (!f) throw Error(target.string(), "write failed");
  }
  out.commit();
}

void check_writable(const std::filesystem::path& target) {
  std::error_code ec;
  if (std::filesystem::is_directory(target, ec)) throw Error(target.string(), "cannot write: is a folder");
  const std::filesystem::path folder = target.parent_path().empty() ? "." : target.parent_path();
  if (!std::filesystem::is_directory(folder, ec))
    throw Error(target.string(), "cannot write: no folder " + folder.string());
  AtomicPath probe(target);
  std::ofstream f(probe.temp(), std::ios::binary);
  if (!f) throw Error(target.string(), "cannot write: the folder takes no new files");
}

void check_input_file(const std::filesystem::path& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (std::filesystem::is_directory(status)) throw Error(path.string(), "is a directory");
  if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status))
    throw Error(path.string(), "is not a regular file");
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  const std::uintmax_t limit = max_input_bytes();
  if (!ec && size > limit)
    throw Error(path.string(), "is " + std::to_string(size >> 20) + " MB, more than the " +
                                   std::to_string(limit >> 20) +
                                   " MB an input may have (raise it with CF_MAX_INPUT_MB=N)");
}

std::string read_file(const std::filesystem::path& path) {
  check_input_file(path);
  std::ifstream f(path, std::ios::binary);
  if (!f) throw Error(path.string(), "cannot read (no such file or no permission)");
  std::ostringstream s;
  s << f.rdbuf();
  if (f.bad()) throw Error(path.string(), "cannot read");
  return s.str();
}

std::uintmax_t max_input_bytes() {
  std::uintmax_t mb = 1024;
  if (const char* env = std::getenv("CF_MAX_INPUT_MB")) {
    char* end = nullptr;
    const unsigned long long v = std::strtoull(env, &end, 10);
    if (end != env && *end == '\0' && v > 0) mb = v;
  }
  return mb << 20;
}

}  // namespace cf
