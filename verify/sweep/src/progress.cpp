#include "progress.hpp"

#include <unistd.h>

#include <cstdio>
#include <string>

namespace arcverify {

Progress::Progress(long long total, bool enabled)
    : total_(total),
      enabled_(enabled),
      terminal_(isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

void Progress::tick() {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  const auto every = terminal_ ? std::chrono::milliseconds(200) : std::chrono::milliseconds(10000);
  if (now - last_ >= every) {
    last_ = now;
    draw(false);
  }
}

void Progress::finish() {
  if (enabled_) draw(true);
}

void Progress::draw(bool final_line) {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = elapsed > 0 ? done_ / elapsed : 0.0;
  const double eta = rate > 0 ? (total_ - done_) / rate : 0.0;
  char text[160];
  std::snprintf(text, sizeof text, "%lld/%lld results, %.1f/s, ETA %.0f s, %lld not ok", done_,
                total_, rate, eta, failures_);
  if (terminal_) {
    const int width = 30;
    const int filled = total_ > 0 ? static_cast<int>(width * done_ / total_) : width;
    std::fprintf(stderr, "\r[%s%s] %s\033[K%s", std::string(filled, '#').c_str(),
                 std::string(width - filled, '.').c_str(), text, final_line ? "\n" : "");
  } else {
    std::fprintf(stderr, "sweep: %s%s\n", text, final_line ? " (done)" : "");
  }
  std::fflush(stderr);
}

}  // namespace arcverify
