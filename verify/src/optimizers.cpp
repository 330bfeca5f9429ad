#include "arcverify/verify/optimizers.hpp"

namespace arcverify {

std::vector<MethodSpec> optimizer_methods() {
  return {};
}

}  // namespace arcverify
