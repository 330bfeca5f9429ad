#pragma once
// A case's identity in every file: built from its values, so that it is the same in every run,
// shard and merge (`n4_tf5_phi1_c1`).
#include <string>

#include "arcverify/solver/problem.hpp"

namespace arcverify {

std::string case_id(const Problem& problem);

}  // namespace arcverify
