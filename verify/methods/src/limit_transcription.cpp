// The physical limit by direct transcription (docs/design.md §2.10), an independent numerical check
// of its closed form: u = w' piecewise constant on N intervals, so w is piecewise linear, and since
// w^4 is convex the constraint u^2 + w^4 <= kappa^2 at both ends of each interval is the constraint
// on all of it. Every feasible point is a trajectory; scaled into feasibility exactly checked,
// its distance is a certified lower bound of the limit, which must approach it from below as N
// grows. Ipopt with sparse exact derivatives (two per constraint, a tridiagonal Hessian).
#include <IpTNLP.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "adapters.hpp"
#include "arcverify/results/method_result.hpp"
#include "ipopt_session.hpp"

namespace arcverify::detail {
namespace {

using Ipopt::Index;
using Ipopt::Number;

// Variables y_k = w_k / U, k = 1..N-1 (w_0 = w_N = 0), U = min(kappa, sqrt(kappa)).
// Constraint 2i + e (e = 0: left end, 1: right end of interval i):
//   a (y_{i+1} - y_i)^2 + b y_{i+e}^4 - 1 <= 0, a = (U N / kappa)^2, b = U^4 / kappa^2.
class Transcription {
 public:
  Transcription(double kappa, int intervals)
      : n_(intervals), kappa_(kappa), scale_(std::min(kappa, std::sqrt(kappa))) {
    a_ = (scale_ * n_ / kappa) * (scale_ * n_ / kappa);
    b_ = (scale_ * scale_ / kappa) * (scale_ * scale_ / kappa);
  }
  int variables() const { return n_ - 1; }
  int constraints() const { return 2 * n_; }
  double scale() const { return scale_; }
  double kappa() const { return kappa_; }
  int intervals() const { return n_; }
  // y at node k, 0 at both ends.
  static double at(const Number* y, int k, int n) { return k == 0 || k == n ? 0.0 : y[k - 1]; }
  double value(const Number* y, int c) const {
    const int i = c / 2, e = c % 2;
    const double d = at(y, i + 1, n_) - at(y, i, n_), w = at(y, i + e, n_);
    return a_ * d * d + b_ * w * w * w * w - 1.0;
  }
  double a() const { return a_; }
  double b() const { return b_; }

 private:
  int n_;
  double kappa_, scale_, a_, b_;
};

class TranscriptionTnlp final : public Ipopt::TNLP {
 public:
  explicit TranscriptionTnlp(const Transcription& t) : t_(t) {}
  const std::vector<double>& solution() const { return solution_; }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h,
                    IndexStyleEnum& style) override {
    n = t_.variables();
    m = t_.constraints();
    nnz_jac = 0;
    for (Index c = 0; c < m; ++c) nnz_jac += static_cast<Index>(entries(c).size());
    nnz_h = 2 * n - 1;  // diagonal and first subdiagonal
    style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    for (Index k = 0; k < n; ++k) x_l[k] = -1e19, x_u[k] = 1e19;
    for (Index c = 0; c < m; ++c) g_l[c] = -1e19, g_u[c] = 0.0;
    return true;
  }

  bool get_starting_point(Index n, bool, Number* x, bool, Number*, Number*, Index, bool,
                          Number*) override {
    // A feasible tent well inside: w = A min(tau, 1 - tau) with A <= kappa / 2 and A/2 small.
    const double amplitude = 0.25 * std::min(t_.kappa(), std::sqrt(t_.kappa()));
    for (Index k = 0; k < n; ++k) {
      const double tau = static_cast<double>(k + 1) / t_.intervals();
      x[k] = amplitude * std::min(tau, 1.0 - tau) / t_.scale();
    }
    return true;
  }

  bool eval_f(Index n, const Number* x, bool, Number& f) override {
    double sum = 0.0;
    for (Index k = 0; k < n; ++k) sum += x[k];
    f = -sum / t_.intervals() * 4.0;
    return true;
  }

  bool eval_grad_f(Index n, const Number*, bool, Number* g) override {
    for (Index k = 0; k < n; ++k) g[k] = -4.0 / t_.intervals();
    return true;
  }

