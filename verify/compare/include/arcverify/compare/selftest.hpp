#pragma once
// Detection power, checked by the tool itself: plant known faults, run the comparison on a
// small grid, and see that each is caught and that the clean run raises no new flag.
#include <string>
#include <vector>

#include "arcverify/compare/comparison.hpp"

namespace arcverify {

struct PlantedFault {
  std::string name;
  std::string description;
  std::string case_id;
  std::string method;
  bool caught = false;
  std::string caught_as;  // the kinds of the new flags it raised
};

struct SelftestOutcome {
  long long cases = 0;
  long long clean_new_flags = 0;
  long long clean_known_flags = 0;
  std::vector<std::string> clean_flag_examples;
  std::vector<PlantedFault> faults;
  bool passed() const;
};

SelftestOutcome run_selftest(const std::vector<KnownFinding>& registry);

}  // namespace arcverify
