#pragma once
// environment.json: the machine and the build that made a run's numbers, beside the library
// versions its manifest records: the CPU (model, flags), the vector features the build uses
// (compile time: -ffp-contract=off and the __FMA__/__AVX__... macros), glibc and libm, the
// kernel, the OS, the compiler with the flags and build type configured.
#include <string>
#include <utility>
#include <vector>

#include "arcverify/results/result_fields.hpp"

namespace arcverify::bundle {

// This machine and this build, with `versions` (a manifest's, or tool_versions()) under
// "versions", in their order.
Json environment_json(const std::vector<std::pair<std::string, std::string>>& versions);

// A key whose value differs between two environments, side by side ("-" where absent).
struct EnvironmentDifference {
  std::string key;  // dotted: "cpu.model", "versions.ipopt"
  std::string recorded, here;
};

// Every leaf that differs, in the order of the recorded document, then the keys only here. The
// CPU's flags are compared as sets: the difference names the flags one side lacks.
std::vector<EnvironmentDifference> environment_differences(const Json& recorded, const Json& here);

}  // namespace arcverify::bundle
