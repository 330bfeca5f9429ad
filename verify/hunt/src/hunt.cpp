#include "arcverify/hunt/hunt.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <set>
#include <stdexcept>

#include "arcverify/candidates/candidate_session.hpp"
#include "arcverify/methods/local_search.hpp"
#include "arcverify/results/jsonl.hpp"
#include "evaluator.hpp"
#include "phases.hpp"
#include "shrink.hpp"

namespace arcverify {
namespace {

using detail::Evaluator;
using detail::HuntRandom;
using detail::Solving;

// The phases' shares of --evaluations: the corners at most a quarter, the sample a third, the
// refinement the rest (it climbs from what the first two found).
constexpr double corner_share = 0.25, fill_share = 1.0 / 3.0;

double badness_of(const Evaluation& e, const std::string& method) {
  for (const auto& v : e.verdicts) {
    if (v.method == method) return v.badness;
  }
  return -INFINITY;
}

// The continuous axes that are not flat: 0 kappa, 1 t_f, 2 c.
std::vector<int> open_axes(const HuntBox& b) {
  std::vector<int> axes;
  if (b.kappa_hi > b.kappa_lo) axes.push_back(0);
  if (b.tf_hi > b.tf_lo) axes.push_back(1);
  if (b.c_hi > b.c_lo) axes.push_back(2);
  return axes;
}

struct Refiner {
  const HuntBox& box;
  Evaluator& evaluator;
  long long per_search;  // evaluations of one local search, at most

  // One evaluation of `method` at `c`; -inf once the budget is spent.
  double judge(const std::string& method, const HuntCase& c, bool& stop) {
    const auto e = evaluator.run({c}, {method}, "refine");
    if (e.empty()) {  // the budget is spent, or the point is outside the domain
      stop = evaluator.exhausted();
      return hunt_badness::floor_badness;
    }
    return e.front().verdicts.front().badness;
  }

  // NLopt's local search over the open continuous axes at fixed n, from `start`.
  HuntCase local(const std::string& method, const HuntCase& start, double& best) {
    const std::vector<int> axes = open_axes(box);
    if (axes.empty()) return start;
    double u[3];
    detail_unit(start, u);
    std::vector<double> x0;
    for (int a : axes) x0.push_back(u[a]);
    HuntCase best_case = start;
    const LocalObjective objective = [&](const std::vector<double>& x, bool& stop) {
      double v[3] = {u[0], u[1], u[2]};
      for (std::size_t i = 0; i < axes.size(); ++i) v[axes[i]] = x[i];
      const HuntCase c = case_at(box, start.n, v[0], v[1], v[2]);
      const double b = judge(method, c, stop);
      if (b > best) {
        best = b;
        best_case = c;
      }
      return b;
    };
    LocalSearchOptions options;
    options.max_evaluations = static_cast<int>(std::min(per_search, evaluator.remaining()));
    options.initial_step = 0.05;
    maximize_locally(objective, x0, std::vector<double>(axes.size(), 0.0),
                     std::vector<double>(axes.size(), 1.0), options);
    return best_case;
  }

  void detail_unit(const HuntCase& c, double u[3]) const { unit_of(box, c, u[0], u[1], u[2]); }

  // The neighbours over n (n - 2 .. n + 2) at the same continuous point; the best, if better.
  bool step_n(const std::string& method, HuntCase& at, double& best) {
    std::vector<HuntCase> near;
    for (int d : {-1, 1, -2, 2}) {
      if (at.n + d >= box.n_lo && at.n + d <= box.n_hi)
        near.push_back({at.n + d, at.kappa, at.tf, at.c});
    }
    bool moved = false;
    for (const auto& e : evaluator.run(near, {method}, "refine", true, Solving::in_process)) {
      if (e.verdicts.front().badness > best) {
        best = e.verdicts.front().badness;
        at = e.hunt_case;
        moved = true;
      }
    }
    return moved;
  }

