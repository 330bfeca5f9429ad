#include "arcverify/methods/library_versions.hpp"

#include "adapters.hpp"

namespace arcverify {

std::vector<std::pair<std::string, std::string>> optimizer_library_versions() {
  return {{"ipopt", detail::ipopt_version()}, {"nlopt", detail::nlopt_version()}};
}

}  // namespace arcverify
