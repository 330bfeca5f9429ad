#include "evaluator.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "arcverify/methods/catalogue.hpp"
#include "arcverify/sweep/pool_rows.hpp"

namespace arcverify::detail {
namespace {

Json case_json(const HuntCase& c) {
  const Problem p = c.problem();
  return {{"n", c.n}, {"tf", c.tf}, {"phi", p.phi}, {"c", c.c}, {"kappa", c.kappa}};
}

std::vector<std::string> verdict_methods(const Evaluation& e) {
  std::vector<std::string> names;
  for (const auto& v : e.verdicts) names.push_back(v.method);
  return names;
}

}  // namespace

Json hunt_header(const Grid& grid, const HuntOptions& options) {
  return {{"hunt", 1},
          {"seed", options.seed},
          {"evaluations", options.evaluations},
          {"methods", options.methods},
          {"grid_hash", grid.hash}};
}

Json evaluation_json(const Evaluation& e) {
  Json verdicts = Json::array();
  for (const auto& v : e.verdicts) {
    verdicts.push_back(
        {{"method", v.method}, {"badness", v.badness}, {"kind", v.kind}, {"known", v.known}});
  }
  return {
      {"i", e.index}, {"phase", e.phase}, {"case", case_json(e.hunt_case)}, {"verdicts", verdicts}};
}

Evaluation evaluation_from_json(const Json& j) {
  Evaluation e;
  e.index = j.at("i").get<long long>();
  e.phase = j.at("phase").get<std::string>();
  const Json& c = j.at("case");
  e.hunt_case = {c.at("n").get<int>(), c.at("kappa").get<double>(), c.at("tf").get<double>(),
                 c.at("c").get<double>()};
  for (const auto& v : j.at("verdicts")) {
    e.verdicts.push_back({v.at("method").get<std::string>(), v.at("badness").get<double>(),
                          v.at("kind").get<std::string>(), v.at("known").get<bool>()});
  }
  return e;
}

Evaluator::Evaluator(const Grid& grid, const HuntOptions& options, std::vector<Evaluation> recorded,
                     int out_fd)
    : grid_(grid), options_(options), recorded_(std::move(recorded)), out_fd_(out_fd) {}

bool Evaluator::exhausted() const {
  if (counted_ >= options_.evaluations) return true;
  if (options_.budget_s <= 0.0) return false;
  const std::chrono::duration<double> spent = std::chrono::steady_clock::now() - start_;
  return spent.count() >= options_.budget_s;
}

long long Evaluator::remaining() const {
  return std::max(0LL, options_.evaluations - counted_);
}

// Each case's results, the reference's first: in process (one session per candidate, kept
// open for the whole hunt) for one case, one job or Solving::in_process, else in the sweep's worker
// pool, started once and kept open (pool_rows.hpp).
std::vector<std::vector<MethodResult>> Evaluator::solve(const std::vector<HuntCase>& cases,
                                                        const std::vector<std::string>& methods,
                                                        Solving solving) {
  std::vector<std::string> all{reference_method()};
  all.insert(all.end(), methods.begin(), methods.end());
  std::vector<std::vector<MethodResult>> results(cases.size());
  if (options_.jobs <= 1 || cases.size() <= 1 || solving == Solving::in_process) {
    for (std::size_t i = 0; i < cases.size(); ++i) {
      for (const auto& m : all) {
        results[i].push_back(run_method(*find_method(m), cases[i].problem(), grid_.options));
      }
    }
    return results;
  }
  if (!pool_) {
    Grid settings = grid_;
    settings.cases.clear();
    // Every method the hunt judges, so that one pool serves every batch, whichever it asks for.
    settings.methods = {reference_method()};
    settings.methods.insert(settings.methods.end(), options_.methods.begin(),
                            options_.methods.end());
    pool_ = std::make_unique<RowPool>(settings, options_.jobs);
  }
  std::vector<GridCase> batch;
  for (const auto& c : cases) batch.push_back({c.problem()});
  auto rows = pool_->run(batch, all);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    results[i / all.size()].push_back(std::move(rows[i].result));
  }
  return results;
}

// The lines of one chunk in one write: a killed hunt loses the chunk in flight, as it would
// lose its evaluations, and a chunk costs one system call, not one an evaluation.
void Evaluator::append(const std::string& lines) {
  std::size_t done = 0;
  while (done < lines.size()) {
    const ssize_t w = ::write(out_fd_, lines.data() + done, lines.size() - done);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) throw std::runtime_error(std::string("evaluations.jsonl: ") + std::strerror(errno));
    done += static_cast<std::size_t>(w);
  }
}

