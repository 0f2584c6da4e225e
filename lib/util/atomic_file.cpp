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

std::filesystem::path temp_beside(const std::filesystem::path& target) {
  static std::atomic<unsigned> counter{0};
  std::filesystem::path t = target;
  // name.tmp-HOST-PID-N.ext keeps the extension last for format sniffing libraries.
  t.replace_filename(target.stem().string() + ".tmp-" + host_name() + "-" + std::to_string(::getpid()) + "-" +
                     std::to_string(counter++) + target.extension().string());
  return t;
}

// Whether process `pid` of this host has ended: gone, or a zombie nobody reaped yet.
bool process_ended(pid_t pid) {
  if (pid <= 0) return false;
  if (::kill(pid, 0) != 0) return errno == ESRCH;  // EPERM: someone else's live process
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(stat, line)) return false;
  const size_t paren = line.rfind(')');  // "pid (comm) STATE ..."; comm may hold ')'
  return paren != std::string::npos && paren + 2 < line.size() && line[paren + 2] == 'Z';
}

}  // namespace

std::vector<std::filesystem::path> remove_stale_temps(const std::filesystem::path& folder,
                                                      const std::function<bool(const std::string&)>& is_target) {
  // STEM.tmp-HOST-PID-N[.EXT]; the host may itself hold '-' and '.'.
  static const std::regex temp_name(R"((.*)\.tmp-(.+)-(\d{1,9})-\d+(\.[^.]*)?)");
  std::vector<std::filesystem::path> removed;
  std::error_code ec;
  std::filesystem::directory_iterator it(folder, ec);
  if (ec) return removed;
  for (; it != std::filesystem::directory_iterator(); it.increment(ec)) {
    if (ec) break;
    const std::string name = it->path().filename().string();
    std::smatch m;
    if (!std::regex_match(name, m, temp_name) || m[2].str() != host_name()) continue;
    if (!is_target(m[1].str() + m[4].str())) continue;
    const pid_t pid = static_cast<pid_t>(std::stol(m[3].str()));
    if (pid == ::getpid() || !process_ended(pid)) continue;
    removed.push_back(it->path());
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
