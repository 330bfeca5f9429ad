#pragma once
// Internal to the hunt: judges batches of cases, in process or in the sweep's worker pool (kept
// open for the whole hunt), and
// streams each evaluation to DIR/evaluations.jsonl; on --resume it first replays what that file
// holds, checking that the strategy asks for the same cases in the same order.
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "arcverify/hunt/hunt.hpp"
#include "arcverify/results/result_fields.hpp"
#include "arcverify/sweep/pool_rows.hpp"

namespace arcverify::detail {

// Where a batch's methods run with --jobs > 1: in the worker pool (a phase's chunks), or in
// this process (the refinement's, which NLopt asks for one point after another: a round trip to
// the workers would cost more than the few cases it holds).
enum class Solving : std::uint8_t { in_pool, in_process };

class Evaluator {
 public:
  Evaluator(const Grid& grid, const HuntOptions& options, std::vector<Evaluation> recorded,
            int out_fd);
  // Judges each case with `methods` (the reference added); `counted`: part of --evaluations.
  // Stops short (fewer results) when the budget ends, unless `counted` is false.
  std::vector<Evaluation> run(const std::vector<HuntCase>& cases,
                              const std::vector<std::string>& methods, const std::string& phase,
                              bool counted = true, Solving solving = Solving::in_pool);
  bool exhausted() const;
  long long counted() const { return counted_; }
  long long remaining() const;
  bool budget_cut() const { return budget_cut_; }
  const std::vector<Evaluation>& all() const { return all_; }

 private:
  std::vector<std::vector<MethodResult>> solve(const std::vector<HuntCase>& cases,
                                               const std::vector<std::string>& methods,
                                               Solving solving);
  std::vector<std::size_t> chunk_sizes(std::size_t next, std::size_t total, bool counted) const;
  void judge_chunk(const HuntCase* cases, std::vector<MethodResult>* results, std::size_t count,
                   const std::string& phase, bool counted, std::vector<Evaluation>& out);
  void evaluate(const std::vector<HuntCase>& cases, std::size_t next,
                const std::vector<std::string>& methods, const std::string& phase, bool counted,
                Solving solving, std::vector<Evaluation>& out);
  void append(const std::string& lines);

  const Grid& grid_;
  const HuntOptions& options_;
  std::vector<Evaluation> recorded_;
  std::size_t replayed_ = 0;
  int out_fd_;
  long long counted_ = 0;
  bool budget_cut_ = false;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::vector<Evaluation> all_;
  std::unique_ptr<RowPool> pool_;  // with --jobs > 1: started by the first batch, kept open
};

// evaluations.jsonl: the first line the hunt's settings, then one evaluation a line.
Json hunt_header(const Grid& grid, const HuntOptions& options);
Json evaluation_json(const Evaluation& e);
Evaluation evaluation_from_json(const Json& j);

}  // namespace arcverify::detail
