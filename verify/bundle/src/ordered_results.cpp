#include "ordered_results.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "arcverify/results/jsonl.hpp"
#include "arcverify/results/result_line.hpp"

namespace arcverify::bundle::detail {

// A sorted run on disk, one line "POSITION TEXT" a result, read a line at a time.
struct SortedRun {
  std::ifstream in;
  OrderedLine head;
  bool has = false;

  explicit SortedRun(const std::string& path) : in(path, std::ios::binary) {
    if (!in) throw std::runtime_error("reproduce: cannot read its sorted run " + path);
    advance();
  }
  void advance() {
    std::string line;
    has = static_cast<bool>(std::getline(in, line));
    if (!has) return;
    const std::size_t space = line.find(' ');
    head.position = std::stoull(line.substr(0, space));
    head.text.assign(line, space + 1);
  }
};

namespace {

using Runs = std::vector<std::unique_ptr<SortedRun>>;

// The smallest head among the runs, taken; false when every run is done.
bool pop_smallest(Runs& runs, OrderedLine& line) {
  SortedRun* best = nullptr;
  for (auto& r : runs) {
    if (r->has && (best == nullptr || r->head.position < best->head.position)) best = r.get();
  }
  if (best == nullptr) return false;
  line = std::move(best->head);
  best->advance();
  return true;
}

void write_line(std::ofstream& out, const OrderedLine& line) {
  out << line.position << ' ' << line.text << '\n';
}

}  // namespace

OrderedResults::OrderedResults(const std::string& path, const PairPositions& positions,
                               const std::string& temp_dir, std::size_t run_bytes)
    : path_(path), temp_dir_(temp_dir), positions_(positions) {
  cut_runs(run_bytes);
  merge_down();
  for (const auto& p : run_paths_) open_.push_back(std::make_unique<SortedRun>(p));
}

OrderedResults::~OrderedResults() {
  open_.clear();
  for (const auto& p : run_paths_) std::remove(p.c_str());
}

// Each run is written as soon as it is full; a write that fails is reported after the scan (an
// exception inside it would be taken for a defect of the line).
void OrderedResults::cut_runs(std::size_t run_bytes) {
  std::vector<OrderedLine> lines;
  std::size_t bytes = 0;
  std::string failed;
  const auto flush = [&] {
    if (failed.empty()) failed = write_run(lines);
    lines.clear();
    bytes = 0;
  };
  scan_jsonl(path_, [&](const std::string& text, const Json& j, long long) {
    const ResultKey key = key_of_line(j);
    const std::uint64_t at = positions_.position(key.case_id, key.method);
    if (at == not_here) return;
    lines.push_back({at, text});
    bytes += text.size();
    if (bytes >= run_bytes) flush();
  });
  if (!lines.empty()) flush();
  if (!failed.empty()) throw std::runtime_error(failed);
}

// Sorts the lines and writes them as the next run: empty, or why the write failed.
std::string OrderedResults::write_run(std::vector<OrderedLine>& lines) {
  std::sort(lines.begin(), lines.end(),
            [](const OrderedLine& a, const OrderedLine& b) { return a.position < b.position; });
  const std::string p = fmt::format("{}/run-{}", temp_dir_, runs_made_++);
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  for (const auto& line : lines) write_line(out, line);
  out.close();
  run_paths_.push_back(p);
  return out ? "" : "reproduce: cannot write " + p + " (is the disk of --out full?)";
}

// Merges groups of runs into longer ones until at most limits::reproduce_merge_fan_in are left.
void OrderedResults::merge_down() {
  while (run_paths_.size() > limits::reproduce_merge_fan_in) {
    std::vector<std::string> merged;
    for (std::size_t g = 0; g < run_paths_.size(); g += limits::reproduce_merge_fan_in) {
      const std::size_t end = std::min(run_paths_.size(), g + limits::reproduce_merge_fan_in);
      Runs group;
      for (std::size_t i = g; i < end; ++i)
        group.push_back(std::make_unique<SortedRun>(run_paths_[i]));
      const std::string p = fmt::format("{}/run-{}", temp_dir_, runs_made_++);
      std::ofstream out(p, std::ios::binary | std::ios::trunc);
      for (OrderedLine line; pop_smallest(group, line);) write_line(out, line);
      out.close();
      if (!out) throw std::runtime_error("reproduce: cannot write " + p);
      group.clear();
      for (std::size_t i = g; i < end; ++i) std::remove(run_paths_[i].c_str());
      merged.push_back(p);
    }
    run_paths_ = std::move(merged);
  }
}

bool OrderedResults::next(OrderedLine& line) {
  if (!pop_smallest(open_, line)) return false;
  if (line.position == last_) {
    throw InvalidInput(fmt::format("{}: a second result for {}", path_, positions_.name(last_)));
  }
  last_ = line.position;
  return true;
}

}  // namespace arcverify::bundle::detail
