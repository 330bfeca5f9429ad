// arcverify: cross-verification of the arc-trajectory closed form against a certified reference
// and optimizers. See README.md.
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "arcverify/solver/problem.hpp"
#include "arcverify/verify/git_revision.hpp"
#include "arcverify/verify/sweep.hpp"
#include "commands.hpp"

int main(int argc, char** argv) {
  namespace cli = arcverify::cli;
  CLI::App app{
      "arcverify: checks the closed-form optimal arc trajectory against a certified "
      "reference, Ipopt and NLopt"};
  app.set_version_flag("--version", std::string("arcverify ") + ARCVERIFY_VERSION + " (" +
                                        arcverify::git_revision() + ")");
  app.require_subcommand(1);
  std::function<int()> run;
  cli::add_solve_command(app, run);
  cli::add_sweep_command(app, run);
  cli::add_merge_command(app, run);
  cli::add_report_commands(app, run);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    std::cerr << "arcverify: " << e.what() << " (see arcverify --help)\n";
    return cli::exit_code::bad_input;
  }
  try {
    return run ? run() : cli::exit_code::bad_input;
  } catch (const arcverify::Interrupted& e) {
    std::cerr << "arcverify: " << e.what() << "\n";
    return 130;  // the shell's convention for a run stopped by SIGINT
  } catch (const arcverify::InvalidInput& e) {
    std::cerr << "arcverify: " << e.what() << "\n";
    return cli::exit_code::bad_input;
  } catch (const std::exception& e) {
    std::cerr << "arcverify: internal failure: " << e.what() << "\n";
    return cli::exit_code::internal_failure;
  }
}
