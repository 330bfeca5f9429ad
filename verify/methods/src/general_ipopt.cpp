// Ipopt on the general polynomial problem: dense exact derivatives (m - 2 <= 22 variables).
// It only translates; the exchange and the bracket are general_exchange's.
#include <IpTNLP.hpp>

#include <cmath>

#include "adapters.hpp"
#include "dense_kkt_solver.hpp"
#include "general_exchange.hpp"
#include "general_slsqp.hpp"
#include "ipopt_session.hpp"

namespace arcverify::detail {
namespace {

using Ipopt::Index;
using Ipopt::Number;

class GeneralTnlp final : public Ipopt::TNLP {
 public:
  GeneralTnlp(const GeneralFormulation& f, const Eigen::VectorXd& start,
              const Eigen::VectorXd& start_mu)
      : f_(f), start_(start), start_mu_(start_mu), solution_(start) {}

  const Eigen::VectorXd& solution() const { return solution_; }
  const Eigen::VectorXd& multipliers() const { return multipliers_; }
  bool finalized() const { return finalized_; }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = f_.size();
    m = f_.node_count();
    nnz_jac_g = n * m;
    nnz_h_lag = n * (n + 1) / 2;
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    for (Index i = 0; i < n; ++i) x_l[i] = -1e19, x_u[i] = 1e19;
    for (Index j = 0; j < m; ++j) g_l[j] = -1e19, g_u[j] = 0.0;
    return true;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_l, Number* z_u,
                          Index m, bool init_lambda, Number* lambda) override {
    if (!init_x) return false;
    for (Index i = 0; i < n; ++i) x[i] = start_(i);
    if (init_z) {
      for (Index i = 0; i < n; ++i) z_l[i] = z_u[i] = 0.0;  // the variables have no bounds
    }
    if (init_lambda) {
      if (start_mu_.size() != m) return false;
      for (Index j = 0; j < m; ++j) lambda[j] = start_mu_(j);
    }
    return true;
  }

  bool eval_f(Index n, const Number* x, bool, Number& value) override {
    value = f_.objective(view(x, n));
    return true;
  }

  bool eval_grad_f(Index n, const Number*, bool, Number* grad) override {
    Eigen::Map<Eigen::VectorXd>(grad, n) = f_.objective_gradient();
    return true;
  }

  bool eval_g(Index n, const Number* x, bool, Index m, Number* g) override {
    const Eigen::VectorXd y = view(x, n);
    for (Index j = 0; j < m; ++j) g[j] = f_.constraint(j, y);
    return true;
  }

  bool eval_jac_g(Index n, const Number* x, bool, Index m, Index, Index* rows, Index* cols,
                  Number* values) override {
    if (!values) {
      for (Index j = 0, k = 0; j < m; ++j) {
        for (Index i = 0; i < n; ++i, ++k) rows[k] = j, cols[k] = i;
      }
      return true;
    }
    const Eigen::VectorXd y = view(x, n);
    for (Index j = 0; j < m; ++j) {
      Eigen::Map<Eigen::VectorXd>(values + static_cast<std::size_t>(j) * n, n) =
          f_.constraint_gradient(j, y);
    }
    return true;
  }

