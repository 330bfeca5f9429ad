#pragma once
// Internal: a cheaper process CPU clock for Ipopt's timers.
//
// Ipopt 3.11 times every task of every iteration with getrusage(RUSAGE_SELF) and has no option
// to stop: about a hundred system calls an iteration, where CLOCK_MONOTONIC comes from the vDSO
// without one; on a paravirtualized kernel that is a large share of an iteration of the
// two-variable problem (docs/performance.md). Ipopt reads the clock for its timing statistics,
// which arcverify never prints, and for max_cpu_time, which it sets to seconds.
//
// While a CoarseCpuClock lives on a thread, getrusage(RUSAGE_SELF) on that thread answers from
// a copy at most `max_age` old (CLOCK_MONOTONIC), so that a run of calls costs one system call.
// Every other call, on other threads or outside the scope, goes straight to the kernel. This
// file defines getrusage for the process (ELF interposition: the executable's definition comes
// before libc's), so it must stay a faithful getrusage apart from that age.
#include <chrono>

namespace arcverify::detail {

class CoarseCpuClock {
 public:
  static constexpr std::chrono::microseconds max_age{1000};
  CoarseCpuClock();
  ~CoarseCpuClock();
  CoarseCpuClock(const CoarseCpuClock&) = delete;
  CoarseCpuClock& operator=(const CoarseCpuClock&) = delete;

  // The system calls and the answers from the copy on this thread since the scope began.
  static long long kernel_reads();
  static long long copied_reads();
};

}  // namespace arcverify::detail
