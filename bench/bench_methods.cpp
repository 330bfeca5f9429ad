// Time per call of every method on a fixed set of cases, both regimes and the switch.
// Run: build/bench/bench_methods --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "arcverify/candidates/candidate_session.hpp"
#include "arcverify/candidates/candidate_spec.hpp"
#include "arcverify/candidates/candidate_table.hpp"
#include "arcverify/compare/case_judgement.hpp"
#include "arcverify/compare/comparison.hpp"
#include "arcverify/methods/catalogue.hpp"
#include "arcverify/proof/bracket_proof.hpp"
#include "arcverify/proof/interval_proof.hpp"
#include "arcverify/results/case_id.hpp"
#include "arcverify/results/result_line_writer.hpp"
#include "arcverify/solver/certified.hpp"
#include "arcverify/solver/certified_max.hpp"
#include "arcverify/solver/closed_form.hpp"
#include "arcverify/solver/general_max.hpp"
#include "arcverify/solver/physical_limit.hpp"
#include "arcverify/sweep/grid.hpp"
#include "arcverify/sweep/sweep.hpp"
#include "general_formulation.hpp"  // internal: verify/methods/src
#include "general_slsqp.hpp"

namespace {

using arcverify::Problem;

// The paper's example, both regimes at larger n, and near the switch.
const std::vector<Problem>& cases() {
  static const std::vector<Problem> list = [] {
    std::vector<Problem> out{{3, 5, 1, 1},    {4, 5, 1, 1},  {5, 5, 1, 1},    {8, 2, 0.01, 1},
                             {8, 10, 1e4, 1}, {20, 3, 1, 2}, {30, 20, 1e5, 1}};
    const int n = 6;
    out.push_back({n, std::sqrt(arcverify::switch_kappa(n)) * (1 + 1e-9), 1, 1});
    return out;
  }();
  return list;
}

// ARCVERIFY_BENCH_OPTIONS="ipopt.nodes=8,ipopt.tol=1e-10" times other option sets.
arcverify::OptionOverrides overrides_from_environment(const arcverify::MethodSpec& spec) {
  arcverify::OptionOverrides overrides;
  if (const char* env = std::getenv("ARCVERIFY_BENCH_OPTIONS")) {
    std::string list = env;
    for (std::size_t start = 0; start < list.size();) {
      const std::size_t end = std::min(list.find(',', start), list.size());
      const std::string item = list.substr(start, end - start);
      if (item.rfind(spec.name + ".", 0) == 0) arcverify::add_override(overrides, item);
      start = end + 1;
    }
  }
  return overrides;
}

void BM_method(benchmark::State& state, const char* name) {
  const auto* spec = arcverify::find_method(name);
  if (!spec) {
    state.SkipWithError("unknown method");
    return;
  }
  const auto& list = cases();
  const auto options = arcverify::merged_options(*spec, overrides_from_environment(*spec));
  std::size_t i = 0;
  for (auto _ : state) {
    auto r = spec->run(list[i++ % list.size()], options);
    benchmark::DoNotOptimize(r);
  }
  state.SetLabel("per case, mean over " + std::to_string(list.size()) + " cases");
}

void BM_certified_max(benchmark::State& state) {
  const auto& list = cases();
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& p = list[i++ % list.size()];
    const auto k = arcverify::closed_form_bounds(p.n, arcverify::kappa(p));
    auto m = arcverify::certified_max_accel_ratio(
        p.n, arcverify::kappa(p),
        arcverify::at_rest_at_end(p.n, std::min(k.velocity_peak, k.end_deceleration)));
    benchmark::DoNotOptimize(m);
  }
}

// The closed form's formula alone (eqs. 8a, 8b), without the certified check of its result
// that the closed_form method adds.
void BM_closed_form_formula(benchmark::State& state) {
  const auto& list = cases();
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& p = list[i++ % list.size()];
    const auto k = arcverify::closed_form_bounds(p.n, arcverify::kappa(p));
    const double lambda2 = std::min(k.velocity_peak, k.end_deceleration) / std::pow(p.tf, p.n - 1);
    const double lambda1 = -(p.n - 1.0) / (p.n * p.tf) * lambda2;
    benchmark::DoNotOptimize(lambda1);
    benchmark::DoNotOptimize(lambda2);
  }
}

// The ball-arithmetic proof of the certified interval alone (the certified method runs it after
// the reference; option certified.prove=0 leaves it out).
void BM_prove_interval(benchmark::State& state) {
  const auto& list = cases();
  std::vector<arcverify::CertifiedOptimum> refs;
  for (const auto& p : list) refs.push_back(arcverify::certified(p));
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % list.size();
    const auto& r = refs[k];
    auto proof =
        arcverify::prove_interval(list[k], r.lambda2_interval.first, r.lambda2_interval.second,
                                  r.derived.max_accel_at / list[k].tf);
    benchmark::DoNotOptimize(proof);
  }
}

