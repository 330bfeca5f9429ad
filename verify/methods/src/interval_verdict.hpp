#pragma once
// What a proof of the certified interval (arcverify/proof/interval_proof.hpp) makes of the
// certified result (docs/design.md §2.5): proved only when both ends are, the upper end the one
// shown infeasible, and the reason in the message where a part failed. Apart from the proof
// itself, so that a test can hand it each outcome, including those no valid input produces
// today (an upper end that fails while the lower one proves).
#include "arcverify/proof/interval_proof.hpp"
#include "arcverify/results/method_result.hpp"

namespace arcverify {

// r: an ok result with lambda2_interval; the interval's upper end becomes proof.upper_lambda2
// where that end was proved.
void record_interval_verdict(const IntervalProof& proof, MethodResult& r);

}  // namespace arcverify
