#include "interval_verdict.hpp"

#include <fmt/format.h>

namespace arcverify {

void record_interval_verdict(const IntervalProof& proof, MethodResult& r) {
  r.proved = proof.proved();
  // The interval reported is the interval proved: its upper end is the one shown infeasible,
  // which may lie a few ulps above the reference's (lambda2 stays the best estimate inside).
  if (proof.upper_infeasible) r.lambda2_interval->second = proof.upper_lambda2;
  r.evaluations += proof.boxes;
  r.message += proof.proved() ? fmt::format("; interval proved in ball arithmetic ({} tau pieces)",
                                            proof.boxes)
                              : "; " + std::string(interval_not_proved) + proof.failure;
}

}  // namespace arcverify
