#include <iostream>
#include <memory>
#include <string>

#include "arcverify/methods/catalogue.hpp"
#include "commands.hpp"

namespace arcverify::cli {

// Every method's option table (option_table.hpp) as the check applies it; docs/reference.md's
// table of method options is this command's output.
void add_options_command(CLI::App& app, std::function<int()>& run) {
  auto methods = std::make_shared<std::string>("all");
  CLI::App* cmd = app.add_subcommand(
      "options",
      "Print every method's options as a Markdown table: key, type, default, allowed values and "
      "meaning, as -o METHOD.KEY=VALUE checks them. Exit 0");
  cmd->add_option("--methods", *methods, "methods to list, comma-separated, or all (default)");
  cmd->callback([methods, &run] {
    run = [methods] {
      std::cout << "| method | option | type | default | allowed | meaning |\n"
                << "| --- | --- | --- | --- | --- | --- |\n";
      auto cell = [](std::string text) {  // a Markdown cell: '|' escaped
        for (std::size_t at = text.find('|'); at != std::string::npos; at = text.find('|', at + 2))
          text.replace(at, 1, "\\|");
        return text;
      };
      for (const auto& name : parse_method_list(*methods)) {
        for (const auto& row : find_method(name)->options) {
          std::cout << "| " << name << " | `" << row.key << "` | " << type_name(row.value) << " | `"
                    << value_text(row.value) << "` | " << cell(allowed_text(row)) << " | "
                    << cell(row.meaning) << " |\n";
        }
      }
      return exit_code::ok;
    };
  });
}

}  // namespace arcverify::cli
