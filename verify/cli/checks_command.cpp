#include <iostream>
#include <memory>
#include <string>

#include "arcverify/compare/checks.hpp"
#include "commands.hpp"

namespace arcverify::cli {

// The table of checks as the comparison applies it (checks.hpp); docs/reference.md's table of
// checks is this command's Markdown.
void add_checks_command(CLI::App& app, std::function<int()>& run) {
  auto format = std::make_shared<std::string>("markdown");
  CLI::App* cmd = app.add_subcommand(
      "checks",
      "Print the table of checks: each flag kind, the methods it applies to, its tolerances "
      "and its meaning. Exit 0");
  cmd->add_option("--format", *format, "markdown (default) or json")
      ->check(CLI::IsMember({"markdown", "json"}));
  cmd->callback([format, &run] {
    run = [format] {
      if (*format == "json") {
        std::cout << checks_json().dump(2) << "\n";
      } else {
        std::cout << checks_markdown();
      }
      return exit_code::ok;
    };
  });
}

}  // namespace arcverify::cli