// The general family's bracket proof alone (docs/design.md §2.9): the lower end's polynomial and
// the dual witness of SLSQP's exchange (degree n, the default), prepared outside the timing, over
// the default grid's n and both regimes.
struct BracketInputs {
  Problem problem;
  int degree;
  Eigen::VectorXd coefficients;
  arcverify::DualWitness witness;
};

BracketInputs bracket_inputs(const Problem& p) {
  using namespace arcverify::detail;
  const double kappa = arcverify::kappa(p);
  GeneralFormulation f(p.n, kappa, 4 * (p.n - 2) + 9);
  const GeneralSlsqpOptions options;
  Eigen::VectorXd y = f.start();
  arcverify::GeneralMax worst;
  for (int round = 0; round < 60; ++round) {
    y = general_slsqp_solve(options, f, y).y;
    worst = arcverify::certified_general_max(f.basis(), f.coefficients(y), kappa, 1e-9);
    if (worst.upper_ratio <= 1 + 1e-8 || f.has_node(worst.tau)) break;
    f.add_node(worst.tau);
    if (!f.has_node(1 - worst.tau)) f.add_node(1 - worst.tau);
  }
  const Eigen::VectorXd scaled = arcverify::feasibility_scale(worst) * y;
  return {p, p.n, f.coefficients(scaled), f.dual_witness(y, f.estimate_multipliers(y))};
}

const std::vector<BracketInputs>& bracket_cases() {
  static const std::vector<BracketInputs> list = [] {
    std::vector<BracketInputs> out;
    for (int n : {3, 5, 7, 10, 12}) {
      for (double kappa : {0.01, 25.0, 1e4}) out.push_back(bracket_inputs({n, 1, kappa, 1}));
    }
    return out;
  }();
  return list;
}

// Arg 0: both ends; 1: the lower end alone; 2: the upper end alone.
void BM_prove_bracket(benchmark::State& state) {
  const auto& list = bracket_cases();
  std::size_t i = 0;
  for (auto _ : state) {
    const BracketInputs& b = list[i++ % list.size()];
    if (state.range(0) != 2) {
      const auto low = arcverify::prove_general_feasible(b.problem, b.degree, b.coefficients);
      if (!low.feasible) state.SkipWithError(low.failure.c_str());
      benchmark::DoNotOptimize(low);
    }
    if (state.range(0) != 1) {
      const auto up = arcverify::prove_dual_bound(b.problem, b.degree, b.witness);
      if (!up.proved) state.SkipWithError(up.failure.c_str());
      benchmark::DoNotOptimize(up);
    }
  }
}

}  // namespace

// The best-possible methods (docs/design.md §2.9, §2.10; targets in docs/performance.md): the
// physical limit's closed form over both branches; the general polynomial at the paper's example by
// degree; the transcription with N intervals at the example and deep in the cruise regime.
void BM_physical_limit_formula(benchmark::State& state) {
  const double kappas[] = {0.01, 0.5, 4.0, 6.875, 25.0, 1e4};
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(arcverify::physical_limit_normalized(kappas[i++ % 6]));
  }
}

void BM_bound_method(benchmark::State& state, const char* name, const char* option) {
  const auto* spec = arcverify::find_method(name);
  arcverify::OptionOverrides overrides;
  arcverify::add_override(overrides,
                          std::string(name) + "." + option + "=" + std::to_string(state.range(0)));
  const Problem example{5, 5, 1, 1}, cruise{5, 10, 1e2, 1};  // kappa = 25, 1e4
  std::size_t i = 0;
  for (auto _ : state) {
    const auto r = arcverify::run_method(*spec, i++ % 2 ? cruise : example, overrides);
    if (r.status != arcverify::Status::ok) state.SkipWithError(r.message.c_str());
  }
}

// External candidates (docs/design.md §6): one case through the C example candidate's process:
// the request written, the response read and parsed, its coefficients judged (fill_derived, as
// for closed_form). The process is started once, outside the timing.
void BM_candidate_round_trip(benchmark::State& state) {
  arcverify::CandidateSpec spec;
  spec.name = "bench_c";
  spec.command = {ARCVERIFY_C_CANDIDATE};
  arcverify::add_candidate(spec);
  const Problem cases[] = {{5, 5, 1, 1}, {4, 1, 0.5, 1}, {12, 2, 1e3, 0.5}};
  arcverify::run_candidate(spec, cases[0]);  // start and hello
  std::size_t i = 0;
  for (auto _ : state) {
    const auto r = arcverify::run_candidate(spec, cases[i++ % 3]);
    if (r.status != arcverify::Status::ok) state.SkipWithError(r.message.c_str());
  }
}

