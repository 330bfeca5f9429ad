// Ipopt adapter: the shared formulation as a TNLP with the exact Hessian. It only translates.
#include <IpoptConfig.h>
#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>

#include <cfloat>
#include <cmath>
#include <string>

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

// The ipopt method's options, each from its option of the same name.
void configure(Ipopt::OptionsList& opts, const Options& o, const Formulation& formulation) {
  opts.SetNumericValue("tol", option_double(o, "tol"));
  opts.SetNumericValue("constr_viol_tol", option_double(o, "constr_viol_tol"));
  opts.SetNumericValue("acceptable_tol", option_double(o, "acceptable_tol"));
  opts.SetNumericValue("bound_relax_factor", option_double(o, "bound_relax_factor"));
  opts.SetIntegerValue("max_iter", static_cast<int>(option_int(o, "max_iter")));
  opts.SetNumericValue("max_cpu_time", option_double(o, "max_time_s"));
  opts.SetStringValue("mu_strategy", option_string(o, "mu_strategy"));
  opts.SetNumericValue("mu_init", option_double(o, "mu_init"));
  opts.SetStringValue("nlp_scaling_method", option_string(o, "nlp_scaling_method"));
  opts.SetIntegerValue("mumps_mem_percent", static_cast<int>(option_int(o, "mumps_mem_percent")));
  choose_kkt_solver(opts, kkt_dimension(2, 1, formulation.node_count()),
                    option_string(o, "linear_solver"));
}

InnerOutcome solve_once(const Options& o, const Formulation& formulation,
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

// Ipopt's own domains (its options reference), so that a bad value is refused before a run
// instead of ending every solve with an option error.
void check_ipopt_options(const Options& o) {
  check_exchange_options(o);
  for (const char* key : {"tol", "constr_viol_tol", "acceptable_tol", "mu_init"}) {
    require_between(o, key, DBL_MIN, 1e20);
  }
  require_between(o, "bound_relax_factor", 0.0, 1e20);
  require_int_at_least(o, "max_iter", 0);
  require_between(o, "max_time_s", DBL_MIN, 1e20);
  require_one_of(o, "mu_strategy", {"monotone", "adaptive"});
  require_one_of(o, "nlp_scaling_method",
                 {"none", "user-scaling", "gradient-based", "equilibration-based"});
  require_int_at_least(o, "mumps_mem_percent", 0);
  require_one_of(o, "linear_solver", {kkt_solver_choices[0], kkt_solver_choices[1]});
}

}  // namespace

std::string ipopt_version() {
  return IPOPT_VERSION;
}

MethodSpec ipopt_method() {
  Options defaults = exchange_option_list(ipopt_exchange_defaults());
  const Options own{{"tol", 1e-12},
                    {"constr_viol_tol", 1e-13},
                    {"acceptable_tol", 1e-9},
                    {"bound_relax_factor", 0.0},
                    {"max_iter", 200LL},
                    {"max_time_s", 10.0},
                    {"mu_strategy", std::string("monotone")},
                    {"mu_init", 1e-6},
                    {"nlp_scaling_method", std::string("none")},
                    {"mumps_mem_percent", 1000LL},
                    {"linear_solver", std::string("auto")}};
  defaults.insert(defaults.end(), own.begin(), own.end());
  return {"ipopt",
          "Ipopt 3.11 interior point, exact Hessian, two variables with the equality; a dense "
          "KKT solver (LAPACK) for small systems",
          MethodRole::optimizer,
          tol::method::ipopt,
          defaults,
          [](const Problem& p, const Options& o) {
            return solve_with_exchange(
                p, exchange_options_from(o),
                [&](const Formulation& f, const auto& start) { return solve_once(o, f, start); });
          },
          check_ipopt_options,
          std::nullopt};
}

}  // namespace arcverify::detail
