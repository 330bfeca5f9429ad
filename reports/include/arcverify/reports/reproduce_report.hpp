#pragma once
// The documents of `arcverify reproduce`: DIR/reproduce.md and reproduce.html (one document
// model) and DIR/reproduce.json, from a Reproduction (verify/bundle/reproduce.hpp).
#include <string>
#include <vector>

#include "arcverify/bundle/reproduce.hpp"

namespace arcverify::reports {

// One line with the counts: REPRODUCED, REPRODUCED IN PART (nothing differs, some results could
// not be made here: a candidate that cannot run) or NOT REPRODUCED.
std::string reproduce_verdict(const bundle::Reproduction& r);

// Writes the three files into r.out_dir and returns their paths.
std::vector<std::string> write_reproduce_report(const bundle::Reproduction& r);

}  // namespace arcverify::reports
