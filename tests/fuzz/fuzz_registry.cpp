// libFuzzer target: the registry of known findings (TOML). Bad input must be InvalidInput;
// anything else is a defect.
#include <cstdint>

#include "arcverify/compare/known_findings.hpp"
#include "arcverify/solver/problem.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    arcverify::load_registry(arcverify::fuzz::as_file(data, size));
  } catch (const arcverify::InvalidInput&) {
  }
  return 0;
}