  bool eval_g(Index, const Number* x, bool, Index m, Number* g) override {
    for (Index c = 0; c < m; ++c) g[c] = t_.value(x, c);
    return true;
  }

  bool eval_jac_g(Index, const Number* x, bool, Index m, Index, Index* rows, Index* cols,
                  Number* values) override {
    Index k = 0;
    const int n = t_.intervals();
    for (Index c = 0; c < m; ++c) {
      const int i = c / 2, e = c % 2;
      for (const int node : entries(c)) {
        if (!values) {
          rows[k] = c, cols[k] = node - 1, ++k;
          continue;
        }
        const double d = Transcription::at(x, i + 1, n) - Transcription::at(x, i, n);
        const double w = Transcription::at(x, i + e, n);
        double v = 2.0 * t_.a() * d * (node == i + 1 ? 1.0 : -1.0);
        if (node == i + e) v += 4.0 * t_.b() * w * w * w;
        values[k++] = v;
      }
    }
    return true;
  }

  bool eval_h(Index n, const Number* x, bool, Number, Index m, const Number* lambda, bool, Index,
              Index* rows, Index* cols, Number* values) override {
    // Entry k: (k, k) for k < n, then (k + 1, k) at n + k.
    if (!values) {
      for (Index k = 0; k < n; ++k) rows[k] = cols[k] = k;
      for (Index k = 0; k + 1 < n; ++k) rows[n + k] = k + 1, cols[n + k] = k;
      return true;
    }
    std::fill(values, values + (2 * static_cast<std::ptrdiff_t>(n) - 1), 0.0);
    const int intervals = t_.intervals();
    for (Index c = 0; c < m; ++c) {
      const int i = c / 2, e = c % 2;
      const double l = lambda[c];
      // a (y_{i+1} - y_i)^2: 2a on both diagonals, -2a off the diagonal.
      if (i >= 1) values[i - 1] += 2.0 * t_.a() * l;
      if (i + 1 <= n) values[i] += 2.0 * t_.a() * l;
      if (i >= 1 && i + 1 <= n) values[n + i - 1] -= 2.0 * t_.a() * l;
      const int node = i + e;
      if (node >= 1 && node <= n) {
        const double w = Transcription::at(x, node, intervals);
        values[node - 1] += 12.0 * t_.b() * w * w * l;
      }
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*,
                         const Number*, Index, const Number*, const Number*, Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    if (x) solution_.assign(x, x + n);
  }

 private:
  // The variables (node numbers 1..N-1) constraint c depends on.
  std::vector<int> entries(Index c) const {
    const int i = static_cast<int>(c) / 2, n = t_.intervals();
    std::vector<int> out;
    for (const int node : {i, i + 1}) {
      if (node >= 1 && node <= n - 1) out.push_back(node);
    }
    return out;
  }

  const Transcription& t_;
  std::vector<double> solution_;
};

// The exact check of a transcribed point (the constraint at interval ends is the constraint
// everywhere): its largest |a| / Phi, rounded up.
double max_ratio(const Transcription& t, const std::vector<double>& y) {
  const int n = t.intervals();
  double worst = 0.0;
  for (int i = 0; i < n; ++i) {
    const double u =
        (Transcription::at(y.data(), i + 1, n) - Transcription::at(y.data(), i, n)) * t.scale() * n;
    for (const int node : {i, i + 1}) {
      const double w = Transcription::at(y.data(), node, n) * t.scale();
      worst = std::max(worst, u * u + w * w * w * w);
    }
  }
  return std::sqrt(worst) / t.kappa() * (1.0 + 8 * std::numeric_limits<double>::epsilon());
}

struct TranscriptionOptions {
  int intervals = 200;       // N: u piecewise constant on N intervals
  double tol = 1e-10;        // Ipopt's tol and constr_viol_tol [-]
  int max_iter = 1000;       // Ipopt's max_iter
  double max_time_s = 30.0;  // Ipopt's max_cpu_time [s]
  // Monotone from 1e-2: with adaptive, Ipopt can end in restoration or at its iteration limit on
  // this problem (at kappa = 9 and 16, for two).
  std::string mu_strategy = "monotone";
  double mu_init = 1e-2;
};

const std::vector<OptionField<TranscriptionOptions>>& transcription_fields() {
  using T = TranscriptionOptions;
  static const std::vector<OptionField<T>> fields{
      number_option("intervals", &T::intervals, 2, 1e6, "N: u piecewise constant on N intervals"),
      number_option("tol", &T::tol, 1e-300, 1.0, "Ipopt's tol and constr_viol_tol [-]"),
      number_option("max_iter", &T::max_iter, 0, INT_MAX, "Ipopt's max_iter"),
      number_option("max_time_s", &T::max_time_s, 1e-300, 1e20, "Ipopt's max_cpu_time [s]"),
      choice_option("mu_strategy", &T::mu_strategy, {"monotone", "adaptive"},
                    "Ipopt's mu_strategy: the barrier parameter's update"),
      number_option("mu_init", &T::mu_init, 1e-300, 1e20, "Ipopt's mu_init")};
  return fields;
}

void configure(Ipopt::OptionsList& opts, const TranscriptionOptions& o) {
  opts.SetNumericValue("tol", o.tol);
  opts.SetNumericValue("constr_viol_tol", o.tol);
  opts.SetNumericValue("bound_relax_factor", 0.0);
  opts.SetIntegerValue("max_iter", o.max_iter);
  opts.SetNumericValue("max_cpu_time", o.max_time_s);
  opts.SetStringValue("mu_strategy", o.mu_strategy);
  opts.SetNumericValue("mu_init", o.mu_init);
  opts.SetStringValue("nlp_scaling_method", "none");
}

MethodResult transcribe(const Problem& problem, const Options& given) {
  const TranscriptionOptions o = read_options(transcription_fields(), given);
  try {
    validate(problem);
  } catch (const InvalidInput& e) {
    return invalid_result("", e);  // run_method names the method
  }
  MethodResult r;
  const int intervals = o.intervals;
  const Transcription t(kappa(problem), intervals);
  Ipopt::SmartPtr<TranscriptionTnlp> tnlp;
  const IpoptRun run = run_ipopt_on(
      tnlp, [&](Ipopt::OptionsList& opts) { configure(opts, o); }, t);
  r.iterations = run.counts.iterations;
  r.evaluations = run.counts.evaluations;
  if (!run.point_usable() || tnlp->solution().size() != static_cast<std::size_t>(t.variables())) {
    r.status = run.mapped_status() == Status::ok ? Status::failed : run.mapped_status();
    r.message = run.message;
    clear_numbers(r);
    return r;
  }
  const std::vector<double>& y = tnlp->solution();
  const double ratio = max_ratio(t, y);
  const double s =
      ratio > 1.0 ? (1.0 / ratio) * (1.0 - 8 * std::numeric_limits<double>::epsilon()) : 1.0;
  double sum = 0.0;
  for (double v : y) sum += v;
  const double distance = s * sum * t.scale() / intervals;  // int of w, trapezoids, ends 0
  r.status = run.mapped_status();
  r.lambda1 = r.lambda2 = std::numeric_limits<double>::quiet_NaN();
  r.s_max = distance * problem.c;
  r.max_accel_ratio = ratio > 1.0 ? s * ratio : ratio;  // s^2 u^2 + s^4 w^4 <= s^2 (u^2 + w^4)
  r.end_velocity = 0.0;
  r.message = fmt::format(
      "{} intervals: certified lower bound {:.12g} m (scaled by 1 - {:.2e}); "
      "Ipopt: {}",
      intervals, r.s_max, 1.0 - s, status_text(run.status));
  return r;
}

}  // namespace

MethodSpec limit_transcription_method() {
  return {"limit_transcription",
          "the physical limit by direct transcription (N intervals, Ipopt, sparse exact "
          "derivatives): a certified lower bound",
          MethodRole::bound,
          tol::method::limit_transcription,
          option_table(transcription_fields(), TranscriptionOptions{}),
          transcribe,
          BoundKind::transcription};
}

}  // namespace arcverify::detail
