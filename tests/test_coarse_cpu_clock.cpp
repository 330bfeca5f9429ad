// Ipopt's CPU clock (verify/methods/src/coarse_cpu_clock.hpp): inside a CoarseCpuClock scope a
// read of getrusage(RUSAGE_SELF) within max_age of the last system call is that call's copy, one
// past max_age a fresh system call; outside the scope, on another thread and for other `who`,
// every read is the kernel's.
#define BOOST_TEST_MODULE coarse_cpu_clock
#include <sys/resource.h>
#include <time.h>

#include <boost/test/unit_test.hpp>
#include <chrono>
#include <thread>

#include "coarse_cpu_clock.hpp"  // internal: verify/methods/src

using arcverify::detail::CoarseCpuClock;

namespace {

using Clock = std::chrono::steady_clock;  // CLOCK_MONOTONIC, the scope's own clock

long long cpu_microseconds(const rusage& r) {
  return (r.ru_utime.tv_sec + r.ru_stime.tv_sec) * 1000000LL + r.ru_utime.tv_usec +
         r.ru_stime.tv_usec;
}

rusage read(int who = RUSAGE_SELF) {
  rusage r{};
  BOOST_TEST_REQUIRE(getrusage(who, &r) == 0);
  return r;
}

long long thread_cpu_nanoseconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);  // not getrusage: the clock under test
  return t.tv_sec * 1000000000LL + t.tv_nsec;
}

// Burns d of CPU time on this thread (so at least d of monotonic time passes too).
void spin_for(std::chrono::microseconds d) {
  const long long end = thread_cpu_nanoseconds() + d.count() * 1000;
  volatile double sink = 1.0;
  while (thread_cpu_nanoseconds() < end) sink = sink * 1.0000001;
}

constexpr auto spin = std::chrono::microseconds(300);  // well inside max_age
constexpr long long spin_us = 300 - 2;                 // what the kernel shows of it, to the us

}  // namespace

BOOST_AUTO_TEST_CASE(outside_the_scope_every_read_is_the_kernels) {
  const rusage a = read();
  spin_for(spin);
  const rusage b = read();
  BOOST_TEST(cpu_microseconds(b) - cpu_microseconds(a) >= spin_us);
}

BOOST_AUTO_TEST_CASE(inside_its_age_a_read_is_the_copy_and_past_it_fresh) {
  static_assert(CoarseCpuClock::max_age > spin);
  // Just inside max_age: a copy, however much CPU was burnt since. A preempted run (the pair
  // took max_age or more) proves nothing and is tried again.
  int pairs = 0;
  for (int attempt = 0; attempt < 50 && pairs == 0; ++attempt) {
    const CoarseCpuClock scope;
    const auto before = Clock::now();
    const rusage a = read();
    spin_for(spin);
    const rusage b = read();
    if (Clock::now() - before >= CoarseCpuClock::max_age) continue;
    ++pairs;
    BOOST_TEST(cpu_microseconds(b) == cpu_microseconds(a));
    BOOST_TEST(b.ru_maxrss == a.ru_maxrss);
    BOOST_TEST(CoarseCpuClock::kernel_reads() == 1);
    BOOST_TEST(CoarseCpuClock::copied_reads() == 1);
  }
  BOOST_TEST(pairs == 1);
  // Just past max_age: fresh, and the CPU burnt shows.
  const CoarseCpuClock scope;
  const rusage a = read();
  spin_for(CoarseCpuClock::max_age + std::chrono::microseconds(50));
  const rusage b = read();
  BOOST_TEST(CoarseCpuClock::kernel_reads() == 2);
  BOOST_TEST(CoarseCpuClock::copied_reads() == 0);
  BOOST_TEST(cpu_microseconds(b) - cpu_microseconds(a) >= 1050 - 2);
}

BOOST_AUTO_TEST_CASE(other_threads_and_other_whos_read_the_kernel_during_a_scope) {
  const CoarseCpuClock scope;
  read();  // this thread's copy, now fresh
  long long burnt = 0;
  std::thread other([&] {
    const rusage a = read();
    spin_for(spin);
    const rusage b = read();
    burnt = cpu_microseconds(b) - cpu_microseconds(a);
  });
  other.join();
  BOOST_TEST(burnt >= spin_us);  // the whole process's time, read twice from the kernel
  read(RUSAGE_CHILDREN);
  read(RUSAGE_THREAD);
  BOOST_TEST(CoarseCpuClock::kernel_reads() == 1);  // none of those touched this thread's copy
  BOOST_TEST(CoarseCpuClock::copied_reads() == 0);
}

BOOST_AUTO_TEST_CASE(scopes_nest_and_the_outermost_one_ends_the_copies) {
  {
    const CoarseCpuClock outer;
    {
      const CoarseCpuClock inner;
      read();
    }
    read();  // still inside outer: a copy
    BOOST_TEST(CoarseCpuClock::kernel_reads() == 1);
    BOOST_TEST(CoarseCpuClock::copied_reads() == 1);
  }
  const rusage a = read();
  spin_for(spin);
  BOOST_TEST(cpu_microseconds(read()) - cpu_microseconds(a) >= spin_us);
}
