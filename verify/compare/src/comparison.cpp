#include "arcverify/compare/comparison.hpp"

#include <algorithm>
#include <stdexcept>

#include "arcverify/methods/catalogue.hpp"
#include "bound_checks.hpp"
#include "consistency.hpp"
#include "method_statistics.hpp"
#include "row_checks.hpp"

namespace arcverify {
namespace {

// Where the comparison raises each check of the table: a kind added to the table without its
// place here fails the build (-Wswitch under -Werror: no default).
enum class RaisedIn : std::uint8_t { row, consistency_groups, bound_checks };
constexpr RaisedIn raised_in(CheckKind kind) {
  switch (kind) {
    case CheckKind::status:
    case CheckKind::reference:
    case CheckKind::unproved:
    case CheckKind::s_max_error:
    case CheckKind::lambda1_error:
    case CheckKind::lambda2_error:
    case CheckKind::infeasible:
    case CheckKind::end_velocity:
    case CheckKind::active_bound:
    case CheckKind::claim:
    case CheckKind::erratum:
      return RaisedIn::row;  // check_row (row_checks.hpp)
    case CheckKind::consistency:
      return RaisedIn::consistency_groups;  // consistency.hpp
    case CheckKind::below_two_term:
    case CheckKind::above_limit:
    case CheckKind::brackets_apart:
    case CheckKind::transcription_gap:
      return RaisedIn::bound_checks;  // bound_checks.hpp
  }
  throw std::logic_error("a check kind outside the table");
}
constexpr bool every_kind_raised() {
  for (std::size_t i = 0; i < check_kind_count; ++i) {
    if (raised_in(static_cast<CheckKind>(i)) > RaisedIn::bound_checks) return false;
  }
  return true;
}
static_assert(every_kind_raised());

// The methods in the catalogue's order, whatever order the results arrived in.
std::vector<std::string> catalogue_order(std::vector<std::string> methods) {
  const auto known_order = method_names();
  auto rank = [&](const std::string& m) {
    const auto it = std::find(known_order.begin(), known_order.end(), m);
    return static_cast<std::size_t>(it - known_order.begin());
  };
  std::stable_sort(methods.begin(), methods.end(),
                   [&](const std::string& a, const std::string& b) { return rank(a) < rank(b); });
  return methods;
}

}  // namespace

namespace detail {

// compare(): the passes after the intake, with its private parts.
struct Judgement {
  ResultIntake& intake;
  const ToleranceOverrides& overrides;
  Comparison out;

  // The case's reference as the checks see it, or none where it is missing or not ok.
  std::optional<MethodResult> reference_of(std::uint32_t case_index) const {
    const auto& ref = intake.references_[case_index];
    if (!ref || !ref->ok) return std::nullopt;
    MethodResult r;
    r.method = intake.methods_[ref->method];
    r.status = Status::ok;
    r.s_max = ref->s_max, r.lambda1 = ref->lambda1, r.lambda2 = ref->lambda2;
    r.active_bound = ref->active_bound;
    return r;
  }

  std::uint32_t case_of(const std::string& case_id) const { return intake.case_index_.at(case_id); }

  std::uint32_t method_of(const std::string& method) const {
    const auto& m = intake.methods_;
    return static_cast<std::uint32_t>(std::find(m.begin(), m.end(), method) - m.begin());
  }

  // Each row against its case's reference; its errors go into its record, in place.
  void judge_rows(MethodStatistics& statistics, ConsistencyGroups& consistency) {
    RowsOnDisk& stored = *intake.on_disk_;
    stored.flush();
    RowsOnDisk::Reader reader(stored);
    ComparedRow row;
    std::uint32_t c = 0;
    std::optional<MethodResult> ref;
    for (std::size_t i = 0; reader.next(row); ++i) {
      if (i == 0 || row.case_id != *intake.case_ids_[c]) {
        c = case_of(row.case_id);
        ref = reference_of(c);
      }
      row.errors = {};
      RowUnderTest t{row, i, row.errors, out.flags};
      check_row(t, ref ? &*ref : nullptr, overrides);
      statistics.add(row.result, row.errors);
      consistency.add(row, i, method_of(row.result.method), c);
      stored.rewrite_errors(reader.record_end(), row.errors);
    }
    out.rows.on_disk_ = std::move(intake.on_disk_);
  }

  void judge_groups(ConsistencyGroups& consistency) {
    for (auto& f :
         consistency.flags(overrides, intake.methods_, intake.case_ids_, intake.problems_)) {
      out.flags.push_back(std::move(f));
    }
    const auto reference = [&](const std::string& id) { return reference_of(case_of(id)); };
    for (const auto& b : check_bounds(intake.bound_rows_, reference, overrides)) {
      out.flags.push_back({b.of->case_id, b.of->problem, b.of->result.method, b.kind, b.detail,
                           b.size, b.tolerance, "", "", "", b.row});
    }
  }