// The sweep worker's own work per result, next to BM_method's (the same cases and options): the
// method through run_method (options merged per call, the clock, the result's name and
// options) and its line's text (append_method_text, the options text made once per method, as
// the worker does). Their sum over BM_method's is what a worker adds before a write.
void BM_run_method(benchmark::State& state, const char* name) {
  const auto* spec = arcverify::find_method(name);
  const auto overrides = overrides_from_environment(*spec);
  const auto& list = cases();
  std::size_t i = 0;
  for (auto _ : state) {
    auto r = arcverify::run_method(*spec, list[i++ % list.size()], overrides);
    benchmark::DoNotOptimize(r);
  }
}

void BM_method_text(benchmark::State& state, const char* name) {
  const auto* spec = arcverify::find_method(name);
  const auto overrides = overrides_from_environment(*spec);
  std::vector<arcverify::MethodResult> results;
  for (const auto& p : cases()) results.push_back(arcverify::run_method(*spec, p, overrides));
  arcverify::OptionsText options_text;
  std::string line;
  std::size_t i = 0;
  for (auto _ : state) {
    line.clear();
    // A line alone: its numbers found only where they repeat within it (BM_sweep_overhead sees
    // the ones a sweep's neighbouring lines share). The slots' emptying is timed with it.
    arcverify::NumberText numbers;
    arcverify::append_method_text(line, results[i++ % results.size()], options_text, numbers);
    benchmark::DoNotOptimize(line.data());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * line.size()));
}

// One case's judgement, as `solve --check` and each evaluation of the hunt make it
// (docs/design.md §4.10): certified (prove = 0) and closed_form on one case of cases(), in turn,
// judged with the shipped registry. BM_judge_case is the judgement of a few cases
// (case_judgement.hpp); BM_compare_case the run's comparison on the same rows, with its spill
// file and order statistics (docs/performance.md, the hunt against the sweep).
std::vector<std::vector<arcverify::ResultRow>> judged_rows() {
  arcverify::OptionOverrides overrides;
  arcverify::add_override(overrides, "certified.prove=0");
  std::vector<std::vector<arcverify::ResultRow>> out;
  for (const auto& p : cases()) {
    auto& rows = out.emplace_back();
    for (const char* m : {"certified", "closed_form"}) {
      rows.push_back({arcverify::case_id(p), p,
                      arcverify::run_method(*arcverify::find_method(m), p, overrides)});
    }
  }
  return out;
}

template <typename Judge>
void judge_each_case(benchmark::State& state, Judge judge) {
  const auto rows = judged_rows();
  const auto registry = arcverify::load_registry(ARCVERIFY_REGISTRY);
  std::size_t i = 0;
  for (auto _ : state) {
    auto flags = judge(rows[i++ % rows.size()], registry);
    benchmark::DoNotOptimize(flags);
  }
  state.SetLabel("per case, mean over " + std::to_string(rows.size()) + " cases");
}

void BM_judge_case(benchmark::State& state) {
  judge_each_case(state, [](const auto& rows, const auto& registry) {
    return arcverify::judge_rows(rows, {}, registry).flags.size();
  });
}

void BM_compare_case(benchmark::State& state) {
  judge_each_case(state, [](const auto& rows, const auto& registry) {
    return arcverify::compare(rows, {}, registry).flags.size();
  });
}

BENCHMARK(BM_judge_case);
BENCHMARK(BM_compare_case)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_closed_form_formula);
BENCHMARK(BM_physical_limit_formula);
BENCHMARK(BM_candidate_round_trip);
BENCHMARK_CAPTURE(BM_bound_method, general_poly, "general_poly", "degree")
    ->Arg(5)
    ->Arg(7)
    ->Arg(10)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_bound_method, general_poly_slsqp, "general_poly_slsqp", "degree")
    ->Arg(5)
    ->Arg(7)
    ->Arg(10)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_bound_method, limit_transcription, "limit_transcription", "intervals")
    ->Arg(200)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_prove_interval);
BENCHMARK(BM_prove_bracket)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_certified_max);
BENCHMARK_CAPTURE(BM_method, closed_form, "closed_form");
BENCHMARK_CAPTURE(BM_method, paper_printed, "paper_printed");
BENCHMARK_CAPTURE(BM_method, certified, "certified");
BENCHMARK_CAPTURE(BM_method, ipopt, "ipopt");
BENCHMARK_CAPTURE(BM_method, nlopt_slsqp, "nlopt_slsqp");
BENCHMARK_CAPTURE(BM_method, nlopt_cobyla, "nlopt_cobyla");
BENCHMARK_CAPTURE(BM_method, nlopt_mma, "nlopt_mma");
BENCHMARK_CAPTURE(BM_method, nlopt_auglag, "nlopt_auglag");
BENCHMARK_CAPTURE(BM_method, nlopt_isres, "nlopt_isres");
BENCHMARK_CAPTURE(BM_run_method, closed_form, "closed_form");
BENCHMARK_CAPTURE(BM_run_method, certified, "certified");
BENCHMARK_CAPTURE(BM_method_text, closed_form, "closed_form");
BENCHMARK_CAPTURE(BM_method_text, certified, "certified");

