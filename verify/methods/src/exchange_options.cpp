#include "arcverify/methods/exchange_options.hpp"

#include <cfloat>

#include "arcverify/methods/method_options.hpp"

namespace arcverify {

Options exchange_option_list(const ExchangeOptions& o) {
  return {{"nodes", static_cast<long long>(o.nodes)},
          {"max_rounds", static_cast<long long>(o.max_rounds)},
          {"start", o.start},
          {"start_exchange", o.start_exchange ? 1LL : 0LL},
          {"feasibility_tol", o.feasibility_tol},
          {"active_tol", o.active_tol},
          {"scale_samples", static_cast<long long>(o.scale_samples)}};
}

ExchangeOptions exchange_options_from(const Options& o) {
  ExchangeOptions e;
  e.nodes = static_cast<int>(option_int(o, "nodes"));
  e.max_rounds = static_cast<int>(option_int(o, "max_rounds"));
  e.start = option_double(o, "start");
  e.start_exchange = option_int(o, "start_exchange") != 0;
  e.feasibility_tol = option_double(o, "feasibility_tol");
  e.active_tol = option_double(o, "active_tol");
  e.scale_samples = static_cast<int>(option_int(o, "scale_samples"));
  return e;
}

void check_exchange_options(const Options& o) {
  require_between(o, "nodes", 2, 100000);
  require_between(o, "max_rounds", 1, 10000);
  require_between(o, "start", DBL_MIN, 1.0);
  require_between(o, "start_exchange", 0, 1);
  require_between(o, "feasibility_tol", 0.0, 1.0);
  require_between(o, "active_tol", 0.0, 1.0);
  require_between(o, "scale_samples", 1, 100000);
}

}  // namespace arcverify
