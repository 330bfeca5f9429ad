#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "arcverify/compare/selftest.hpp"
#include "commands.hpp"

namespace arcverify::cli {
namespace {

int print_selftest(const SelftestOutcome& r) {
  std::cout << fmt::format("selftest: clean run over {} cases: {} new flags, {} known\n", r.cases,
                           r.clean_new_flags, r.clean_known_flags);
  for (const auto& e : r.clean_flag_examples) std::cout << "  unexpected: " << e << "\n";
  for (const auto& f : r.faults) {
    std::cout << fmt::format("  {:<22} {:<8} {} ({} on {}){}\n", f.name,
                             f.caught ? "caught" : "MISSED", f.description, f.method, f.case_id,
                             f.caught ? " as " + f.caught_as : "");
  }
  std::cout << (r.passed() ? "selftest: PASS\n" : "selftest: FAIL\n");
  return r.passed() ? exit_code::ok : exit_code::new_flags;
}

}  // namespace

void add_selftest_command(CLI::App& app, std::function<int()>& run) {
  auto registry = std::make_shared<std::string>();
  CLI::App* cmd =
      app.add_subcommand("selftest",
                         "Plant known faults, run the comparison on a small grid, print which were "
                         "caught. Exit 0: all caught and the clean run clean");
  cmd->add_option("--registry", *registry, "known findings file");
  cmd->callback([registry, &run] {
    run = [registry] {
      const auto path = registry->empty() ? reports::default_registry_path() : *registry;
      return print_selftest(run_selftest(load_registry(path)));
    };
  });
}

}  // namespace arcverify::cli
