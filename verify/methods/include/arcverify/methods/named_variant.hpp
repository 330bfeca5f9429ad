#pragma once
// Named variants (grid files): a method of the catalogue with other option defaults, under a
// name of its own, so that it has a row of its own in every table and plot:
//   [variants.ipopt_adaptive]
//   method = "ipopt"
//   options = { mu_strategy = "adaptive" }
// It keeps the base method's role, tolerance and option table (its defaults changed); its options
// are checked as the base's would be, and -o NAME.key=value overrides them as for any method.
#include <string>
#include <vector>

#include "arcverify/results/method_result.hpp"

namespace arcverify {

struct VariantSpec {
  std::string name;  // letters, digits, _ . - (<= 64)
  std::string base;  // a method of the catalogue (grid files refuse a candidate: it has no options)
  std::vector<std::string> assignments;  // "key=value", as after "base." in -o base.key=value
};

// Adds it to the catalogue; the same spec again is a no-op. Throws InvalidInput naming the name,
// the base or the option that is wrong.
void add_variant(const VariantSpec& spec);

}  // namespace arcverify
