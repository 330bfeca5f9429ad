#pragma once
// The paper's errata (docs/design.md §2.2), each checked on a problem: does it bite here, and by
// how much.
#include <string>
#include <vector>

#include "arcverify/solver/problem.hpp"

namespace arcverify {

struct ErratumCheck {
  std::string id;           // stable name, used by the registry of known findings
  std::string equations;    // where it is printed
  std::string description;  // what is wrong and what is right
  bool bites = false;       // does it change a number for this problem
  double printed = 0.0;     // the printed formula's value
  double corrected = 0.0;   // the corrected value
  std::string quantity;     // what the two values are, with unit
};

std::vector<ErratumCheck> check_errata(const Problem& problem);

}  // namespace arcverify
