#include "cli.hpp"

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>
#include <map>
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

namespace {

// CLI11's "Could not convert: --seed = x1" names the value but not what the option takes: its
// type, from the option in the subcommands parsed, says it. Anything else as CLI11 says it.
std::string conversion_message(const CLI::App& app, const CLI::ConversionError& e) {
  const std::string what = e.what(), head = "Could not convert: ";
  const auto equals = what.find(" = ");
  if (what.rfind(head, 0) != 0 || equals == std::string::npos) return what;
  const std::string name = what.substr(head.size(), equals - head.size());
  std::string type;
  for (const CLI::App* a = &app; a != nullptr;) {
    if (const CLI::Option* o = a->get_option_no_throw(name)) type = o->get_type_name();
    const auto parsed = a->get_subcommands();
    a = parsed.empty() ? nullptr : parsed.front();
  }
  const std::map<std::string, std::string> allowed = {
      {"INT", "an integer"}, {"UINT", "a whole number >= 0"}, {"FLOAT", "a number"}};
  const auto it = allowed.find(type);
  if (it == allowed.end()) return what;
  return name + " " + what.substr(equals + 3) + ": must be " + it->second;
}

}  // namespace

int run_cli(int argc, char** argv) {
  std::function<int()> run;
  const auto app_owner = make_app(run);
  CLI::App& app = *app_owner;
  set_invocation(argc, argv);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ConversionError& e) {
    std::cerr << "arcverify: " << conversion_message(app, e) << " (see arcverify --help)\n";
    return exit_code::bad_input;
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
