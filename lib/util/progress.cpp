#include "util/progress.h"

#include <unistd.h>

#include <cstdio>
#include <mutex>

namespace cf {
namespace {
std::mutex g_print_mutex;
constexpr double kPlainIntervalS = 5.0;
constexpr double kTtyIntervalS = 0.1;
}  // namespace

Progress::Progress(std::string label, std::int64_t total)
    : m_label(std::move(label)),
      m_total(total > 0 ? total : 1),
      m_tty(::isatty(STDERR_FILENO) == 1),
      m_start(std::chrono::steady_clock::now()),
      m_last(m_start) {}

Progress::~Progress() {
  if (!m_finished && m_tty) std::fputc('\n', stderr);
}

void Progress::update(std::int64_t done, const std::string& note) {
  const auto now = std::chrono::steady_clock::now();
  std::lock_guard<std::mutex> lock(g_print_mutex);
  const double since = std::chrono::duration<double>(now - m_last).count();
  if (since < (m_tty ? kTtyIntervalS : kPlainIntervalS) && done < m_total) return;
  m_last = now;
  print(done, note, false);
}

void Progress::finish(const std::string& note) {
  std::lock_guard<std::mutex> lock(g_print_mutex);
  print(m_total, note, true);
  m_finished = true;
}

void Progress::print(std::int64_t done, const std::string& note, bool final) {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
  const double frac = static_cast<double>(done) / static_cast<double>(m_total);
  if (m_tty) {
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(frac * kWidth + 0.5);
    std::string bar(static_cast<size_t>(filled), '#');
    bar.resize(kWidth, '.');
    std::fprintf(stderr, "\r%s [%s] %3d%% %.1fs %s\033[K%s", m_label.c_str(), bar.c_str(),
                 static_cast<int>(frac * 100 + 0.5), elapsed, note.c_str(), final ? "\n" : "");
  } else {
    std::fprintf(stderr, "%s: %lld/%lld (%d%%) %.1fs %s\n", m_label.c_str(), static_cast<long long>(done),
                 static_cast<long long>(m_total), static_cast<int>(frac * 100 + 0.5), elapsed, note.c_str());
  }
  std::fflush(stderr);
}

}  // namespace cf
