// `arcverify completion bash`: the shell completion script, generated from the app it runs in.
#include <iostream>
#include <memory>

#include "arcverify/methods/catalogue.hpp"
#include "bash_completion.hpp"
#include "commands.hpp"

namespace arcverify::cli {

void add_completion_command(CLI::App& app, std::function<int()>& run) {
  auto shell = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "completion", "Print the shell completion script (bash): source it, or install it");
  cmd->add_option("shell", *shell, "the shell: bash")->required()->check(CLI::IsMember({"bash"}));
  // The walk happens when it runs: by then every subcommand is on the app.
  cmd->callback([shell, &app, &run] {
    run = [&app] {
      std::vector<std::string> names{"all"};
      for (const auto& m : method_names()) names.push_back(m);
      for (const auto& m : nlopt_algorithm_methods()) names.push_back(m);
      std::cout << bash_completion(app, names);
      return exit_code::ok;
    };
  });
}

}  // namespace arcverify::cli
