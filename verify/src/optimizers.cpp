#include "arcverify/verify/optimizers.hpp"

#include "adapters.hpp"

namespace arcverify {

std::vector<MethodSpec> optimizer_methods() {
  std::vector<MethodSpec> methods{detail::ipopt_method()};
  for (auto& m : detail::nlopt_methods()) methods.push_back(std::move(m));
  return methods;
}

}  // namespace arcverify
