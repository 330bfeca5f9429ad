// Ipopt adapter: the shared formulation as a TNLP with the exact Hessian. It only translates.
#include <IpoptConfig.h>
#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>

#include <cfloat>
#include <climits>
#include <cmath>
#include <string>
#include <vector>

#include "adapters.hpp"
#include "arcverify/methods/exchange.hpp"
#include "dense_kkt_solver.hpp"
#include "ipopt_session.hpp"

namespace arcverify::detail {
namespace {

using Ipopt::Index;
using Ipopt::Number;

class ArcTnlp final : public Ipopt::TNLP {
 public:
  ArcTnlp(const Formulation& formulation, const std::array<double, 2>& start)
      : f_(formulation), start_(start), solution_(start) {}

  const std::array<double, 2>& solution() const { return solution_; }
  bool finalized() const { return finalized_; }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = 2;
    m = 1 + f_.node_count();
    nnz_jac_g = 2 * m;
    nnz_h_lag = 3;
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    for (int i = 0; i < 2; ++i) {
      x_l[i] = -1e19;  // Ipopt's "no bound"
      x_u[i] = 1e19;
    }
    g_l[0] = g_u[0] = 0.0;  // v(t_f) = 0
    for (Index j = 1; j < m; ++j) {
      g_l[j] = -1e19;
      g_u[j] = 0.0;
    }
    return true;
  }

  bool get_starting_point(Index, bool init_x, Number* x, bool init_z, Number*, Number*, Index,
                          bool init_lambda, Number*) override {
    if (!init_x || init_z || init_lambda) return false;
    x[0] = start_[0];
    x[1] = start_[1];
    return true;
  }

  bool eval_f(Index, const Number* x, bool, Number& obj_value) override {
    obj_value = f_.objective(x);
    return true;
  }

  bool eval_grad_f(Index, const Number*, bool, Number* grad_f) override {
    const auto g = f_.objective_gradient();
    grad_f[0] = g[0];
    grad_f[1] = g[1];
    return true;
  }

  bool eval_g(Index, const Number* x, bool, Index m, Number* g) override {
    g[0] = f_.equality(x);
    for (Index j = 1; j < m; ++j) g[j] = f_.inequality(j - 1, x);
    return true;
  }

  bool eval_jac_g(Index, const Number* x, bool, Index m, Index, Index* rows, Index* cols,
                  Number* values) override {
    if (!values) {
      for (Index j = 0; j < m; ++j) {
        const std::size_t k = 2 * static_cast<std::size_t>(j);
        rows[k] = rows[k + 1] = j;
        cols[k] = 0;
        cols[k + 1] = 1;
      }
      return true;
    }
    const auto e = f_.equality_gradient();
    values[0] = e[0];
    values[1] = e[1];
    for (Index j = 1; j < m; ++j) {
      const auto g = f_.inequality_gradient(j - 1, x);
      const std::size_t k = 2 * static_cast<std::size_t>(j);
      values[k] = g[0];
      values[k + 1] = g[1];
    }
    return true;
  }

