#include "arcverify/methods/local_search.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <nlopt.hpp>

namespace arcverify {
namespace {

struct SearchState {
  const LocalObjective* objective;
  std::vector<double> best;
  double best_value = -INFINITY;
  bool stopped = false;
  std::exception_ptr error;
};

double call_objective(unsigned n, const double* x, double* /*gradient*/, void* data) {
  auto& s = *static_cast<SearchState*>(data);
  if (s.stopped) return s.best_value;
  try {
    const std::vector<double> point(x, x + n);
    bool stop = false;
    const double value = (*s.objective)(point, stop);
    if (value > s.best_value || s.best.empty()) {
      s.best_value = value;
      s.best = point;
    }
    if (stop) {
      s.stopped = true;
      throw nlopt::forced_stop();
    }
    return std::isfinite(value) ? value : -1e300;
  } catch (const nlopt::forced_stop&) {
    throw;
  } catch (...) {
    s.error = std::current_exception();
    s.stopped = true;
    throw nlopt::forced_stop();
  }
}

}  // namespace

std::vector<double> maximize_locally(const LocalObjective& objective, std::vector<double> start,
                                     const std::vector<double>& lower,
                                     const std::vector<double>& upper,
                                     const LocalSearchOptions& options) {
  SearchState state{&objective, start, -INFINITY, false, nullptr};
  const unsigned n = static_cast<unsigned>(start.size());
  // BOBYQA needs two dimensions or more; a line is searched by Nelder-Mead's simplex.
  nlopt::opt opt(n >= 2 ? nlopt::LN_BOBYQA : nlopt::LN_NELDERMEAD, n);
  opt.set_lower_bounds(lower);
  opt.set_upper_bounds(upper);
  opt.set_max_objective(call_objective, &state);
  opt.set_maxeval(std::max(options.max_evaluations, 1));
  opt.set_xtol_rel(options.relative_xtol);
  std::vector<double> step(n);
  for (unsigned i = 0; i < n; ++i) {
    step[i] = std::min(options.initial_step, 0.5 * (upper[i] - lower[i]));
    start[i] = std::clamp(start[i], lower[i], upper[i]);
  }
  opt.set_initial_step(step);
  double value = 0.0;
  try {
    opt.optimize(start, value);
  } catch (const std::exception&) {
    // A forced stop or NLopt's own failure (roundoff_limited): the best point seen stands.
  }
  if (state.error) std::rethrow_exception(state.error);
  return state.best.empty() ? start : state.best;
}

}  // namespace arcverify
