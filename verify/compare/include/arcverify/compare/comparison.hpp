#pragma once
// The comparison (docs/design.md §4.5): every (case, method) against the reference of its case,
// each check with a named tolerance; a broken check is a flag; the registry of known findings marks
// the flags it expects.
#include <cmath>
#include <cstdint>
#include <iterator>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "arcverify/compare/checks.hpp"
#include "arcverify/compare/known_findings.hpp"
#include "arcverify/compare/rows_on_disk.hpp"
#include "arcverify/methods/method_tolerances.hpp"
#include "arcverify/results/result_line.hpp"
#include "arcverify/solver/problem.hpp"

namespace arcverify {
namespace detail {
struct Judgement;
}

struct Flag {
  std::string case_id;
  Problem problem;
  std::string method;
  CheckKind kind = CheckKind::status;  // its entry in the table of checks (checks.hpp)
  std::string detail;                  // erratum id, status text, ...
  double size = 0.0;                   // the measured value the tolerance applies to
  double tolerance = 0.0;
  std::string known_id;  // the registry entry that expects it; empty: a new flag
  std::string known_reason;
  std::string over_bound;  // a finding matched it, but past that finding's bound: new
  std::size_t row = 0;     // its row's place in Comparison::rows
  bool known() const { return !known_id.empty(); }
};

struct MethodSummary {
  long long results = 0;
  long long ok = 0;
  double worst_error = 0.0;  // s_max, relative, over ok results; NaN if none was judged
  double median_error = 0.0;
  double worst_violation = -INFINITY;  // over ok results; <= 0 is feasible
  double median_time_s = 0.0;
  double total_time_s = 0.0;
  long long new_flags = 0;
  long long known_flags = 0;
  double tolerance_s_max = 0.0;
  double tolerance_feasibility = 0.0;
  long long proved = 0;  // the reference: results whose interval is proved in ball arithmetic
  long long claims = 0;  // external candidates: results that claim an s_max
  // Of the positive wall times: minimum, 10 %, median, 90 %, maximum (empty if none) [s].
  std::vector<double> time_quantiles;
};

// Every compared row, on disk (rows_on_disk.hpp), in the order the results arrived: a range to
// iterate as often as needed, each row with its errors and flag counts.
class ComparedRows {
 public:
  class iterator {
   public:
    using iterator_category = std::input_iterator_tag;
    using value_type = ComparedRow;
    using difference_type = std::ptrdiff_t;
    using pointer = const ComparedRow*;
    using reference = const ComparedRow&;

    iterator() = default;
    const ComparedRow& operator*() const { return row_; }
    const ComparedRow* operator->() const { return &row_; }
    iterator& operator++();
    bool operator==(const iterator& other) const { return at_end() == other.at_end(); }
    bool operator!=(const iterator& other) const { return !(*this == other); }

   private:
    friend class ComparedRows;
    explicit iterator(const ComparedRows& rows);
    bool at_end() const { return !reader_; }
    const ComparedRows* rows_ = nullptr;
    std::shared_ptr<RowsOnDisk::Reader> reader_;
    ComparedRow row_;
    std::size_t index_ = 0;
  };

  iterator begin() const { return size() == 0 ? iterator() : iterator(*this); }
  iterator end() const { return {}; }
  std::size_t size() const { return on_disk_ ? on_disk_->size() : 0; }

 private:
  friend struct detail::Judgement;
  std::shared_ptr<RowsOnDisk> on_disk_;
  std::unordered_map<std::size_t, std::pair<int, int>> flag_counts_;  // row -> (flags, new)
};

struct Comparison {
  ComparedRows rows;
  std::vector<Problem> cases;  // each case's problem, once, in the order the cases arrived
  std::vector<Flag> flags;
  std::map<std::string, MethodSummary> methods;
  std::vector<std::string> method_order;  // the catalogue's order
  std::vector<KnownFinding> registry;     // with match counts
  long long new_flags = 0;
  long long known_flags = 0;
};

// The comparison's first pass over the results: each row goes to disk, and only what judging
// the others needs stays in memory: per case its reference (compactly) and which methods it
// has, and the rows of the best-possible methods (their checks pair them per case). Move-only:
// case_ids_ points into case_index_.
class ResultIntake {
 public:
  ResultIntake();
  ResultIntake(const ResultIntake&) = delete;
  ResultIntake& operator=(const ResultIntake&) = delete;
  ResultIntake(ResultIntake&&) = default;
  ResultIntake& operator=(ResultIntake&&) = default;
  // Keeps the row; false if its (case, method) came before (a results file must not say so).
  bool add(const ResultRow& row);
  bool has(const std::string& case_id, const std::string& method) const;
  std::size_t size() const;

 private:
  friend struct detail::Judgement;
  struct Reference {
    double s_max = 0.0, lambda1 = 0.0, lambda2 = 0.0;
    ActiveBound active_bound = ActiveBound::unknown;
    bool ok = false;
    std::uint32_t method = 0;
  };
  std::uint32_t method_index(const std::string& method);

  std::shared_ptr<RowsOnDisk> on_disk_;
  std::unordered_map<std::string, std::uint32_t> case_index_;
  std::vector<const std::string*> case_ids_;  // per case: its id (case_index_'s key)
  std::vector<Problem> problems_;             // per case
  std::vector<std::uint64_t> method_bits_;    // per case: which of the first 64 methods it has
  std::set<std::pair<std::uint32_t, std::uint32_t>> more_methods_;  // (case, method >= 64)
  std::vector<std::string> methods_;                                // in order of arrival
  std::vector<std::optional<Reference>> references_;                // per case
  std::vector<std::pair<std::size_t, ResultRow>> bound_rows_;       // (row, the row)
};

// The passes after it: every row against its case's reference (its errors written back into
// its record), the medians' order statistics, the consistency and bound checks, the registry,
// the summaries.
Comparison compare(ResultIntake intake, const ToleranceOverrides& overrides,
                   std::vector<KnownFinding> registry);
Comparison compare(const std::vector<ResultRow>& rows, const ToleranceOverrides& overrides,
                   std::vector<KnownFinding> registry);

}  // namespace arcverify
