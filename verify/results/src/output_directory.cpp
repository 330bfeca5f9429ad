#include "arcverify/results/output_directory.hpp"

#include <filesystem>
#include <system_error>

#include "arcverify/solver/problem.hpp"

namespace arcverify {

void make_output_directory(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(path, ec)) return;
  if (fs::exists(path, ec)) {
    throw InvalidInput("--out " + path + ": exists and is not a directory");
  }
  fs::create_directories(path, ec);
  if (ec) throw InvalidInput("--out " + path + ": cannot be made: " + ec.message());
}

}  // namespace arcverify
