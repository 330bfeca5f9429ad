#pragma once
// Progress on stderr: a bar redrawn in place on a terminal, a plain line every 10 s otherwise.
// (Debian 12 packages no C++ progress-bar library; this is 50 lines.)
#include <chrono>

namespace arcverify {

class Progress {
 public:
  Progress(long long total, bool enabled);
  // A result: counted only.
  void step(bool failure) {
    ++done_;
    if (failure) ++failures_;
  }
  // After a batch of results: redrawn when its time has come (one clock read a batch, not a
  // result).
  void tick();
  void finish();

 private:
  void draw(bool final_line);
  long long total_;
  long long done_ = 0;
  long long failures_ = 0;
  bool enabled_;
  bool terminal_;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace arcverify
