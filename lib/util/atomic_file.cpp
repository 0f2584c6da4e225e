#include "util/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <system_error>

#include "util/error.h"

namespace cf {
namespace {
std::filesystem::path temp_beside(const std::filesystem::path& target) {
  static std::atomic<unsigned> counter{0};
  std::filesystem::path t = target;
  // name.tmp-PID-N.ext keeps the extension last for format sniffing libraries.
  t.replace_filename(target.stem().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                     std::to_string(counter++) + target.extension().string());
  return t;
}
}  // namespace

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
