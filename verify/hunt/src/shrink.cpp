#include "shrink.hpp"

#include "phases.hpp"

namespace arcverify::detail {
namespace {

struct Shrinker {
  Evaluator& evaluator;
  const std::string& method;
  const std::string& kind;
  int left = hunt_limits::shrink_evaluations;

  // Whether `c` still earns the kind; its badness then in `badness`.
  bool earns(const HuntCase& c, double& badness) {
    if (left <= 0) return false;
    --left;
    const auto e = evaluator.run({c}, {method}, "shrink", false);
    if (e.empty()) return false;  // outside the domain
    const MethodVerdict& v = e.front().verdicts.front();
    if (v.kind != kind || !(v.badness > 0.0)) return false;
    badness = v.badness;
    return true;
  }

  // The first value of the simplest level that still earns the kind, on one axis.
  void axis(HuntCase& c, double HuntCase::*field, double lo, double hi, double& badness) {
    for (const auto& level : simpler_values(c.*field, lo, hi)) {
      for (const double v : level) {
        HuntCase trial = c;
        trial.*field = v;
        if (earns(trial, badness)) {
          c = trial;
          return;
        }
      }
    }
  }
};

}  // namespace

HuntCase shrink_case(const HuntBox& box, Evaluator& evaluator, const std::string& method,
                     const std::string& kind, HuntCase found, double& badness) {
  Shrinker s{evaluator, method, kind};
  for (int n = box.n_lo; n < found.n && n < box.n_lo + 8; ++n) {
    HuntCase trial = found;
    trial.n = n;
    if (s.earns(trial, badness)) {
      found = trial;
      break;
    }
  }
  s.axis(found, &HuntCase::kappa, box.kappa_lo, box.kappa_hi, badness);
  s.axis(found, &HuntCase::tf, box.tf_lo, box.tf_hi, badness);
  s.axis(found, &HuntCase::c, box.c_lo, box.c_hi, badness);
  return found;
}

}  // namespace arcverify::detail
