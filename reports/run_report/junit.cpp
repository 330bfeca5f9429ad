#include "junit.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "arcverify/methods/catalogue.hpp"
#include "document.hpp"
#include "text_format.hpp"

namespace arcverify::reports {
namespace {

constexpr std::size_t worst_listed = 10;

struct SuiteCounts {
  long long tests = 0, failures = 0, skipped = 0;
};

// The checks of `table` that apply to a method, in the table's order; of a method the
// catalogue does not know (results of another build), its status alone.
std::vector<const CheckSpec*> checks_of(std::span<const CheckSpec> table, const std::string& method,
                                        bool claims) {
  std::vector<const CheckSpec*> out;
  for (const auto& check : table) {
    const bool unknown = !role_of(method) && check.kind == CheckKind::status;
    if (unknown || applies_to(check, method, claims)) out.push_back(&check);
  }
  return out;
}

// The largest first; flags without a size (a status, an erratum's id) after them, in row order.
std::vector<const Flag*> worst_first(std::vector<const Flag*> flags) {
  std::stable_sort(flags.begin(), flags.end(), [](const Flag* a, const Flag* b) {
    const bool a_sized = std::isfinite(a->size), b_sized = std::isfinite(b->size);
    if (a_sized != b_sized) return a_sized;
    return a_sized && a->size > b->size;
  });
  return flags;
}

std::string flag_lines(const std::vector<const Flag*>& flags) {
  std::string text;
  const auto sorted = worst_first(flags);
  for (std::size_t i = 0; i < sorted.size() && i < worst_listed; ++i) {
    const Flag& f = *sorted[i];
    text += fmt::format("{}: {} (tolerance {}) {}\n", f.case_id, sci(f.size), sci(f.tolerance),
                        f.detail);
  }
  if (sorted.size() > worst_listed) {
    text +=
        fmt::format("... and {} more (results.csv, summary.json)\n", sorted.size() - worst_listed);
  }
  return text;
}

// One <testcase> for a (method, check): a failure if any of its flags is new (the worst of them
// listed), a skip if all are known (the findings that expect them), a pass if there are none.
void test_case(std::ostream& out, const std::string& method, const std::string& check,
               long long results, const std::vector<const Flag*>& flags, SuiteCounts& counts) {
  ++counts.tests;
  out << "    <testcase classname=\"arcverify." << escape_xml(method) << "\" name=\""
      << escape_xml(check) << "\"";
  if (flags.empty()) {
    out << "/>\n";
    return;
  }
  std::vector<const Flag*> fresh;
  std::map<std::string, std::pair<long long, std::string>> known;  // id -> (flags, reason)
  for (const Flag* f : flags) {
    if (f->known()) {
      auto& [count, reason] = known[f->known_id];
      ++count;
      reason = f->known_reason;
    } else {
      fresh.push_back(f);
    }
  }
  out << ">\n";
  if (!fresh.empty()) {
    ++counts.failures;
    const std::string message =
        fmt::format("{} new of {} flags over {} results", fresh.size(), flags.size(), results);
    out << "      <failure message=\"" << escape_xml(message) << "\">"
        << escape_xml(flag_lines(fresh)) << "</failure>\n";
  } else {
    ++counts.skipped;
    std::string message = fmt::format("{} known flags over {} results", flags.size(), results);
    for (const auto& [id, known_flags] : known) {
      message += fmt::format("; {} ({}): {}", id, known_flags.first, known_flags.second);
    }
    out << "      <skipped message=\"" << escape_xml(message) << "\"/>\n";
  }
  out << "    </testcase>\n";
}

}  // namespace

// A suite per method, a test case per (method, check): the size of junit.xml is bounded by the
// number of methods, not of results (results.csv keeps every row). The top level's counts are
// the sums of the suites'.
std::string junit_xml(const Comparison& cmp, std::span<const CheckSpec> table) {
  std::map<std::string, std::map<CheckKind, std::vector<const Flag*>>> by_method;
  for (const auto& f : cmp.flags) by_method[f.method][f.kind].push_back(&f);
  std::ostringstream suites;
  SuiteCounts all;
  for (const auto& m : cmp.method_order) {
    const auto summary = cmp.methods.find(m);
    const long long results = summary == cmp.methods.end() ? 0 : summary->second.results;
    const double time = summary == cmp.methods.end() ? 0.0 : summary->second.total_time_s;
    auto& kinds = by_method[m];
    // A candidate that claims an s_max: the claim check applies.
    const bool claims = summary != cmp.methods.end() && summary->second.claims > 0;
    std::vector<const CheckSpec*> checks = checks_of(table, m, claims);
    for (const auto& [kind, flags] : kinds) {
      const CheckSpec* check = find_check(table, kind);
      if (check && std::find(checks.begin(), checks.end(), check) == checks.end()) {
        checks.push_back(check);
      }
    }
    SuiteCounts counts;
    std::ostringstream cases;
    for (const CheckSpec* check : checks) {
      const auto it = kinds.find(check->kind);
      test_case(cases, m, std::string(check->name), results,
                it == kinds.end() ? std::vector<const Flag*>{} : it->second, counts);
    }
    suites << "  <testsuite name=\"arcverify." << escape_xml(m) << "\" tests=\"" << counts.tests
           << "\" failures=\"" << counts.failures << "\" skipped=\"" << counts.skipped
           << "\" time=\"" << time << "\">\n"
           << cases.str() << "  </testsuite>\n";
    all.tests += counts.tests;
    all.failures += counts.failures;
    all.skipped += counts.skipped;
  }
  return fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"arcverify\" tests=\"{}\" "
      "failures=\"{}\" skipped=\"{}\">\n{}</testsuites>\n",
      all.tests, all.failures, all.skipped, suites.str());
}

}  // namespace arcverify::reports