// In chunks of a few cases per worker (one judgement each), so that --budget-s ends the phase
// within about one evaluation of each worker; without a time budget, 32 cases a chunk. Without
// one the chunks ahead are known (their sizes follow from the counts alone), so that the pool
// solves up to pool_chunks_ahead of them in one run (fewer round trips to the workers, each a
// wake-up of every process); each chunk is judged alone all the same.
std::vector<std::size_t> Evaluator::chunk_sizes(std::size_t next, std::size_t total,
                                                bool counted) const {
  constexpr std::size_t pool_chunks_ahead = 8;
  const std::size_t per_job = options_.budget_s > 0.0 ? 1 : 32;
  const std::size_t chunk = per_job * static_cast<std::size_t>(std::max(options_.jobs, 1));
  const std::size_t ahead = options_.budget_s > 0.0 || options_.jobs <= 1 ? 1 : pool_chunks_ahead;
  auto left = static_cast<std::size_t>(remaining());
  std::vector<std::size_t> sizes;
  while (sizes.size() < ahead && next < total) {
    std::size_t take = std::min(chunk, total - next);
    if (counted) take = std::min(take, left);
    if (take == 0) break;
    sizes.push_back(take);
    next += take;
    left -= std::min(left, take);
  }
  return sizes;
}

// One chunk judged, recorded and written.
void Evaluator::judge_chunk(const HuntCase* cases, std::vector<MethodResult>* results,
                            std::size_t count, const std::string& phase, bool counted,
                            std::vector<Evaluation>& out) {
  std::vector<JudgedCase> judged;
  for (std::size_t i = 0; i < count; ++i) {
    judged.push_back({cases[i].problem(), std::move(results[i])});
  }
  auto verdicts = judge_cases(judged, grid_.tolerances, options_.registry);
  std::string lines;
  for (std::size_t i = 0; i < count; ++i) {
    Evaluation e{static_cast<long long>(all_.size()), phase, cases[i], std::move(verdicts[i])};
    lines += evaluation_json(e).dump() + "\n";
    out.push_back(e);
    all_.push_back(std::move(e));
    counted_ += counted ? 1 : 0;
  }
  append(lines);
}

void Evaluator::evaluate(const std::vector<HuntCase>& cases, std::size_t next,
                         const std::vector<std::string>& methods, const std::string& phase,
                         bool counted, Solving solving, std::vector<Evaluation>& out) {
  while (next < cases.size()) {
    if (counted && exhausted()) {
      budget_cut_ = counted_ < options_.evaluations;
      return;
    }
    const auto sizes = chunk_sizes(next, cases.size(), counted);
    if (sizes.empty()) return;
    std::size_t end = next;
    for (const std::size_t n : sizes) end += n;
    const std::vector<HuntCase> batch(cases.begin() + static_cast<std::ptrdiff_t>(next),
                                      cases.begin() + static_cast<std::ptrdiff_t>(end));
    auto results = solve(batch, methods, solving);
    std::size_t at = 0;
    for (const std::size_t n : sizes) {
      judge_chunk(batch.data() + at, results.data() + at, n, phase, counted, out);
      at += n;
    }
    next = end;
  }
}

std::vector<Evaluation> Evaluator::run(const std::vector<HuntCase>& asked,
                                       const std::vector<std::string>& methods,
                                       const std::string& phase, bool counted, Solving solving) {
  // A point of the box whose coefficients leave the double-precision domain (validate) is no
  // case: passed over, neither judged nor counted.
  std::vector<HuntCase> cases;
  for (const auto& c : asked) {
    try {
      validate(c.problem());
      cases.push_back(c);
    } catch (const InvalidInput&) {
    }
  }
  std::vector<Evaluation> out;
  std::size_t next = 0;
  for (; next < cases.size() && replayed_ < recorded_.size(); ++next) {
    if (counted && counted_ >= options_.evaluations) return out;
    const Evaluation& r = recorded_[replayed_];
    if (r.hunt_case.id() != cases[next].id() || verdict_methods(r) != methods || r.phase != phase) {
      throw InvalidInput("--resume: evaluation " + std::to_string(r.index) +
                         " of evaluations.jsonl is " + r.phase + " " + r.hunt_case.id() +
                         ", but this hunt asks for " + phase + " " + cases[next].id() +
                         ": another hunt (seed, grid, methods); resume it with its own");
    }
    out.push_back(r);
    all_.push_back(r);
    ++replayed_;
    counted_ += counted ? 1 : 0;
  }
  evaluate(cases, next, methods, phase, counted, solving, out);
  return out;
}

}  // namespace arcverify::detail
