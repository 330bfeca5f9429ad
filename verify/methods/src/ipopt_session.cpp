#include "ipopt_session.hpp"

#include "coarse_cpu_clock.hpp"

#include <malloc.h>

#include <IpSolveStatistics.hpp>
#include <exception>
#include <mutex>

namespace arcverify::detail {
namespace {

// Ipopt 3.11 with Debian's sequential MUMPS is not thread-safe: two solves at once in one
// process crash inside dmumps or return a wrong answer (docs/design.md §2.7). Every solve in this
// process holds this lock; parallelism comes from worker processes.
std::mutex& ipopt_lock() {
  static std::mutex lock;
  return lock;
}

}  // namespace

const char* status_text(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded:
      return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level:
      return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected:
      return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates:
      return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop:
      return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found:
      return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded:
      return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed:
      return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation:
      return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded:
      return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
      return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition:
      return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option:
      return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected:
      return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception:
      return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown:
      return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory:
      return "Insufficient_Memory";
    case Ipopt::Internal_Error:
      return "Internal_Error";
  }
  return "unknown Ipopt status";
}

namespace {

Status to_status(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded:
      return Status::ok;
    case Ipopt::Infeasible_Problem_Detected:
      return Status::infeasible;
    case Ipopt::Maximum_CpuTime_Exceeded:
      return Status::timeout;
    default:
      return Status::failed;  // including Solved_To_Acceptable_Level: not converged
  }
}

bool point_usable(Ipopt::ApplicationReturnStatus s) {
  return s == Ipopt::Solve_Succeeded || s == Ipopt::Solved_To_Acceptable_Level ||
         s == Ipopt::Maximum_Iterations_Exceeded || s == Ipopt::Maximum_CpuTime_Exceeded ||
         s == Ipopt::Search_Direction_Becomes_Too_Small || s == Ipopt::Feasible_Point_Found ||
         s == Ipopt::Restoration_Failed;
}

Ipopt::SmartPtr<Ipopt::IpoptApplication> ipopt_application(std::string& error) {
  // One application per process, reused: creating one (its option registry and MUMPS set-up)
  // costs more than a whole solve of the two-variable problem.
  static Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
  if (Ipopt::IsValid(app)) return app;
  // MUMPS allocates and frees its workspace on every factorization; above glibc's default mmap
  // threshold each one is a fresh mapping and page faults. These thresholds keep such blocks on
  // the heap, reused from one factorization to the next (BM_method/ipopt shows what that is
  // worth). Process-wide, set once.
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> created = IpoptApplicationFactory();
  created->Options()->SetIntegerValue("print_level", 0);
  created->Options()->SetStringValue("sb", "yes");
  // "" so that no ./ipopt.opt is read.
  const auto init = created->Initialize("");
  if (init != Ipopt::Solve_Succeeded) {
    error = std::string("Ipopt Initialize: ") + status_text(init);
    return nullptr;
  }
  app = created;
  return app;
}

Ipopt::OptionsList& baseline_options(Ipopt::IpoptApplication& app) {
  Ipopt::OptionsList& opts = *app.Options();
  // Every option back to Ipopt's default first: the application is shared, and a method's
  // option another method does not set (general_poly's min_refinement_steps, mumps_scaling)
  // would otherwise change the next method's solve with the order of the cases in a worker.
  opts.clear();
  opts.SetIntegerValue("print_level", 0);
  opts.SetStringValue("sb", "yes");
  opts.SetStringValue("hessian_approximation", "exact");
  opts.SetStringValue("warm_start_init_point", "no");
  opts.SetStringValue("linear_solver", "mumps");  // choose_kkt_solver may take the dense one
  opts.SetStringValue("linear_system_scaling", "none");
  return opts;
}

Ipopt::ApplicationReturnStatus optimize(Ipopt::IpoptApplication& app,
                                        const Ipopt::SmartPtr<Ipopt::TNLP>& tnlp) {
  const CoarseCpuClock cheap_timers;
  return app.OptimizeTNLP(tnlp);
}

IpoptCounts last_solve_counts(Ipopt::IpoptApplication& app) {
  IpoptCounts counts;
  if (auto stats = app.Statistics(); Ipopt::IsValid(stats)) {
    counts.iterations = stats->IterationCount();
    Ipopt::Index f = 0, gf = 0, g = 0, jg = 0, h = 0;
    stats->NumberOfEvaluations(f, gf, g, jg, h);
    counts.evaluations = f;
  }
  return counts;
}

}  // namespace

Status IpoptRun::mapped_status() const {
  return ran ? to_status(status) : Status::failed;
}

bool IpoptRun::point_usable() const {
  return ran && detail::point_usable(status);
}

IpoptRun run_ipopt(const IpoptConfigure& configure, const IpoptProblem& make) noexcept {
  IpoptRun run;
  try {
    std::lock_guard<std::mutex> serialized(ipopt_lock());
    const auto app = ipopt_application(run.message);
    if (!Ipopt::IsValid(app)) return run;
    configure(baseline_options(*app));
    const Ipopt::SmartPtr<Ipopt::TNLP> tnlp = make();
    run.status = optimize(*app, tnlp);
    run.counts = last_solve_counts(*app);
    run.message = std::string("Ipopt: ") + status_text(run.status);
    run.ran = true;
  } catch (const std::exception& e) {
    run = {};
    run.message = std::string("Ipopt threw: ") + e.what();
  } catch (...) {
    run = {};
    run.message = "Ipopt threw a non-standard exception";
  }
  return run;
}

}  // namespace arcverify::detail
