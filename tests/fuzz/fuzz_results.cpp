// libFuzzer target: results.jsonl as report, merge and resume read it (read_results). Bad input
// must be InvalidInput; anything else is a defect.
#include <cstdint>

#include "arcverify/results/result_line.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    arcverify::read_results(arcverify::fuzz::as_file(data, size));
  } catch (const arcverify::InvalidInput&) {
  }
  return 0;
}
