// `arcverify hunt` (docs/design.md §4.10): a seeded falsification search of a grid's box for
// each method's worst case; exit 1 when it finds a new flag, 0 when none, 2 on bad input.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>

#include "arcverify/history/history_store.hpp"
#include "arcverify/hunt/hunt.hpp"
#include "arcverify/hunt/hunt_series.hpp"
#include "arcverify/methods/catalogue.hpp"
#include "arcverify/reports/hunt_report.hpp"
#include "arcverify/reports/hunt_summary.hpp"
#include "arcverify/results/shell_command.hpp"
#include "arcverify/sweep/manifest.hpp"
#include "commands.hpp"

namespace arcverify::cli {
namespace {

struct HuntArgs {
  GridArgs grid;
  std::string out, registry, history;
  int jobs = 1;
  long long evaluations = 400;
  double budget_s = 0.0;
  std::uint64_t seed = 1;
  OutFlags out_flags;
  bool quiet = false;
};

// The hunted methods: the grid's subjects and optimizers (the reference judges them; a printed
// formula and a bound are judged otherwise, §5).
std::vector<std::string> hunted_methods(const Grid& grid) {
  std::vector<std::string> methods;
  for (const auto& m : grid.methods) {
    if (has_role(m, MethodRole::subject) || has_role(m, MethodRole::optimizer)) {
      methods.push_back(m);
    }
  }
  if (methods.empty()) {
    throw InvalidInput(
        "hunt: --methods names no subject or optimizer to hunt (allowed: "
        "closed_form, a candidate, ipopt, nlopt_*, nlopt:NAME)");
  }
  return methods;
}

void check_args(const HuntArgs& a) {
  check_jobs(a.jobs);
  if (a.evaluations < 1 || a.evaluations > hunt_limits::evaluations_max) {
    throw InvalidInput(fmt::format("--evaluations {}: allowed 1..{}", a.evaluations,
                                   hunt_limits::evaluations_max));
  }
  if (!(a.budget_s >= 0.0) || !std::isfinite(a.budget_s)) {
    throw InvalidInput(
        fmt::format("--budget-s {}: allowed a finite number >= 0 (0: none)", a.budget_s));
  }
}

// The hunt as run, its seed and budget always in it (the store's record of the night).
std::string hunt_command_line(const HuntArgs& a) {
  std::string text = "arcverify hunt" + recorded_arguments(a.grid) +
                     fmt::format(" --evaluations {} --budget-s {} --seed {} --jobs {}",
                                 a.evaluations, Json(a.budget_s).dump(), a.seed, a.jobs);
  if (!a.registry.empty()) text += " --registry " + shell_word(a.registry);
  return text + " --out " + shell_word(a.out);
}

// The run a --resume of this directory and seed recorded when it finished before: a hunt
// records once (a resumed one replays the same evaluations to the same end).
std::optional<long long> recorded_before(history::HistoryStore& store, const std::string& hash,
                                         const std::string& out, std::uint64_t seed) {
  const std::string dir = std::filesystem::absolute(out).lexically_normal().string();
  for (const auto& r : store.runs(hash)) {
    const auto doc = store.hunt(r.id);
    if (r.run_dir == dir && doc &&
        reports::hunt_document_from_json(*doc, "run " + std::to_string(r.id)).seed == seed)
      return r.id;
  }
  return std::nullopt;
}

void record_hunt(const HuntArgs& a, const HuntResult& hunt, const Grid& grid,
                 const HuntOptions& options, const Json& document, const std::string& started) {
  const reports::HuntRecord r = reports::hunt_record(hunt, grid, options, document,
                                                     {hunt_command_line(a), started, utc_now()});
  history::HistoryStore store(a.history, history::HistoryStore::Open::create);
  const auto before = a.out_flags.resume
                          ? recorded_before(store, r.summary.manifest.grid.hash, a.out, hunt.seed)
                          : std::nullopt;
  if (before) {
    std::cout << "hunt: already in " << a.history << " as run " << *before << "\n";
    return;
  }
  const auto added = store.add_hunt(r.summary, a.out, r.figures);
  std::cout << "hunt: added to " << a.history << " as run " << added.id << " (series "
            << r.summary.manifest.grid.hash << ")\n";
}

int hunt_main(const HuntArgs& a) {
  check_args(a);
  const std::string started = utc_now();
  Grid grid = grid_from(a.grid);
  HuntOptions options;
  options.methods = hunted_methods(grid);
  options.evaluations = a.evaluations;
  options.budget_s = a.budget_s;
  options.seed = a.seed;
  options.jobs = a.jobs;
  options.registry =
      load_registry(a.registry.empty() ? reports::default_registry_path() : a.registry);
  options.out_dir = a.out;
  options.resume = a.out_flags.resume;
  options.progress = !a.quiet;
  // Refused before any work: a store that cannot be opened (a directory, a foreign file).
  if (!a.history.empty())
    history::HistoryStore check(a.history, history::HistoryStore::Open::create);
  claim_out("hunt", a.out, a.out_flags);
  const HuntResult hunt = run_hunt(grid, options);
  const Json document = reports::write_hunt_report(hunt, grid, a.registry, a.out);
  if (!a.history.empty()) record_hunt(a, hunt, grid, options, document, started);
  if (!a.quiet) {
    for (const auto& m : hunt.methods) {
      std::cout << fmt::format("{}: {} evaluations, best badness {:.3g}, {} findings\n", m.method,
                               m.evaluations, m.best_badness, m.findings.size());
    }
    std::cout << fmt::format("hunt: seed {}, {} new findings; {}/hunt.json\n", hunt.seed,
                             hunt.new_findings(), a.out);
  }
  return hunt.new_findings() > 0 ? exit_code::new_flags : exit_code::ok;
}

}  // namespace

void add_hunt_command(CLI::App& app, std::function<int()>& run) {
  auto args = std::make_shared<HuntArgs>();
  CLI::App* cmd = app.add_subcommand(
      "hunt", "Search a grid's box for each method's worst case (a seeded falsification search)");
  add_grid_options(cmd, args->grid);
  cmd->add_option("--out", args->out, "output directory: hunt.json, hunt.md, evaluations.jsonl")
      ->required();
  cmd->add_option("--evaluations", args->evaluations,
                  "cases judged by the search's phases, at most (default 400)");
  cmd->add_option("--budget-s", args->budget_s,
                  "wall time of the search's phases, at most, in seconds (default 0: none)");
  cmd->add_option("--seed", args->seed,
                  "seed of the space-filling sample and the restarts (default 1)");
  cmd->add_option("--jobs,-j", args->jobs,
                  "worker processes for the search's batches (default 1: in process)");
  cmd->add_option("--registry", args->registry,
                  "known findings (default: " + reports::default_registry_path() + ")");
  cmd->add_option("--history", args->history,
                  "a history store (SQLite) to record the finished hunt in, as a run of its "
                  "series (the box, methods and budget)");
  add_out_flags(cmd, "hunt", args->out_flags);
  cmd->add_flag("--quiet,-q", args->quiet, "no summary on stdout");
  cmd->callback([args, &run] { run = [args] { return hunt_main(*args); }; });
}

}  // namespace arcverify::cli
