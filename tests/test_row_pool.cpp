// The sweep's worker pool kept open for the hunt (verify/sweep/.../pool_rows.hpp, docs/design.md
// §4.2, §4.10): its rows are the methods' own results, bit for bit, batch after batch; its
// workers are forked once, not per batch (a planted method answers with its worker's pid); and a
// method that crashes costs its task alone, the next batch served by a replaced worker.
#define BOOST_TEST_MODULE row_pool
#include <unistd.h>

#include <boost/test/unit_test.hpp>
#include <csignal>
#include <cstdlib>
#include <set>
#include <string>
#include <vector>

#include "arcverify/methods/catalogue.hpp"
#include "arcverify/methods/method_tolerances.hpp"
#include "arcverify/results/case_id.hpp"
#include "arcverify/sweep/grid.hpp"
#include "arcverify/sweep/pool_rows.hpp"

using namespace arcverify;

namespace {

// Test only: closed_form, its message its worker's pid; aborts at n = 7.
void add_planted_method() {
  if (find_method("pid_or_abort")) return;
  add_method({"pid_or_abort",
              "test only: closed_form, the message its process id; aborts at n = 7",
              MethodRole::subject,
              tol::method::closed_form,
              {},
              [](const Problem& p, const Options&) {
                if (p.n == 7) {
                  std::signal(SIGABRT, SIG_DFL);  // not Boost.Test's handler, inherited by fork
                  std::abort();
                }
                MethodResult r = find_method("closed_form")->run(p, {});
                r.message = std::to_string(::getpid());
                return r;
              },
              std::nullopt});
}

Grid settings() {
  Grid g = default_grid();
  g.cases.clear();
  g.methods = {"certified", "closed_form", "pid_or_abort"};
  add_override(g.options, "certified.prove=0");
  return g;
}

std::vector<GridCase> cases_from(int n_lo, int n_hi) {
  std::vector<GridCase> out;
  for (int n = n_lo; n <= n_hi; ++n) {
    for (double phi : {0.01, 25.0, 1e4}) out.push_back({{n, 1.5, phi, 2.0}});
  }
  return out;
}

bool same(const MethodResult& a, const MethodResult& b) {
  const auto eq = [](double x, double y) { return x == y || (x != x && y != y); };
  return a.status == b.status && eq(a.s_max, b.s_max) && eq(a.lambda1, b.lambda1) &&
         eq(a.lambda2, b.lambda2) && eq(a.max_accel_ratio, b.max_accel_ratio) &&
         a.active_bound == b.active_bound;
}

}  // namespace

BOOST_AUTO_TEST_CASE(rows_are_the_methods_own_batch_after_batch_from_the_same_workers) {
  add_planted_method();
  const Grid g = settings();
  RowPool pool(g, 2);
  std::set<std::string> pids;
  for (const auto& [lo, hi] : {std::pair{3, 5}, std::pair{8, 12}, std::pair{3, 4}}) {
    const auto cases = cases_from(lo, hi);
    const std::vector<std::string> methods{"certified", "pid_or_abort", "closed_form"};
    const auto rows = pool.run(cases, methods);
    BOOST_TEST_REQUIRE(rows.size() == cases.size() * methods.size());
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const GridCase& c = cases[i / methods.size()];
      const std::string& m = methods[i % methods.size()];
      BOOST_TEST_CONTEXT("row " << i << ": " << c.id() << " " << m) {
        BOOST_TEST(rows[i].case_id == c.id());
        BOOST_TEST(rows[i].result.method == m);
        const MethodResult own = run_method(*find_method(m), c.problem, g.options);
        BOOST_TEST(same(rows[i].result, own));
        if (m == "pid_or_abort") pids.insert(rows[i].result.message);
      }
    }
  }
  // Two workers for three batches: forked once, so at most two process ids, none this one's.
  BOOST_TEST(pids.size() <= 2u);
  BOOST_TEST(pids.count(std::to_string(::getpid())) == 0u);
}

BOOST_AUTO_TEST_CASE(a_crash_costs_its_task_alone_and_the_next_batch_runs) {
  add_planted_method();
  RowPool pool(settings(), 2);
  const auto cases = cases_from(6, 8);  // n = 7 aborts
  const std::vector<std::string> methods{"closed_form", "pid_or_abort"};
  const auto rows = pool.run(cases, methods);
  BOOST_TEST_REQUIRE(rows.size() == cases.size() * methods.size());
  for (const auto& row : rows) {
    const bool planted = row.result.method == "pid_or_abort" && row.problem.n == 7;
    BOOST_TEST_CONTEXT(row.case_id << " " << row.result.method << ": " << row.result.message) {
      BOOST_TEST((row.result.status == (planted ? Status::crashed : Status::ok)));
    }
  }
  const auto after = pool.run(cases_from(3, 4), methods);
  for (const auto& row : after) BOOST_TEST((row.result.status == Status::ok));
}