  bool eval_h(Index n, const Number* x, bool, Number, Index m, const Number* lambda, bool, Index,
              Index* rows, Index* cols, Number* values) override {
    if (!values) {
      for (Index i = 0, k = 0; i < n; ++i) {
        for (Index l = 0; l <= i; ++l, ++k) rows[k] = i, cols[k] = l;
      }
      return true;
    }
    const Eigen::VectorXd y = view(x, n);
    Eigen::MatrixXd h = Eigen::MatrixXd::Zero(n, n);  // the objective is linear
    for (Index j = 0; j < m; ++j) f_.add_constraint_hessian(j, y, lambda[j], h);
    for (Index i = 0, k = 0; i < n; ++i) {
      for (Index l = 0; l <= i; ++l, ++k) values[k] = h(i, l);
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*,
                         const Number*, Index m, const Number*, const Number* lambda, Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    if (!x) return;
    const Eigen::VectorXd y = view(x, n);
    if (!y.allFinite()) return;
    solution_ = y;
    if (lambda) multipliers_ = Eigen::Map<const Eigen::VectorXd>(lambda, m);
    finalized_ = true;
  }

 private:
  static Eigen::VectorXd view(const Number* x, Index n) {
    return Eigen::Map<const Eigen::VectorXd>(x, n);
  }

  const GeneralFormulation& f_;
  Eigen::VectorXd start_, start_mu_, solution_, multipliers_;
  bool finalized_ = false;
};

// general_poly's options: warm from the second round of the exchange.
void configure(Ipopt::OptionsList& opts, const Options& o, const GeneralFormulation& f,
               const Eigen::VectorXd& start_mu) {
  opts.SetNumericValue("tol", option_double(o, "tol"));
  opts.SetNumericValue("constr_viol_tol", option_double(o, "tol"));
  opts.SetNumericValue("acceptable_tol", 1e-8);
  opts.SetNumericValue("bound_relax_factor", 0.0);
  opts.SetIntegerValue("max_iter", static_cast<int>(option_int(o, "max_iter")));
  opts.SetNumericValue("max_cpu_time", option_double(o, "max_time_s"));
  // Warm: each exchange round starts at the last optimum, where a small barrier suffices.
  opts.SetStringValue("mu_strategy", "monotone");
  opts.SetNumericValue("mu_init", option_double(o, "mu_init"));
  opts.SetStringValue("nlp_scaling_method", "none");
  opts.SetIntegerValue("mumps_mem_percent", 1000);
  // The variables are O(1) by construction (general_formulation), so MUMPS's own scaling of
  // the KKT matrix buys nothing here and costs time in each iteration; one refinement step
  // less per solve too (Ipopt still refines when the residual asks). The effect on
  // BM_method/general_poly: docs/performance.md.
  opts.SetIntegerValue("mumps_scaling", 0);
  opts.SetIntegerValue("mumps_permuting_scaling", 0);
  opts.SetIntegerValue("min_refinement_steps", 0);
  choose_kkt_solver(opts, kkt_dimension(f.size(), 0, f.node_count()),
                    option_string(o, "linear_solver"));
  // From the second round: the last optimum and its multipliers, pushed off the bounds only
  // a little (warm_start_*), with a small barrier.
  const bool warm = start_mu.size() == f.node_count() && option_int(o, "warm_start") != 0;
  opts.SetStringValue("warm_start_init_point", warm ? "yes" : "no");
  if (warm) {
    opts.SetNumericValue("mu_init", option_double(o, "warm_mu_init"));
    opts.SetNumericValue("warm_start_bound_push", 1e-9);
    opts.SetNumericValue("warm_start_slack_bound_push", 1e-9);
    opts.SetNumericValue("warm_start_mult_bound_push", 1e-9);
  }
}

GeneralInnerOutcome solve_once(const Options& o, const GeneralFormulation& f,
                               const Eigen::VectorXd& start, const Eigen::VectorXd& start_mu) {
  Ipopt::SmartPtr<GeneralTnlp> tnlp;
  const IpoptRun run = run_ipopt_on(
      tnlp, [&](Ipopt::OptionsList& opts) { configure(opts, o, f, start_mu); }, f, start, start_mu);
  GeneralInnerOutcome out;
  if (take_run(out, run, tnlp)) {
    out.y = tnlp->solution();
    out.mu = tnlp->multipliers();
  }
  return out;
}

}  // namespace

MethodSpec general_poly_method() {
  Options defaults = general_option_list({});
  const Options own{{"tol", 1e-11},       {"max_iter", 500LL},
                    {"max_time_s", 10.0}, {"mu_init", 1e-4},
                    {"warm_start", 1LL},  {"warm_mu_init", 1e-9},
                    {"seed_slsqp", 1LL},  {"linear_solver", std::string("auto")}};
  defaults.insert(defaults.end(), own.begin(), own.end());
  return {"general_poly",
          "best polynomial of degree m (default n) at rest at both ends: Ipopt, exchange "
          "(seeded by SLSQP's), bracket [scaled feasible, dual]",
          MethodRole::bound,
          tol::method::general_poly,
          defaults,
          [](const Problem& p, const Options& o) {
            const GeneralInnerSolve ipopt =
                [&](const GeneralFormulation& f, const Eigen::VectorXd& start,
                    const Eigen::VectorXd& start_mu) { return solve_once(o, f, start, start_mu); };
            // Ipopt pays 6 to 20 interior-point iterations a round however close its start,
            // SLSQP a few evaluations: SLSQP's exchange finds the nodes, Ipopt solves on them
            // from its point and gives the multipliers of the bracket's dual end.
            const Options slsqp_options = general_slsqp_solver_defaults();
            const GeneralInnerSolve slsqp = [&](const GeneralFormulation& f,
                                                const Eigen::VectorXd& start,
                                                const Eigen::VectorXd&) {
              return general_slsqp_solve(slsqp_options, f, start);
            };
            return solve_general(p, general_options_from(o), ipopt,
                                 option_int(o, "seed_slsqp") != 0 ? &slsqp : nullptr);
          },
          [](const Options& o) {
            check_general_options(o);
            require_between(o, "tol", 1e-300, 1.0);
            require_int_at_least(o, "max_iter", 0);
            require_between(o, "max_time_s", 1e-300, 1e20);
            require_between(o, "mu_init", 1e-300, 1e20);
            require_between(o, "warm_start", 0, 1);
            require_between(o, "warm_mu_init", 1e-300, 1e20);
            require_between(o, "seed_slsqp", 0, 1);
            require_one_of(o, "linear_solver", {kkt_solver_choices[0], kkt_solver_choices[1]});
          },
          BoundKind::polynomial};
}

}  // namespace arcverify::detail
