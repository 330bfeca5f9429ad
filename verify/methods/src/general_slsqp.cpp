// NLopt SLSQP on the general polynomial problem: the same formulation and exchange as
// general_poly, a second solver to cross-check its bracket. SLSQP returns no multipliers, so the
// dual end of the bracket uses estimated ones (general_formulation.hpp).
#include <nlopt.hpp>

#include <cmath>
#include <vector>

#include "adapters.hpp"
#include "general_exchange.hpp"
#include "general_slsqp.hpp"

namespace arcverify::detail {
namespace {

double objective(unsigned n, const double* x, double* grad, void* data) {
  const auto& f = *static_cast<const GeneralFormulation*>(data);
  if (grad) Eigen::Map<Eigen::VectorXd>(grad, n) = f.objective_gradient();
  return f.objective(Eigen::Map<const Eigen::VectorXd>(x, n));
}

void constraints(unsigned m, double* result, unsigned n, const double* x, double* grad,
                 void* data) {
  const auto& f = *static_cast<const GeneralFormulation*>(data);
  const Eigen::VectorXd y = Eigen::Map<const Eigen::VectorXd>(x, n);
  for (unsigned j = 0; j < m; ++j) {
    result[j] = f.constraint(static_cast<int>(j), y);
    if (grad) {
      Eigen::Map<Eigen::VectorXd>(grad + static_cast<std::size_t>(j) * n, n) =
          f.constraint_gradient(static_cast<int>(j), y);
    }
  }
}

const std::vector<OptionField<GeneralSlsqpOptions>>& general_slsqp_fields() {
  using G = GeneralSlsqpOptions;
  static const std::vector<OptionField<G>> fields{
      number_option("ftol_rel", &G::ftol_rel, 0.0, 1.0, "NLopt's ftol_rel, and its xtol_rel [-]"),
      number_option("constraint_tol", &G::constraint_tol, 0.0, 1.0,
                    "NLopt's tolerance of each node constraint [-]"),
      number_option("maxeval", &G::maxeval, 1, 1e9, "NLopt's maxeval: evaluations per solve"),
      number_option("max_time_s", &G::max_time_s, 1e-300, 1e20,
                    "NLopt's maxtime: time per solve [s]")};
  return fields;
}

}  // namespace

GeneralInnerOutcome general_slsqp_solve(const GeneralSlsqpOptions& o, const GeneralFormulation& f,
                                        const Eigen::VectorXd& start) {
  GeneralInnerOutcome out;
  const auto n = static_cast<unsigned>(f.size());
  std::vector<double> x(start.data(), start.data() + start.size());
  try {
    nlopt::opt opt(nlopt::LD_SLSQP, n);
    opt.set_min_objective(objective, const_cast<GeneralFormulation*>(&f));
    const std::vector<double> tolerances(static_cast<std::size_t>(f.node_count()),
                                         o.constraint_tol);
    opt.add_inequality_mconstraint(constraints, const_cast<GeneralFormulation*>(&f), tolerances);
    opt.set_ftol_rel(o.ftol_rel);
    opt.set_xtol_rel(o.ftol_rel);
    opt.set_maxeval(o.maxeval);
    opt.set_maxtime(o.max_time_s);
    double value = 0.0;
    nlopt::result code = nlopt::FAILURE;
    try {
      code = opt.optimize(x, value);
    } catch (const nlopt::roundoff_limited&) {
      code = nlopt::ROUNDOFF_LIMITED;  // x was written before the throw
    }
    out.evaluations = opt.get_numevals();
    const bool converged = code == nlopt::SUCCESS || code == nlopt::FTOL_REACHED ||
                           code == nlopt::XTOL_REACHED || code == nlopt::ROUNDOFF_LIMITED;
    out.status = converged                        ? Status::ok
                 : code == nlopt::MAXTIME_REACHED ? Status::timeout
                                                  : Status::failed;
    out.message = "NLopt LD_SLSQP: code " + std::to_string(static_cast<int>(code));
  } catch (const std::exception& e) {
    out.status = Status::failed;
    out.message = std::string("NLopt threw: ") + e.what();
  }
  out.y = Eigen::Map<const Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(x.size()));
  out.point_usable = out.y.allFinite();
  return out;
}

MethodSpec general_poly_slsqp_method() {
  // SLSQP returns no multipliers: the estimated ones make the dual end much looser (how much:
  // docs/science.md, on grids/best_possible.toml), so its bracket is a cross-check of the lower
  // end more than a certificate of optimality.
  GeneralOptions own_defaults;
  own_defaults.bracket_tol = 0.1;
  OptionTable options = general_option_table(own_defaults);
  const OptionTable own = option_table(general_slsqp_fields(), GeneralSlsqpOptions{});
  options.insert(options.end(), own.begin(), own.end());
  return {"general_poly_slsqp",
          "the same degree-m problem through NLopt SLSQP: an independent bracket",
          MethodRole::bound,
          tol::method::general_poly,
          options,
          [](const Problem& p, const Options& given) {
            const GeneralSlsqpOptions o = read_options(general_slsqp_fields(), given);
            return solve_general(
                p, general_options_from(given),
                [&](const GeneralFormulation& f, const Eigen::VectorXd& start,
                    const Eigen::VectorXd&) { return general_slsqp_solve(o, f, start); });
          },
          BoundKind::polynomial};
}

}  // namespace arcverify::detail
