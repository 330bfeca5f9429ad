#include "junit.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "arcverify/methods/best_possible.hpp"
#include "arcverify/methods/catalogue.hpp"
#include "document.hpp"
#include "text_format.hpp"

namespace arcverify::reports {
namespace {

constexpr std::size_t worst_listed = 10;

struct SuiteCounts {
  long long tests = 0, failures = 0, skipped = 0;
};

// The checks the comparison applies to a method (comparison.cpp, bound_checks.cpp), in the
// order the README's table of flag kinds gives them.
std::vector<std::string> checks_of(const std::string& method) {
  const auto role = role_of(method);
  if (!role) return {"status"};
  switch (*role) {
    case MethodRole::reference:
      return {"status", "reference", "unproved", "infeasible", "end_velocity", "consistency"};
    case MethodRole::printed:
      return {"erratum"};
    case MethodRole::bound: {
      const auto kind = bound_kind_of(method);
      if (kind == BoundKind::polynomial) {
        return {"status", "infeasible", "below_two_term", "above_limit", "brackets_apart"};
      }
      if (kind == BoundKind::transcription) {
        return {"status", "infeasible", "above_limit", "transcription_gap"};
      }
      return {"status", "infeasible", "above_limit"};
    }
    case MethodRole::subject:
    case MethodRole::optimizer:
      break;
  }
  std::vector<std::string> checks{"status",     "s_max_error",  "lambda1_error", "lambda2_error",
                                  "infeasible", "end_velocity", "consistency"};
  if (*role == MethodRole::subject) checks.emplace_back("active_bound");
  return checks;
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
std::string junit_xml(const Comparison& cmp) {
  std::map<std::string, std::map<std::string, std::vector<const Flag*>>> by_method;
  for (const auto& f : cmp.flags) by_method[f.method][f.kind].push_back(&f);
  std::ostringstream suites;
  SuiteCounts all;
  for (const auto& m : cmp.method_order) {
    const auto summary = cmp.methods.find(m);
    const long long results = summary == cmp.methods.end() ? 0 : summary->second.results;
    const double time = summary == cmp.methods.end() ? 0.0 : summary->second.total_time_s;
    auto& kinds = by_method[m];
    std::vector<std::string> checks = checks_of(m);
    // A candidate that claims an s_max: the claim check applies.
    if (summary != cmp.methods.end() && summary->second.claims > 0) checks.emplace_back("claim");
    for (const auto& [kind, flags] : kinds) {
      if (std::find(checks.begin(), checks.end(), kind) == checks.end()) checks.push_back(kind);
    }
    SuiteCounts counts;
    std::ostringstream cases;
    for (const auto& check : checks) {
      const auto it = kinds.find(check);
      test_case(cases, m, check, results,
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