  // A local search, then n's neighbours; again from a better n, up to three moves.
  void climb(const std::string& method, HuntCase start, double best) {
    for (int moves = 0; moves < 4 && !evaluator.exhausted(); ++moves) {
      start = local(method, start, best);
      if (evaluator.exhausted() || !step_n(method, start, best)) return;
    }
  }
};

// The refinement: each method in turn climbs from its best point not yet climbed from (or a
// random one when none is left), until the evaluations or the time run out.
void refine(const HuntBox& box, const HuntOptions& o, Evaluator& evaluator, HuntRandom& random) {
  const long long per_search = std::max<long long>(
      16, evaluator.remaining() / (4 * std::max<std::size_t>(o.methods.size(), 1)));
  Refiner refiner{box, evaluator, per_search};
  std::map<std::string, std::set<std::string>> climbed;  // per method: the case ids started from
  // A round that judges nothing (every start outside the domain) a hundred times ends it.
  for (int idle = 0; !evaluator.exhausted() && idle < 100;) {
    const long long before = evaluator.counted();
    for (const auto& m : o.methods) {
      if (evaluator.exhausted()) return;
      const Evaluation* start = nullptr;
      for (const auto& e : evaluator.all()) {
        const double b = badness_of(e, m);
        // A refinement's points lie on a climb already made: a restart starts elsewhere.
        if (b == -INFINITY || e.phase == "refine" || climbed[m].count(e.hunt_case.id())) continue;
        if (!start || b > badness_of(*start, m)) start = &e;
      }
      const HuntCase from = start ? start->hunt_case : random_case(box, random);
      const double b = start ? badness_of(*start, m) : -INFINITY;
      climbed[m].insert(from.id());
      refiner.climb(m, from, b);
    }
    idle = evaluator.counted() == before ? idle + 1 : 0;
  }
}

}  // namespace

namespace {

// What evaluations.jsonl of an earlier, stopped hunt holds, cut after its last whole line; its
// header must be this hunt's (seed, evaluations, methods, grid).
std::vector<Evaluation> recorded_evaluations(const std::string& path, const Json& header) {
  std::vector<Evaluation> recorded;
  if (!std::filesystem::exists(path)) return recorded;
  std::string foreign;  // the settings of another hunt, when the file is one's
  const JsonlScan scan = scan_jsonl(path, [&](const std::string&, const Json& j, long long line) {
    if (line == 1) {
      if (j != header) foreign = j.dump();
    } else if (foreign.empty()) {
      recorded.push_back(detail::evaluation_from_json(j));
    }
  });
  if (!foreign.empty()) {
    throw InvalidInput("another hunt's evaluations (its settings " + foreign + ", this one's " +
                       header.dump() + ")");
  }
  if (scan.torn_tail) std::filesystem::resize_file(path, scan.complete_bytes);
  if (scan.lines == 0) std::filesystem::remove(path);
  return recorded;
}

int open_evaluations(const std::string& path, const Json& header) {
  const bool fresh = !std::filesystem::exists(path);
  const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0666);
  if (fd < 0) throw std::runtime_error("cannot open " + path + ": " + std::strerror(errno));
  if (fresh) {
    const std::string line = header.dump() + "\n";
    if (::write(fd, line.data(), line.size()) != static_cast<ssize_t>(line.size())) {
      ::close(fd);
      throw std::runtime_error("cannot write " + path);
    }
  }
  return fd;
}

// Per method and flag kind, the worst case; each then shrunk.
void gather_findings(const HuntBox& box, Evaluator& evaluator, MethodHunt& hunt) {
  std::map<std::string, Evaluation> worst;  // kind -> its worst evaluation
  for (const auto& e : evaluator.all()) {
    if (e.phase == "shrink") continue;
    for (const auto& v : e.verdicts) {
      if (v.method != hunt.method) continue;
      ++hunt.evaluations;
      if (v.badness > hunt.best_badness) {
        hunt.best_badness = v.badness;
        hunt.best_case = e.hunt_case;
      }
      if (v.badness > 0.0 &&
          (!worst.count(v.kind) || v.badness > badness_of(worst[v.kind], v.method))) {
        worst[v.kind] = e;
      }
    }
  }
  for (const auto& [kind, e] : worst) {
    Finding f;
    f.method = hunt.method;
    f.kind = kind;
    for (const auto& v : e.verdicts) {
      if (v.method == hunt.method) f.known = v.known;
    }
    f.original = e.hunt_case;
    f.badness = f.shrunk_badness = badness_of(e, hunt.method);
    f.shrunk = detail::shrink_case(box, evaluator, hunt.method, kind, f.original, f.shrunk_badness);
    hunt.findings.push_back(f);
  }
}

void run_phases(const HuntBox& box, const HuntOptions& o, Evaluator& evaluator) {
  HuntRandom random(o.seed);
  const auto n = static_cast<double>(o.evaluations);
  evaluator.run(detail::corner_cases(box, static_cast<std::size_t>(corner_share * n)), o.methods,
                "corner");
  const auto fill = static_cast<std::size_t>(std::max(1.0, fill_share * n));
  if (!evaluator.exhausted()) {
    evaluator.run(detail::fill_cases(box, fill, random), o.methods, "fill");
  }
  refine(box, o, evaluator, random);
}

}  // namespace

long long HuntResult::new_findings() const {
  long long count = 0;
  for (const auto& m : methods) {
    for (const auto& f : m.findings) count += f.known ? 0 : 1;
  }
  return count;
}

HuntResult run_hunt(const Grid& grid, const HuntOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  HuntResult result;
  result.box = box_of(grid);
  result.seed = o.seed;
  result.evaluations_limit = o.evaluations;
  std::filesystem::create_directories(o.out_dir);
  const std::string path = o.out_dir + "/evaluations.jsonl";
  const Json header = detail::hunt_header(grid, o);
  std::vector<Evaluation> recorded;
  if (o.resume) {
    try {
      recorded = recorded_evaluations(path, header);
    } catch (const InvalidInput& e) {
      throw InvalidInput("--resume: " + path + " holds " + e.what());
    }
  }
  const int fd = open_evaluations(path, header);
  try {
    Evaluator evaluator(grid, o, std::move(recorded), fd);
    run_phases(result.box, o, evaluator);
    result.evaluations = evaluator.counted();
    result.budget_cut = evaluator.budget_cut();
    for (const auto& m : o.methods) {
      MethodHunt hunt;
      hunt.method = m;
      gather_findings(result.box, evaluator, hunt);
      result.methods.push_back(hunt);
    }
    result.evaluated = evaluator.all();
  } catch (...) {
    ::close(fd);
    stop_candidates();
    throw;
  }
  ::close(fd);
  stop_candidates();
  result.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace arcverify
