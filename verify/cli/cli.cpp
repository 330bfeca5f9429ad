#include "cli.hpp"

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>
#include <memory>

#include "arcverify/results/git_revision.hpp"
#include "arcverify/solver/problem.hpp"
#include "arcverify/sweep/sweep.hpp"
#include "commands.hpp"

namespace arcverify::cli {

std::unique_ptr<CLI::App> make_app(std::function<int()>& run) {
  auto app = std::make_unique<CLI::App>(
      "arcverify: checks the closed-form optimal arc trajectory against a certified "
      "reference, Ipopt and NLopt",
      "arcverify");
  app->set_version_flag(
      "--version", std::string("arcverify ") + ARCVERIFY_VERSION + " (" + git_revision() + ")");
  app->require_subcommand(1);
  // One call a line, in the order of `arcverify --help`.
  add_solve_command(*app, run);
  add_sweep_command(*app, run);
  add_merge_command(*app, run);
  add_report_command(*app, run);
  add_run_command(*app, run);
  add_paper_command(*app, run);
  add_selftest_command(*app, run);
  add_history_command(*app, run);
  add_bundle_command(*app, run);
  add_reproduce_command(*app, run);
  add_checks_command(*app, run);
  add_options_command(*app, run);
  add_completion_command(*app, run);
  add_hunt_command(*app, run);
  return app;
}

int run_cli(int argc, char** argv) {
  std::function<int()> run;
  const auto app_owner = make_app(run);
  CLI::App& app = *app_owner;
  set_invocation(argc, argv);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    std::cerr << "arcverify: " << e.what() << " (see arcverify --help)\n";
    return exit_code::bad_input;
  }
  try {
    return run ? run() : exit_code::bad_input;
  } catch (const Interrupted& e) {
    std::cerr << "arcverify: " << e.what() << "\n";
    return exit_code::interrupted;
  } catch (const InvalidInput& e) {
    std::cerr << "arcverify: " << e.what() << "\n";
    return exit_code::bad_input;
  } catch (const std::exception& e) {
    std::cerr << "arcverify: internal failure: " << e.what() << "\n";
    return exit_code::internal_failure;
  }
}

}  // namespace arcverify::cli
