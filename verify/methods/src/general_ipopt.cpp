// Ipopt on the general polynomial problem: dense exact derivatives (m - 2 <= 22 variables).
// It only translates; the exchange and the bracket are general_exchange's.
#include <IpTNLP.hpp>

#include <climits>
#include <cmath>
#include <string>
#include <vector>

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

// general_poly's own options (the exchange's are GeneralOptions).
struct GeneralIpoptOptions {
  double tol = 1e-11;          // Ipopt's tol and constr_viol_tol [-]
  int max_iter = 500;          // Ipopt's max_iter per solve
  double max_time_s = 10.0;    // Ipopt's max_cpu_time per solve [s]
  double mu_init = 1e-4;       // Ipopt's mu_init of the first (cold) solve
  bool warm_start = true;      // from the second round: the last optimum and its multipliers
  double warm_mu_init = 1e-9;  // mu_init of a warm solve: the start is near its optimum
  bool seed_slsqp = true;      // SLSQP's exchange finds the nodes first (general_poly_method)
  std::string linear_solver = "auto";  // dense LAPACK for small KKT systems (dense_kkt_solver.hpp)
};

const std::vector<OptionField<GeneralIpoptOptions>>& general_ipopt_fields() {
  using G = GeneralIpoptOptions;
  static const std::vector<OptionField<G>> fields{
      number_option("tol", &G::tol, 1e-300, 1.0, "Ipopt's tol and constr_viol_tol [-]"),
      number_option("max_iter", &G::max_iter, 0, INT_MAX, "Ipopt's max_iter: iterations per solve"),
      number_option("max_time_s", &G::max_time_s, 1e-300, 1e20,
                    "Ipopt's max_cpu_time: CPU time per solve [s]"),
      number_option("mu_init", &G::mu_init, 1e-300, 1e20, "Ipopt's mu_init of a cold solve"),
      number_option("warm_start", &G::warm_start, 0, 1,
                    "1: from the second round, warm from the last optimum and its multipliers"),
      number_option("warm_mu_init", &G::warm_mu_init, 1e-300, 1e20,
                    "Ipopt's mu_init of a warm solve"),
      number_option("seed_slsqp", &G::seed_slsqp, 0, 1,
                    "1: SLSQP's exchange finds the nodes, Ipopt solves on them from its point"),
      choice_option("linear_solver", &G::linear_solver,
                    {kkt_solver_choices[0], kkt_solver_choices[1]},
                    "the KKT solver: auto (dense LAPACK for small systems, else MUMPS) or mumps")};
  return fields;
}

// general_poly's options: warm from the second round of the exchange.
void configure(Ipopt::OptionsList& opts, const GeneralIpoptOptions& o, const GeneralFormulation& f,
               const Eigen::VectorXd& start_mu) {
  opts.SetNumericValue("tol", o.tol);
  opts.SetNumericValue("constr_viol_tol", o.tol);
  opts.SetNumericValue("acceptable_tol", 1e-8);
  opts.SetNumericValue("bound_relax_factor", 0.0);
  opts.SetIntegerValue("max_iter", o.max_iter);
  opts.SetNumericValue("max_cpu_time", o.max_time_s);
  // Warm: each exchange round starts at the last optimum, where a small barrier suffices.
  opts.SetStringValue("mu_strategy", "monotone");
  opts.SetNumericValue("mu_init", o.mu_init);
  opts.SetStringValue("nlp_scaling_method", "none");
  opts.SetIntegerValue("mumps_mem_percent", 1000);
  // The variables are O(1) by construction (general_formulation), so MUMPS's own scaling of
  // the KKT matrix buys nothing here and costs time in each iteration; one refinement step
  // less per solve too (Ipopt still refines when the residual asks). The effect on
  // BM_method/general_poly: docs/performance.md.
  opts.SetIntegerValue("mumps_scaling", 0);
  opts.SetIntegerValue("mumps_permuting_scaling", 0);
  opts.SetIntegerValue("min_refinement_steps", 0);
  choose_kkt_solver(opts, kkt_dimension(f.size(), 0, f.node_count()), o.linear_solver);
  // From the second round: the last optimum and its multipliers, pushed off the bounds only
  // a little (warm_start_*), with a small barrier.
  const bool warm = start_mu.size() == f.node_count() && o.warm_start;
  opts.SetStringValue("warm_start_init_point", warm ? "yes" : "no");
  if (warm) {
    opts.SetNumericValue("mu_init", o.warm_mu_init);
    opts.SetNumericValue("warm_start_bound_push", 1e-9);
    opts.SetNumericValue("warm_start_slack_bound_push", 1e-9);
    opts.SetNumericValue("warm_start_mult_bound_push", 1e-9);
  }
}

GeneralInnerOutcome solve_once(const GeneralIpoptOptions& o, const GeneralFormulation& f,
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
  OptionTable options = general_option_table({});
  const OptionTable own = option_table(general_ipopt_fields(), GeneralIpoptOptions{});
  options.insert(options.end(), own.begin(), own.end());
  return {"general_poly",
          "best polynomial of degree m (default n) at rest at both ends: Ipopt, exchange "
          "(seeded by SLSQP's), bracket [scaled feasible, dual]",
          MethodRole::bound,
          tol::method::general_poly,
          options,
          [](const Problem& p, const Options& given) {
            const GeneralIpoptOptions o = read_options(general_ipopt_fields(), given);
            const GeneralInnerSolve ipopt =
                [&](const GeneralFormulation& f, const Eigen::VectorXd& start,
                    const Eigen::VectorXd& start_mu) { return solve_once(o, f, start, start_mu); };
            // Ipopt pays 6 to 20 interior-point iterations a round however close its start,
            // SLSQP a few evaluations: SLSQP's exchange finds the nodes, Ipopt solves on them
            // from its point and gives the multipliers of the bracket's dual end.
            const GeneralSlsqpOptions slsqp_options;
            const GeneralInnerSolve slsqp = [&](const GeneralFormulation& f,
                                                const Eigen::VectorXd& start,
                                                const Eigen::VectorXd&) {
              return general_slsqp_solve(slsqp_options, f, start);
            };
            return solve_general(p, general_options_from(given), ipopt,
                                 o.seed_slsqp ? &slsqp : nullptr);
          },
          BoundKind::polynomial};
}

}  // namespace arcverify::detail
