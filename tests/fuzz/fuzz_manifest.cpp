// libFuzzer target: manifest.json as every reader takes it (read_manifest), then written again
// (manifest_json) and the grid it records expanded again (recorded_grid, as report and merge
// do). Bad input must be InvalidInput; anything else is a defect.
#include <cstdint>

#include "arcverify/results/manifest.hpp"
#include "arcverify/sweep/manifest.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const arcverify::Manifest manifest =
        arcverify::read_manifest(arcverify::fuzz::as_file(data, size));
    arcverify::manifest_json(manifest).dump();
    arcverify::recorded_grid(manifest, "fuzz");
  } catch (const arcverify::InvalidInput&) {
  }
  return 0;
}