// A sweep's own cases (scripts/bench.sh holds a sweep against these): with
// ARCVERIFY_BENCH_GRID=FILE, BM_grid_method/NAME for each method of that grid, with its options,
// an iteration a pass over all its cases in the grid's order, as a sweep's worker meets them.
// (In the grid's order, not shuffled: the sweep's neighbouring cases share the branches and the
// cache lines, and a shuffled order would time cases as no sweep meets them.)
void BM_grid_method(benchmark::State& state, const arcverify::Grid& grid, std::size_t method) {
  const auto* spec = arcverify::find_method(grid.methods[method]);
  const auto options = arcverify::merged_options(*spec, grid.options);
  for (auto _ : state) {
    for (const auto& c : grid.cases) {
      auto r = spec->run(c.problem, options);
      benchmark::DoNotOptimize(r);
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(grid.cases.size()));
  state.SetLabel("a pass over the " + std::to_string(grid.cases.size()) + " cases of " +
                 grid.source);
}

// What each method gave on a sample of the grid's cases (every k-th, at most 4,096), and a
// replay of them: its i-th call returns the result of the sample's (i mod size)-th case. A worker
// calls each method on the cases in order, so the lines it writes have the real ones' lengths
// and digits, and the numbers a case's methods share, without their time.
std::function<arcverify::MethodResult(const Problem&, const arcverify::Options&)> replay_of(
    const arcverify::MethodSpec& spec, const arcverify::Grid& grid) {
  const auto options = arcverify::merged_options(spec, grid.options);
  const std::size_t step = std::max<std::size_t>(grid.cases.size() / 4096, 1);
  auto results = std::make_shared<std::vector<arcverify::MethodResult>>();
  for (std::size_t i = 0; i < grid.cases.size(); i += step) {
    results->push_back(spec.run(grid.cases[i].problem, options));
  }
  auto calls = std::make_shared<std::size_t>(0);
  return [results, calls](const Problem&, const arcverify::Options&) {
    return (*results)[(*calls)++ % results->size()];
  };
}

// The sweep's own cost per result, apart from its methods (docs/performance.md, bench.sh): with
// ARCVERIFY_BENCH_GRID=FILE, that grid swept by one worker with each method replaced by its
// replay_of. What is left is the worker's run_method, text and writes and the parent's reads and
// results file: the time a real sweep adds to its methods' own, per result, without their noise.
// Its results.jsonl goes to a scratch directory.
void BM_sweep_overhead(benchmark::State& state, const arcverify::Grid& grid) {
  arcverify::Grid replay = grid;
  std::vector<std::string> names;
  for (const auto& method : grid.methods) {
    const auto* spec = arcverify::find_method(method);
    const std::string name = "replay_" + method;
    if (!arcverify::find_method(name)) {
      arcverify::add_method({name, "bench only: replays " + method, arcverify::MethodRole::printed,
                             std::nullopt, spec->options, replay_of(*spec, grid), std::nullopt});
    }
    if (grid.options.count(method)) replay.options[name] = grid.options.at(method);
    names.push_back(name);
  }
  arcverify::set_methods(replay, names);
  const auto dir = std::filesystem::temp_directory_path() /
                   ("arcverify-bench-sweep-" + std::to_string(::getpid()));
  arcverify::SweepOptions options;
  options.out_dir = dir.string();
  options.progress = false;
  long long results = 0;
  for (auto _ : state) {
    std::filesystem::remove_all(dir);
    results += arcverify::run_sweep(replay, options).written;
  }
  std::filesystem::remove_all(dir);
  state.counters["per_result"] = benchmark::Counter(
      static_cast<double>(results), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.SetLabel(std::to_string(results / state.iterations()) + " results of " + grid.source +
                 ", replayed, one worker");
}

int main(int argc, char** argv) {
  std::optional<arcverify::Grid> grid;
  if (const char* path = std::getenv("ARCVERIFY_BENCH_GRID")) {
    grid = arcverify::load_grid_file(path);
    for (std::size_t m = 0; m < grid->methods.size(); ++m) {
      benchmark::RegisterBenchmark(("BM_grid_method/" + grid->methods[m]).c_str(), BM_grid_method,
                                   std::cref(*grid), m)
          ->Unit(benchmark::kMillisecond);
    }
    benchmark::RegisterBenchmark("BM_sweep_overhead", BM_sweep_overhead, std::cref(*grid))
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
