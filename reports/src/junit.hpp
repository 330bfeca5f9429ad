#pragma once
// junit.xml: a suite per method, a test case per (case, method); a new flag is a failure, a
// known one a skip with the finding's reason.
#include <string>

#include "arcverify/compare/comparison.hpp"

namespace arcverify::reports {

std::string junit_xml(const Comparison& comparison);

}  // namespace arcverify::reports
