#include "arcverify/results/shell_command.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string_view>
#include <system_error>

namespace arcverify {

namespace fs = std::filesystem;

std::string shell_word(const std::string& word) {
  const bool safe = !word.empty() && std::all_of(word.begin(), word.end(), [](char ch) {
    return (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') ||
           std::string_view("_-.,:/=+@%").find(ch) != std::string_view::npos;
  });
  if (safe) return word;
  std::string out = "'";
  for (char ch : word) out += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return out + "'";
}

std::string running_executable() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : exe.string();
}

std::string program_word(const std::string& executable, const std::string& path) {
  if (executable.empty()) return "arcverify";
  std::string_view rest = path;
  while (true) {
    const std::size_t colon = rest.find(':');
    // An empty entry of PATH is the current directory, which a pasted command cannot rely on.
    if (const std::string_view dir = rest.substr(0, colon); !dir.empty()) {
      const fs::path found = fs::path(dir) / "arcverify";
      std::error_code ec;
      if (fs::is_regular_file(found, ec)) {
        // The shell runs the first one it finds: the same file, or some other arcverify.
        if (fs::equivalent(found, executable, ec)) return "arcverify";
        break;
      }
    }
    if (colon == std::string_view::npos) break;
    rest.remove_prefix(colon + 1);
  }
  return shell_word(executable);
}

std::string this_program_word() {
  const char* path = std::getenv("PATH");
  return program_word(running_executable(), path ? path : "");
}

}  // namespace arcverify
