// `solve --check` (docs/design.md §4.6): the one case judged by the report's checks and registry
// (judge_rows, case_judgement.hpp: the comparison's own row checks), so that a flag's `reproduce`
// command says again what the report said.
#include <fmt/format.h>

#include <algorithm>
#include <iostream>

#include "arcverify/compare/case_judgement.hpp"
#include "arcverify/methods/catalogue.hpp"
#include "arcverify/results/case_id.hpp"
#include "commands.hpp"

namespace arcverify::cli {
namespace {

// "METHOD.s_max_rel=X" or "METHOD.feasibility=X", as a grid's [tolerances.METHOD] says it.
void add_tolerance(ToleranceOverrides& overrides, const std::string& assignment) {
  const auto dot = assignment.rfind('.', assignment.find('='));
  const auto eq = assignment.find('=');
  if (dot == std::string::npos || eq == std::string::npos || dot == 0) {
    throw InvalidInput("--tolerance: '" + assignment +
                       "': expected METHOD.s_max_rel=X or METHOD.feasibility=X");
  }
  const std::string method = assignment.substr(0, dot);
  const std::string key = assignment.substr(dot + 1, eq - dot - 1);
  const std::string text = assignment.substr(eq + 1);
  double value = 0.0;
  std::size_t used = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || text.empty() || !(value >= 0.0)) {
    throw InvalidInput("--tolerance: '" + text + "' for " + method + "." + key +
                       ": expected a number >= 0");
  }
  auto& t = overrides[method];
  if (key == "s_max_rel") {
    t.s_max_rel = value;
  } else if (key == "feasibility") {
    t.feasibility = value;
  } else {
    throw InvalidInput("--tolerance: key '" + key + "': allowed: s_max_rel, feasibility");
  }
}

std::string number_or_dash(double v) {
  return std::isfinite(v) ? fmt::format("{:.3e}", v) : "-";
}

}  // namespace

void add_check_options(CLI::App* cmd, SolveCheck& check) {
  cmd->add_flag("--check", check.on,
                "judge the results with the report's comparison (the reference is run too); "
                "exit 1 when one earns a new flag, printing each flag's kind");
  cmd->add_option("--tolerance", check.tolerances,
                  "with --check: METHOD.s_max_rel=X or METHOD.feasibility=X, as a grid's "
                  "[tolerances.METHOD] (repeatable)");
  cmd->add_option(
      "--registry", check.registry,
      "with --check: known findings (default: " + reports::default_registry_path() + ")");
}

int check_solved_case(const SolveCheck& check, const Problem& problem,
                      const std::vector<MethodResult>& results, std::ostream& out) {
  ToleranceOverrides tolerances;
  for (const auto& t : check.tolerances) add_tolerance(tolerances, t);
  const std::string registry =
      check.registry.empty() ? reports::default_registry_path() : check.registry;
  std::vector<ResultRow> rows;
  const std::string id = case_id(problem);
  for (const auto& r : results) rows.push_back({id, problem, r});
  const CaseJudgement judged = judge_rows(rows, tolerances, load_registry(registry));
  for (const auto& f : judged.flags) {
    out << fmt::format("{} {} {}: size {} tolerance {}{}{}\n", f.known() ? "known" : "FLAG",
                       f.method, check_name(f.kind), number_or_dash(f.size),
                       number_or_dash(f.tolerance), f.detail.empty() ? "" : ": " + f.detail,
                       f.known() ? " (" + f.known_id + ")" : "");
  }
  out << fmt::format("check {}: {} new flags, {} known\n", id, judged.new_flags,
                     judged.known_flags);
  return judged.new_flags == 0 ? exit_code::ok : exit_code::new_flags;
}

}  // namespace arcverify::cli
