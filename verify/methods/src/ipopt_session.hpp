#pragma once
// Internal: the one way this process solves with Ipopt (the ipopt, general_poly and
// limit_transcription methods), and the one error policy: no exception crosses it, every failure
// is a run that did not run, with its message. Behind it, what every solve shares: the lock
// (Ipopt 3.11 with Debian's sequential MUMPS is not thread-safe), the one application, the
// baseline options and the status mapping.
#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>
#include <functional>
#include <string>

#include "arcverify/results/method_result.hpp"

namespace arcverify::detail {

const char* status_text(Ipopt::ApplicationReturnStatus s);

// The last solve's iteration and objective-evaluation counts, where Ipopt kept them.
struct IpoptCounts {
  long long iterations = 0;
  long long evaluations = 0;
};

// What came of one solve.
struct IpoptRun {
  // Ipopt returned a status; false where it could not start or something threw (Ipopt, the
  // TNLP, the configuration), the TNLP's solution then not to be read.
  bool ran = false;
  Ipopt::ApplicationReturnStatus status = Ipopt::Internal_Error;
  std::string message;  // "Ipopt: Solve_Succeeded", or why it did not run
  IpoptCounts counts;
  // Ipopt's status mapped (Solved_To_Acceptable_Level is not converged: failed); failed where
  // it did not run.
  Status mapped_status() const;
  // It ran, and its status leaves a point worth judging (Solved_To_Acceptable_Level, an
  // iteration or time limit, a failed restoration, ...).
  bool point_usable() const;
};

// Sets a solve's own options over the baseline: every option cleared to Ipopt's default (the
// application is shared per process, so a method that did not set an option would otherwise
// inherit the last method's value), then silent (print_level 0, no banner), the exact Hessian,
// no warm start, MUMPS with no linear-system scaling (Ipopt's default).
using IpoptConfigure = std::function<void(Ipopt::OptionsList&)>;
// Builds the problem to solve (inside the policy: an allocation that fails is a failed run).
using IpoptProblem = std::function<Ipopt::SmartPtr<Ipopt::TNLP>()>;

// One solve, holding the process's Ipopt lock throughout: the application (created on first
// use), the baseline options, `configure`, the problem `make` builds, OptimizeTNLP with Ipopt's
// timers on the coarse clock (coarse_cpu_clock.hpp), the counts. Never throws.
IpoptRun run_ipopt(const IpoptConfigure& configure, const IpoptProblem& make) noexcept;

// run_ipopt on a Tnlp(args...), which `tnlp` holds after it (null where it could not be built).
template <class Tnlp, class... Args>
IpoptRun run_ipopt_on(Ipopt::SmartPtr<Tnlp>& tnlp, const IpoptConfigure& configure,
                      const Args&... args) {
  return run_ipopt(configure, [&] {
    tnlp = new Tnlp(args...);
    return Ipopt::SmartPtr<Ipopt::TNLP>(Ipopt::GetRawPtr(tnlp));
  });
}

// The fields an exchange's inner outcome (InnerOutcome, GeneralInnerOutcome) takes from a run:
// status, message, whether the point is usable (the TNLP finalized a finite one), the counts.
// True when it ran, so that the caller then reads the TNLP's solution.
template <class Outcome, class Tnlp>
bool take_run(Outcome& out, const IpoptRun& run, const Ipopt::SmartPtr<Tnlp>& tnlp) {
  out.status = run.mapped_status();
  out.message = run.message;
  if (!run.ran) return false;
  out.point_usable = tnlp->finalized() && run.point_usable();
  out.iterations = run.counts.iterations;
  out.evaluations = run.counts.evaluations;
  return true;
}

}  // namespace arcverify::detail
