#include "junit.hpp"

#include <fmt/format.h>

#include <map>
#include <sstream>

#include "document.hpp"
#include "text_format.hpp"

namespace arcverify::reports {
namespace {

struct SuiteCounts {
  long long tests = 0, failures = 0, skipped = 0;
};

// One <testcase>, with a failure for its new flags or a skip for its known ones.
void test_case(std::ostream& cases, const ResultRow& row, const std::vector<const Flag*>* flags,
               SuiteCounts& counts) {
  const std::string& m = row.result.method;
  ++counts.tests;
  cases << "    <testcase classname=\"arcverify." << escape_xml(m) << "\" name=\""
        << escape_xml(row.case_id) << "\" time=\"" << row.result.wall_time_s << "\"";
  if (!flags) {
    cases << "/>\n";
    return;
  }
  std::vector<const Flag*> fresh;
  for (const Flag* f : *flags) {
    if (!f->known()) fresh.push_back(f);
  }
  cases << ">\n";
  if (!fresh.empty()) {
    ++counts.failures;
    std::string text;
    for (const Flag* f : fresh) {
      text += fmt::format("{}: {} (tolerance {}) {}\n", f->kind, sci(f->size), sci(f->tolerance),
                          f->detail);
    }
    cases << "      <failure message=\"" << escape_xml(fresh.front()->kind) << "\">"
          << escape_xml(text) << "</failure>\n";
  } else {
    ++counts.skipped;
    const Flag* f = flags->front();
    cases << "      <skipped message=\""
          << escape_xml("known: " + f->known_id + ": " + f->known_reason) << "\"/>\n";
  }
  cases << "    </testcase>\n";
}

}  // namespace

// Counts test cases, one per result: a result with new flags is one failure, with only known
// flags one skip; the top level's counts are the sums of the suites'.
std::string junit_xml(const Comparison& cmp) {
  std::map<std::string, std::vector<const Flag*>> by_row;
  for (const auto& f : cmp.flags) by_row[f.case_id + '\x1f' + f.method].push_back(&f);
  std::ostringstream suites;
  SuiteCounts all;
  for (const auto& m : cmp.method_order) {
    SuiteCounts counts;
    std::ostringstream cases;
    for (const auto& row : cmp.rows) {
      if (row.result.method != m) continue;
      const auto it = by_row.find(row.case_id + '\x1f' + m);
      test_case(cases, row, it == by_row.end() ? nullptr : &it->second, counts);
    }
    suites << "  <testsuite name=\"arcverify." << escape_xml(m) << "\" tests=\"" << counts.tests
           << "\" failures=\"" << counts.failures << "\" skipped=\"" << counts.skipped << "\">\n"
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
