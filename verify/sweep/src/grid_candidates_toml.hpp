#pragma once
// Internal to grid files: the [candidates] table (grid_candidates.hpp says its keys).
#include <toml++/toml.h>

#include <string>
#include <vector>

#include "arcverify/candidates/candidate_spec.hpp"

namespace arcverify::detail {

// Throws InvalidInput naming the file, line and key.
std::vector<CandidateSpec> parse_candidates(const std::string& source, const toml::table& table);

}  // namespace arcverify::detail
