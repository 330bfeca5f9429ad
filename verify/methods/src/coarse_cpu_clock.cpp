#include "coarse_cpu_clock.hpp"

#include <sys/resource.h>
#include <sys/syscall.h>
#include <time.h>
#include <unistd.h>

namespace arcverify::detail {
namespace {

struct ThreadClock {
  int depth = 0;  // nested scopes on this thread
  bool valid = false;
  timespec taken{};
  struct rusage copy {};
  long long kernel_reads = 0, copied_reads = 0;
};

thread_local ThreadClock clock_state;

int kernel_getrusage(int who, struct rusage* usage) {
  return static_cast<int>(syscall(SYS_getrusage, who, usage));
}

long long nanoseconds_between(const timespec& a, const timespec& b) {
  return (b.tv_sec - a.tv_sec) * 1000000000LL + (b.tv_nsec - a.tv_nsec);
}

}  // namespace

CoarseCpuClock::CoarseCpuClock() {
  if (clock_state.depth++ == 0) {
    clock_state.valid = false;
    clock_state.kernel_reads = clock_state.copied_reads = 0;
  }
}

CoarseCpuClock::~CoarseCpuClock() {
  --clock_state.depth;
}

long long CoarseCpuClock::kernel_reads() {
  return clock_state.kernel_reads;
}
long long CoarseCpuClock::copied_reads() {
  return clock_state.copied_reads;
}

}  // namespace arcverify::detail

using arcverify::detail::CoarseCpuClock;

// The process's getrusage (see the header). glibc declares it noexcept in C++.
extern "C" int getrusage(__rusage_who_t who, struct rusage* usage) noexcept {
  auto& state = arcverify::detail::clock_state;
  if (who != RUSAGE_SELF || state.depth == 0 || usage == nullptr) {
    return arcverify::detail::kernel_getrusage(who, usage);
  }
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);
  const long long max_age_ns =
      std::chrono::duration_cast<std::chrono::nanoseconds>(CoarseCpuClock::max_age).count();
  if (state.valid && arcverify::detail::nanoseconds_between(state.taken, now) < max_age_ns) {
    *usage = state.copy;
    ++state.copied_reads;
    return 0;
  }
  const int result = arcverify::detail::kernel_getrusage(who, usage);
  ++state.kernel_reads;
  if (result == 0) {
    state.copy = *usage;
    state.taken = now;
    state.valid = true;
  }
  return result;
}