  void run(std::vector<KnownFinding> registry) {
    out.registry = std::move(registry);
    out.method_order = catalogue_order(intake.methods_);
    MethodStatistics statistics;
    ConsistencyGroups consistency(intake.problems_);
    judge_rows(statistics, consistency);
    while (!statistics.done()) {  // the medians' further passes (order_statistics.hpp)
      for (const auto& row : out.rows) statistics.see(row.result, row.errors);
      statistics.end_pass();
    }
    judge_groups(consistency);
    statistics.summarize(out.methods, overrides);
    mark_and_count();
    out.cases = std::move(intake.problems_);
  }

  void mark_and_count() {
    std::map<std::string, long long> results;
    for (const auto& [method, s] : out.methods) results[method] = s.results;
    out.known_flags = mark_known(out.flags, out.registry, results);
    mark_stale(out.registry, results, intake.problems_);
    out.new_flags = static_cast<long long>(out.flags.size()) - out.known_flags;
    for (const auto& f : out.flags) {
      auto& s = out.methods[f.method];
      ++(f.known() ? s.known_flags : s.new_flags);
      auto& counts = out.rows.flag_counts_[f.row];
      ++counts.first;
      counts.second += !f.known();
    }
  }
};

}  // namespace detail

ComparedRows::iterator::iterator(const ComparedRows& rows)
    : rows_(&rows), reader_(std::make_shared<RowsOnDisk::Reader>(*rows.on_disk_)) {
  index_ = static_cast<std::size_t>(-1);
  ++*this;
}

ComparedRows::iterator& ComparedRows::iterator::operator++() {
  if (!reader_->next(row_)) {
    reader_.reset();
    return *this;
  }
  ++index_;
  const auto it = rows_->flag_counts_.find(index_);
  row_.errors.flags = it == rows_->flag_counts_.end() ? 0 : it->second.first;
  row_.errors.new_flags = it == rows_->flag_counts_.end() ? 0 : it->second.second;
  return *this;
}

ResultIntake::ResultIntake() : on_disk_(std::make_shared<RowsOnDisk>()) {}

std::uint32_t ResultIntake::method_index(const std::string& method) {
  const auto it = std::find(methods_.begin(), methods_.end(), method);
  if (it != methods_.end()) return static_cast<std::uint32_t>(it - methods_.begin());
  methods_.push_back(method);
  return static_cast<std::uint32_t>(methods_.size() - 1);
}

bool ResultIntake::add(const ResultRow& row) {
  const auto [at, fresh_case] =
      case_index_.emplace(row.case_id, static_cast<std::uint32_t>(case_index_.size()));
  const std::uint32_t c = at->second;
  const std::uint32_t m = method_index(row.result.method);
  if (fresh_case) {
    case_ids_.push_back(&at->first);
    problems_.push_back(row.problem);
    method_bits_.push_back(0);
    references_.emplace_back();
  }
  bool fresh = true;
  if (m < 64) {
    fresh = (method_bits_[c] >> m & 1U) == 0;
    method_bits_[c] |= std::uint64_t{1} << m;
  } else {
    fresh = more_methods_.emplace(c, m).second;
  }
  const auto role = role_of(row.result.method);
  const auto& r = row.result;
  if (role == MethodRole::reference) {
    references_[c] = Reference{
        r.s_max, r.lambda1, r.lambda2, r.active_bound, detail::not_ok_reason(r).empty(), m};
  }
  if (role == MethodRole::bound) bound_rows_.emplace_back(on_disk_->size(), row);
  on_disk_->append(row);
  return fresh;
}

bool ResultIntake::has(const std::string& case_id, const std::string& method) const {
  const auto c = case_index_.find(case_id);
  const auto m = std::find(methods_.begin(), methods_.end(), method);
  if (c == case_index_.end() || m == methods_.end()) return false;
  const auto index = static_cast<std::uint32_t>(m - methods_.begin());
  return index < 64 ? (method_bits_[c->second] >> index & 1U) != 0
                    : more_methods_.count({c->second, index}) != 0;
}

std::size_t ResultIntake::size() const {
  return on_disk_ ? on_disk_->size() : 0;
}

Comparison compare(ResultIntake intake, const ToleranceOverrides& overrides,
                   std::vector<KnownFinding> registry) {
  detail::Judgement j{intake, overrides, {}};
  j.run(std::move(registry));
  return std::move(j.out);
}

Comparison compare(const std::vector<ResultRow>& rows, const ToleranceOverrides& overrides,
                   std::vector<KnownFinding> registry) {
  ResultIntake intake;
  for (const auto& row : rows) intake.add(row);
  return compare(std::move(intake), overrides, std::move(registry));
}

}  // namespace arcverify