  bool eval_h(Index, const Number* x, bool, Number, Index m, const Number* lambda, bool, Index,
              Index* rows, Index* cols, Number* values) override {
    if (!values) {
      rows[0] = 0, cols[0] = 0;
      rows[1] = 1, cols[1] = 0;
      rows[2] = 1, cols[2] = 1;
      return true;
    }
    // The objective and the equality are linear: only the node constraints curve.
    values[0] = values[1] = values[2] = 0.0;
    for (Index j = 1; j < m; ++j) {
      const auto h = f_.inequality_hessian(j - 1, x);
      for (int k = 0; k < 3; ++k) values[k] += lambda[j] * h[k];
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn, Index, const Number* x, const Number*, const Number*,
                         Index, const Number*, const Number*, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    if (x && std::isfinite(x[0]) && std::isfinite(x[1])) {
      solution_ = {x[0], x[1]};
      finalized_ = true;
    }
  }

 private:
  const Formulation& f_;
  std::array<double, 2> start_;
  std::array<double, 2> solution_;
  bool finalized_ = false;
};

// The ipopt method's own options, each Ipopt's option of the same name but max_time_s (its
// max_cpu_time) and linear_solver (choose_kkt_solver); the exchange's are ExchangeOptions.
struct IpoptOptions {
  double tol = 1e-12;               // Ipopt's tol: the scaled NLP error of convergence
  double constr_viol_tol = 1e-13;   // Ipopt's constr_viol_tol: absolute constraint violation
  double acceptable_tol = 1e-9;     // Ipopt's acceptable_tol: an "acceptable" stop
  double bound_relax_factor = 0.0;  // Ipopt's: 0, no relaxation of the (absent) bounds
  int max_iter = 200;               // Ipopt's max_iter: iterations per solve
  double max_time_s = 10.0;         // Ipopt's max_cpu_time per solve [s]
  std::string mu_strategy = "monotone";
  double mu_init = 1e-6;  // the start is feasible and interior: a small barrier suffices
  std::string nlp_scaling_method = "none";  // the shared formulation is O(1) by construction
  int mumps_mem_percent = 1000;             // MUMPS's extra workspace, for the larger KKT systems
  std::string linear_solver = "auto";  // dense LAPACK for small KKT systems (dense_kkt_solver.hpp)
};

// Ipopt's own domains (its options reference), so that a bad value is refused before a run
// instead of ending every solve with an option error.
const std::vector<OptionField<IpoptOptions>>& ipopt_fields() {
  using I = IpoptOptions;
  static const std::vector<OptionField<I>> fields{
      number_option("tol", &I::tol, DBL_MIN, 1e20, "Ipopt's tol: convergence tolerance [-]"),
      number_option("constr_viol_tol", &I::constr_viol_tol, DBL_MIN, 1e20,
                    "Ipopt's constr_viol_tol: allowed constraint violation [-]"),
      number_option("acceptable_tol", &I::acceptable_tol, DBL_MIN, 1e20,
                    "Ipopt's acceptable_tol: tolerance of an acceptable stop [-]"),
      number_option("bound_relax_factor", &I::bound_relax_factor, 0.0, 1e20,
                    "Ipopt's bound_relax_factor: relaxation of the bounds [-]"),
      number_option("max_iter", &I::max_iter, 0, INT_MAX, "Ipopt's max_iter: iterations per solve"),
      number_option("max_time_s", &I::max_time_s, DBL_MIN, 1e20,
                    "Ipopt's max_cpu_time: CPU time per solve [s]"),
      choice_option("mu_strategy", &I::mu_strategy, {"monotone", "adaptive"},
                    "Ipopt's mu_strategy: the barrier parameter's update"),
      number_option("mu_init", &I::mu_init, DBL_MIN, 1e20,
                    "Ipopt's mu_init: the first barrier parameter (the start is interior)"),
      choice_option("nlp_scaling_method", &I::nlp_scaling_method,
                    {"none", "user-scaling", "gradient-based", "equilibration-based"},
                    "Ipopt's nlp_scaling_method (the formulation is O(1) already)"),
      number_option("mumps_mem_percent", &I::mumps_mem_percent, 0, INT_MAX,
                    "Ipopt's mumps_mem_percent: MUMPS's extra workspace [%]"),
      choice_option("linear_solver", &I::linear_solver,
                    {kkt_solver_choices[0], kkt_solver_choices[1]},
                    "the KKT solver: auto (dense LAPACK for small systems, else MUMPS) or mumps")};
  return fields;
}

void configure(Ipopt::OptionsList& opts, const IpoptOptions& o, const Formulation& formulation) {
  opts.SetNumericValue("tol", o.tol);
  opts.SetNumericValue("constr_viol_tol", o.constr_viol_tol);
  opts.SetNumericValue("acceptable_tol", o.acceptable_tol);
  opts.SetNumericValue("bound_relax_factor", o.bound_relax_factor);
  opts.SetIntegerValue("max_iter", o.max_iter);
  opts.SetNumericValue("max_cpu_time", o.max_time_s);
  opts.SetStringValue("mu_strategy", o.mu_strategy);
  opts.SetNumericValue("mu_init", o.mu_init);
  opts.SetStringValue("nlp_scaling_method", o.nlp_scaling_method);
  opts.SetIntegerValue("mumps_mem_percent", o.mumps_mem_percent);
  choose_kkt_solver(opts, kkt_dimension(2, 1, formulation.node_count()), o.linear_solver);
}

InnerOutcome solve_once(const IpoptOptions& o, const Formulation& formulation,
                        const std::array<double, 2>& start) {
  Ipopt::SmartPtr<ArcTnlp> tnlp;
  const IpoptRun run = run_ipopt_on(
      tnlp, [&](Ipopt::OptionsList& opts) { configure(opts, o, formulation); }, formulation, start);
  InnerOutcome out;
  if (take_run(out, run, tnlp)) out.y = tnlp->solution();
  return out;
}

// Ipopt's departures from the shared exchange defaults, each with its reason.
ExchangeOptions ipopt_exchange_defaults() {
  ExchangeOptions e;
  e.start_exchange = true;  // saves a whole re-solve in most cases (docs/performance.md)
  e.active_tol = 1e-9;      // Ipopt converges to 1e-12: a tighter test of optimality holds
  return e;
}

}  // namespace

std::string ipopt_version() {
  return IPOPT_VERSION;
}

MethodSpec ipopt_method() {
  OptionTable options = exchange_option_table(ipopt_exchange_defaults());
  const OptionTable own = option_table(ipopt_fields(), IpoptOptions{});
  options.insert(options.end(), own.begin(), own.end());
  return {"ipopt",
          "Ipopt 3.11 interior point, exact Hessian, two variables with the equality; a dense "
          "KKT solver (LAPACK) for small systems",
          MethodRole::optimizer,
          tol::method::ipopt,
          options,
          [](const Problem& p, const Options& o) {
            const IpoptOptions ipopt = read_options(ipopt_fields(), o);
            return solve_with_exchange(p, exchange_options_from(o),
                                       [&](const Formulation& f, const auto& start) {
                                         return solve_once(ipopt, f, start);
                                       });
          },
          std::nullopt};
}

}  // namespace arcverify::detail
