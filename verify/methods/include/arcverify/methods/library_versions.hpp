#pragma once
// The versions of the optimizer libraries the methods are built on, for manifests. Asked of the
// adapters, so that nothing outside methods/ includes an optimizer's header.
#include <string>
#include <utility>
#include <vector>

namespace arcverify {

// (library, version) pairs: ipopt, nlopt.
std::vector<std::pair<std::string, std::string>> optimizer_library_versions();

}  // namespace arcverify
