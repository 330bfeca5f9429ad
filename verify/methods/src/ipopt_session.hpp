#pragma once
// Internal: what every Ipopt solve in this process shares: the lock (Ipopt 3.11 with Debian's
// sequential MUMPS is not thread-safe), the one application and the status mapping.
#include <IpIpoptApplication.hpp>
#include <mutex>
#include <string>

#include "arcverify/results/method_result.hpp"

namespace arcverify::detail {

// Held by every solve for its whole duration.
std::mutex& ipopt_lock();
// The process's application, created and initialized on first use (call with the lock held);
// null with `error` set where Ipopt cannot start.
Ipopt::SmartPtr<Ipopt::IpoptApplication> ipopt_application(std::string& error);

// The options every solve starts from, set before its own: every option cleared to Ipopt's
// default (the application is shared per process, so a method that did not set an option
// would otherwise inherit the last method's value), then silent (print_level 0, no banner),
// the exact Hessian, no warm start, MUMPS with no linear-system scaling (Ipopt's default).
Ipopt::OptionsList& baseline_options(Ipopt::IpoptApplication& app);

// OptimizeTNLP with Ipopt's timers on the coarse clock (coarse_cpu_clock.hpp): its ~100
// getrusage calls an iteration cost one system call a millisecond.
Ipopt::ApplicationReturnStatus optimize(Ipopt::IpoptApplication& app,
                                        const Ipopt::SmartPtr<Ipopt::TNLP>& tnlp);

const char* status_text(Ipopt::ApplicationReturnStatus s);
Status to_status(Ipopt::ApplicationReturnStatus s);
// Solved_To_Acceptable_Level and a few failures still leave a point worth judging.
bool point_usable(Ipopt::ApplicationReturnStatus s);

// The last solve's iteration and objective-evaluation counts, where Ipopt kept them.
struct IpoptCounts {
  long long iterations = 0;
  long long evaluations = 0;
};
IpoptCounts last_solve_counts(Ipopt::IpoptApplication& app);

}  // namespace arcverify::detail
