#include "arcverify/results/case_id.hpp"

#include <fmt/compile.h>
#include <fmt/format.h>

namespace arcverify {

std::string case_id(const Problem& p) {
  return fmt::format(FMT_COMPILE("n{}_tf{}_phi{}_c{}"), p.n, p.tf, p.phi, p.c);
}

}  // namespace arcverify
