// libFuzzer target: grid files (TOML). Bad input must be InvalidInput; any other exception, a
// crash or a sanitizer report is a defect.
#include <cstdint>
#include <string>

#include "arcverify/sweep/grid.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    arcverify::parse_grid(std::string(reinterpret_cast<const char*>(data), size), "fuzz.toml");
  } catch (const arcverify::InvalidInput&) {
  }
  return 0;
}
