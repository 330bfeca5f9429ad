#include "arcverify/methods/exchange_options.hpp"

#include <cfloat>

namespace arcverify {
namespace {

const std::vector<OptionField<ExchangeOptions>>& exchange_fields() {
  using E = ExchangeOptions;
  static const std::vector<OptionField<E>> fields{
      number_option("nodes", &E::nodes, 2, 100000, "initial uniform tau nodes, both ends included"),
      number_option("max_rounds", &E::max_rounds, 1, 10000, "solves of the exchange at most"),
      number_option("start", &E::start, DBL_MIN, 1.0,
                    "first point: theta2 = start * U, at rest at the end [-]"),
      number_option("start_exchange", &E::start_exchange, 0, 1,
                    "1: the start point's worst tau is a node before the first solve"),
      number_option("feasibility_tol", &E::feasibility_tol, 0.0, 1.0,
                    "certified max |a|/Phi may exceed 1 by this [-]"),
      number_option("active_tol", &E::active_tol, 0.0, 1.0,
                    "a point whose certified max |a|/Phi is below 1 - active_tol is not optimal "
                    "[-]"),
      number_option(
          "scale_samples", &E::scale_samples, 1, 100000,
          "tau samples, uniform in tau^(n-1), for the a-priori scale U of the variables")};
  return fields;
}

}  // namespace

OptionTable exchange_option_table(const ExchangeOptions& defaults) {
  return option_table(exchange_fields(), defaults);
}

ExchangeOptions exchange_options_from(const Options& o) {
  return read_options(exchange_fields(), o);
}

}  // namespace arcverify
