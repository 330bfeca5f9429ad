// Every optimizer against the certified reference, failure paths, and Ipopt from two threads.
#define BOOST_TEST_MODULE optimizers
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <map>
#include <random>
#include <thread>

#include "arcverify/methods/catalogue.hpp"
#include "arcverify/methods/exchange.hpp"
#include "arcverify/solver/certified.hpp"
#include "arcverify/solver/closed_form.hpp"
#include "general_exchange.hpp"  // internal: verify/methods/src
#include "general_slsqp.hpp"
#include "test_support.hpp"

using namespace arcverify;
using test::describe;
using test::rel_diff;

namespace {

const char* const optimizers[] = {"ipopt",     "nlopt_slsqp",  "nlopt_cobyla",
                                  "nlopt_mma", "nlopt_auglag", "nlopt_isres"};

// The share of a random family each optimizer must solve (status ok), as documented: every
// one converges on every case of the family but AUGLAG, whose LBFGS line search fails on a
// known share of cases; its floor is what the registry tolerates (reports/known_findings.toml,
// auglag-lbfgs-line-search: max_share 0.35), so a surge fails here as it fails a night.
double ok_rate_floor(const std::string& method) {
  return method == "nlopt_auglag" ? 1.0 - 0.35 : 1.0;
}

void require_ok_rate(const std::string& name, int ok, int cases) {
  BOOST_TEST(ok >= ok_rate_floor(name) * cases, name << ": " << ok << " of " << cases
                                                     << " ok, below its floor "
                                                     << ok_rate_floor(name));
}

struct Tally {
  int cases = 0, ok = 0;
  double worst_error = 0.0, worst_violation = -1.0;
  std::map<std::string, int> failures;
};

void check_against_certified(const Problem& p, std::map<std::string, Tally>& tallies) {
  const auto reference = certified(p);
  BOOST_TEST_REQUIRE(!reference.failure, describe(p));
  for (const char* name : optimizers) {
    const auto r = run_method(*find_method(name), p, {});
    const auto& tolerance = find_method(name)->tolerance;
    auto& t = tallies[name];
    ++t.cases;
    BOOST_TEST_CONTEXT(name << " " << describe(p) << ": " << r.message) {
      if (r.status != Status::ok) {
        ++t.failures[r.message];
        continue;
      }
      ++t.ok;
      const double error = rel_diff(r.s_max, reference.s_max);
      t.worst_error = std::max(t.worst_error, error);
      t.worst_violation = std::max(t.worst_violation, r.max_accel_ratio - 1.0);
      BOOST_TEST(error <= tolerance->s_max_rel,
                 name << " s_max " << r.s_max << " vs certified " << reference.s_max);
      BOOST_TEST(r.max_accel_ratio - 1.0 <= tolerance->feasibility);
      BOOST_TEST(std::abs(r.end_velocity) <= 1e-9 * std::abs(r.s_max / p.tf));
    }
  }
}

void report(const std::map<std::string, Tally>& tallies) {
  for (const auto& [name, t] : tallies) {
    BOOST_TEST_MESSAGE(name << ": " << t.ok << "/" << t.cases << " ok, worst s_max error "
                            << t.worst_error << ", worst violation " << t.worst_violation);
    for (const auto& [message, count] : t.failures) {
      BOOST_TEST_MESSAGE("  " << count << " x " << message);
    }
  }
}

}  // namespace

BOOST_AUTO_TEST_CASE(paper_example) {
  std::map<std::string, Tally> tallies;
  for (int n : {3, 4, 5}) check_against_certified({n, 5, 1, 1}, tallies);
  for (const auto& [name, t] : tallies) {
    require_ok_rate(name, t.ok, t.cases);
  }
  report(tallies);
}

// n 3..30, kappa 1e-2..1e6 (both regimes), and one case per n near the switch.
// Size and seed: test_optimizers -- --count 500 --seed 7
BOOST_AUTO_TEST_CASE(random_family_against_certified) {
  const long long count = test::family_count(40);
  std::mt19937_64 rng(test::family_seed());
  std::map<std::string, Tally> tallies;
  for (long long i = 0; i < count; ++i) {
    check_against_certified(test::random_problem(rng, 3, 30, 1e-2, 1e6), tallies);
  }
  std::uniform_real_distribution<double> offset(-1e-3, 1e-3);
  for (int n = 3; n <= 30; n += 3) {
    check_against_certified({n, std::sqrt(switch_kappa(n)) * (1.0 + offset(rng)), 1.0, 1.0},
                            tallies);
  }
  report(tallies);
  for (const auto& [name, t] : tallies) require_ok_rate(name, t.ok, t.cases);
}

BOOST_AUTO_TEST_CASE(failure_paths_give_a_status_never_an_exception) {
  const Problem p{6, 3, 2, 0.5};
  struct Case {
    const char* method;
    const char* option;
  };
  const Case cases[] = {
      {"ipopt", "ipopt.max_iter=1"},
      {"ipopt", "ipopt.tol=1e-300"},
      {"nlopt_slsqp", "nlopt_slsqp.maxeval=1"},
      {"nlopt_cobyla", "nlopt_cobyla.maxeval=2"},
      {"nlopt_mma", "nlopt_mma.maxeval=1"},
      {"nlopt_auglag", "nlopt_auglag.maxeval=1"},
      {"nlopt_isres", "nlopt_isres.maxeval=3"},
      {"ipopt", "ipopt.max_rounds=1"},
  };
  for (const auto& c : cases) {
    OptionOverrides overrides;
    add_override(overrides, c.option);
    MethodResult r;
    BOOST_CHECK_NO_THROW(r = run_method(*find_method(c.method), p, overrides));
    BOOST_TEST_CONTEXT(c.option << ": " << r.message) {
      if (std::string(c.option) == "ipopt.max_rounds=1") {
        // One round on 16 nodes misses the binding point between nodes: flagged, not hidden.
        BOOST_TEST((r.status == Status::ok) == (r.max_accel_ratio <= 1.0 + 1e-10));
      } else {
        BOOST_TEST(r.status != Status::ok);
      }
    }
  }
}

// Ipopt's small KKT systems go to a dense LAPACK solver (dense_kkt_solver.hpp) unless
// linear_solver = mumps: both give the same optimum, against certified, for the two-term
// problem over both regimes and the general polynomial of degree 5 and 7 (dimension 61 and 143,
// both under the dense limit); a value outside the list is refused with the list.
BOOST_AUTO_TEST_CASE(the_dense_kkt_solver_and_mumps_give_the_same_optimum) {
  for (const Problem& p : {Problem{3, 5, 1, 1}, Problem{5, 5, 1, 1}, Problem{12, 2, 1e3, 0.5},
                           Problem{4, 1, 1e6, 1}, Problem{20, 1, 0.01, 1}}) {
    const auto reference = certified(p);
    MethodResult r[2];
    for (int mumps = 0; mumps < 2; ++mumps) {
      OptionOverrides o;
      add_override(o, std::string("ipopt.linear_solver=") + (mumps ? "mumps" : "auto"));
      r[mumps] = run_method(*find_method("ipopt"), p, o);
    }
    BOOST_TEST_CONTEXT(describe(p) << ": " << r[0].message) {
      BOOST_TEST_REQUIRE((r[0].status == Status::ok && r[1].status == Status::ok));
      BOOST_TEST(rel_diff(r[0].s_max, r[1].s_max) <= 1e-12);
      BOOST_TEST(rel_diff(r[0].s_max, reference.s_max) <= tol::method::ipopt.s_max_rel);
      BOOST_TEST(r[0].max_accel_ratio - 1.0 <= tol::method::ipopt.feasibility);
    }
  }
  for (const int degree : {5, 7}) {
    MethodResult r[2];
    for (int mumps = 0; mumps < 2; ++mumps) {
      OptionOverrides o;
      add_override(o, "general_poly.degree=" + std::to_string(degree));
      add_override(o, std::string("general_poly.linear_solver=") + (mumps ? "mumps" : "auto"));
      r[mumps] = run_method(*find_method("general_poly"), Problem{5, 5, 1, 1}, o);
    }
    BOOST_TEST_CONTEXT("degree " << degree << ": " << r[0].message) {
      BOOST_TEST_REQUIRE((r[0].status == Status::ok && r[1].status == Status::ok));
      BOOST_TEST(rel_diff(r[0].s_max, r[1].s_max) <= 1e-9);  // the feasibility scaling's 1e-8
      BOOST_TEST(r[0].s_bracket->first <= r[1].s_bracket->second);
      BOOST_TEST(r[1].s_bracket->first <= r[0].s_bracket->second);
    }
  }
  OptionOverrides bad;
  try {
    add_override(bad, "ipopt.linear_solver=ma57");
    run_method(*find_method("ipopt"), Problem{3, 5, 1, 1}, bad);
    BOOST_FAIL("linear_solver=ma57 was accepted");
  } catch (const InvalidInput& e) {
    const std::string what = e.what();
    BOOST_TEST(what.find("ma57") != std::string::npos, what);
    BOOST_TEST(what.find("auto") != std::string::npos, what);
  }
}

// The Ipopt application is shared by the process's methods: a solve's options are its own
// whatever ran before it. ipopt after general_poly and limit_transcription (which set options
// ipopt leaves at Ipopt's defaults: min_refinement_steps, mumps_scaling) is bit for bit ipopt
// alone, on cases over both regimes.
BOOST_AUTO_TEST_CASE(an_ipopt_solve_inherits_no_option_from_the_method_before_it) {
  const Problem cases[] = {{5, 5, 1, 1}, {12, 2, 1e3, 0.5}, {4, 1, 1e6, 1}, {7, 3, 0.02, 2}};
  std::vector<MethodResult> alone;
  for (const Problem& p : cases) alone.push_back(run_method(*find_method("ipopt"), p, {}));
  for (const char* before : {"general_poly", "limit_transcription"}) {
    for (std::size_t i = 0; i < std::size(cases); ++i) {
      run_method(*find_method(before), cases[i], {});
      const MethodResult r = run_method(*find_method("ipopt"), cases[i], {});
      BOOST_TEST_CONTEXT(before << ", " << describe(cases[i])) {
        BOOST_TEST(r.s_max == alone[i].s_max);
        BOOST_TEST(r.lambda1 == alone[i].lambda1);
        BOOST_TEST(r.lambda2 == alone[i].lambda2);
        BOOST_TEST(r.iterations == alone[i].iterations);
      }
    }
  }
}

// Ipopt's max_cpu_time still stops a solve though its clock is coarse (coarse_cpu_clock.hpp:
// copies at most 1 ms old): 20,000 nodes take 10 iterations, far past max_time_s = 0.05
// untimed; with that limit the solve ends at its first check, a timeout.
BOOST_AUTO_TEST_CASE(ipopts_time_limit_holds_on_its_coarse_clock) {
  OptionOverrides o;
  add_override(o, "ipopt.nodes=20000");
  add_override(o, "ipopt.max_time_s=0.05");
  const MethodResult r = run_method(*find_method("ipopt"), Problem{6, 3, 2, 0.5}, o);
  BOOST_TEST(r.status == Status::timeout, r.message);
  BOOST_TEST(r.message.find("Maximum_CpuTime_Exceeded") != std::string::npos, r.message);
  BOOST_TEST(r.iterations < 10);
}

// A solver that stops abnormally (roundoff) leaves a point the exchange judges by the certified
// check alone: feasible and active is ok; inactive, or infeasible, is a failed solve (not an
// infeasible result: the solver never claimed the point), with the judgement in the message.
BOOST_AUTO_TEST_CASE(a_judged_point_is_ok_only_when_feasible_and_active) {
  const Problem p{4, 5.0, 1.0, 1.0};
  const CertifiedOptimum ref = certified(p);
  for (const double share : {1.0, 0.5, 1.001}) {
    const InnerSolve stalls_at = [&](const Formulation& f, const std::array<double, 2>&) {
      InnerOutcome out;
      out.status = Status::failed;
      out.message = "test: roundoff";
      out.point_usable = true;
      out.judge_point = true;
      // The optimum's lower end (certified feasible), half of it (feasible, inactive), or just
      // past it (infeasible).
      const double theta2 = ref.lambda2_interval.first * std::pow(p.tf, p.n - 1) * share;
      const auto scaled = at_rest_at_end(p.n, theta2);
      const double one[2] = {1.0, 1.0};
      const double unit = f.to_scaled(one).theta1;  // the formulation's scale U
      out.y = {scaled.theta1 / unit, scaled.theta2 / unit};
      return out;
    };
    const MethodResult r = solve_with_exchange(p, ExchangeOptions{}, stalls_at);
    BOOST_TEST_CONTEXT("share " << share << ": " << r.message) {
      BOOST_TEST((r.status == (share == 1.0 ? Status::ok : Status::failed)));
      BOOST_TEST(r.message.find(share == 1.0 ? "judged feasible and active"
                                             : "judged not optimal") != std::string::npos);
    }
  }
}

// The a-priori scale U (docs/design.md §2.6) bounds theta2* from above, and by at most
// `start_feasible_factor`: the start theta2 = start * U is feasible, since |a| grows with theta2
// at every tau, only if U <= theta2* / start. The truth is the certified reference; the cases
// reach from the end-deceleration regime to the velocity peak within 1/n of tau = 1.
BOOST_AUTO_TEST_CASE(the_a_priori_scale_is_within_a_factor_of_the_certified_optimum) {
  const ExchangeOptions defaults;
  const double start_feasible_factor = 1.0 / defaults.start;
  const double upper_bound_rounding = 1e-12;  // U and certified's hi: one function, a few ulps
  double worst = 1.0;
  for (const int n : {3, 12, 200, 5000}) {
    for (const double kappa : {1e-150, 1e-2, 1.0, switch_kappa(n), 1e10, 1e50, 1e150}) {
      const Problem p{n, 1.0, kappa, 1.0};  // t_f = c = 1: theta2 = lambda2, kappa = Phi
      const double truth = certified(p).lambda2;
      const double ratio = a_priori_scale(p, defaults.scale_samples) / truth;
      worst = std::max(worst, ratio);
      BOOST_TEST_CONTEXT(describe(p) << ": U / theta2*(certified) = " << ratio) {
        BOOST_TEST(ratio >= 1.0 - upper_bound_rounding);
        BOOST_TEST(ratio <= start_feasible_factor);
      }
    }
  }
  BOOST_TEST_MESSAGE("largest U / theta2*(certified) with " << defaults.scale_samples
                                                            << " samples: " << worst);
}

// At large n the binding point sits within 1/n of tau = 1: with the scale right there, Ipopt and
// SLSQP solve the velocity-peak regime up to kappa = 1e150 and agree with the certified reference
// within their own tolerances (docs/science.md §5: the widest box's corner).
BOOST_AUTO_TEST_CASE(ipopt_and_slsqp_solve_degree_5000_up_to_kappa_1e150) {
  for (const int n : {2000, 5000}) {
    for (const double kappa : {1e10, 1e150}) {
      const Problem p{n, 1.0, kappa, 1.0};
      const auto reference = certified(p);
      BOOST_TEST_REQUIRE(!reference.failure, describe(p));
      for (const char* name : {"ipopt", "nlopt_slsqp"}) {
        const auto r = run_method(*find_method(name), p, {});
        const auto& tolerance = *find_method(name)->tolerance;
        BOOST_TEST_CONTEXT(name << " " << describe(p) << ": " << r.message) {
          BOOST_TEST_REQUIRE(r.status == Status::ok);
          BOOST_TEST(rel_diff(r.s_max, reference.s_max) <= tolerance.s_max_rel,
                     name << " s_max " << r.s_max << " vs certified " << reference.s_max);
          BOOST_TEST(r.max_accel_ratio - 1.0 <= tolerance.feasibility);
        }
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(exchange_adds_the_worst_point) {
  // n = 12, kappa = 900: the velocity peak tau* = 10/11 is not one of 16 uniform nodes, so
  // the first solve overshoots between nodes and the exchange must add it.
  const Problem p{12, 3, 100, 1};
  const auto reference = certified(p);
  const auto r = run_method(*find_method("ipopt"), p, {});
  BOOST_TEST(r.status == Status::ok, r.message);
  BOOST_TEST(*r.exchange_rounds >= 2);
  BOOST_TEST(*r.node_count > 16 - 1);
  BOOST_TEST(rel_diff(r.s_max, reference.s_max) <= tol::method::ipopt.s_max_rel);
  BOOST_TEST(r.max_accel_ratio <= 1.0 + tol::method::ipopt.feasibility);
}

// Ipopt 3.11 with sequential MUMPS is not thread-safe; the adapter serializes. Two threads,
// 200 solves, every answer right.
BOOST_AUTO_TEST_CASE(ipopt_from_two_threads_is_serialized_and_correct) {
  const int per_thread = static_cast<int>(test::argument("--thread-solves", 100));
  std::vector<Problem> problems;
  std::mt19937_64 rng(test::family_seed() + 5);
  for (int i = 0; i < 2 * per_thread; ++i) {
    problems.push_back(test::random_problem(rng, 3, 20, 1e-2, 1e4));
  }
  std::vector<MethodResult> results(problems.size());
  auto work = [&](int offset) {
    for (int i = offset; i < static_cast<int>(problems.size()); i += 2) {
      results[i] = run_method(*find_method("ipopt"), problems[i], {});
    }
  };
  std::thread a(work, 0), b(work, 1);
  a.join();
  b.join();
  for (std::size_t i = 0; i < problems.size(); ++i) {
    const auto reference = certified(problems[i]);
    BOOST_TEST_CONTEXT(describe(problems[i]) << ": " << results[i].message) {
      BOOST_TEST(results[i].status == Status::ok);
      BOOST_TEST(rel_diff(results[i].s_max, reference.s_max) <= 1e-8);
    }
  }
}

// docs/science.md §4's values at the paper's example (kappa = 25, c = 1, s/c): the best
// polynomial of degree 3..7, by both general solvers, each a bracket around the value; the
// physical limit above them all; the two-term optimum n = 5 below.
BOOST_AUTO_TEST_CASE(general_polynomials_at_the_papers_example_match_design_section_7) {
  const Problem example{5, 5.0, 1.0, 1.0};
  constexpr double measured_to = 1e-6;  // docs/science.md §4 gives them to about 1e-7
  const std::map<int, double> design{{3, 10.0 / 3}, {4, 10.0 / 3}, {5, 3.5}, {6, 3.5}, {7, 3.8309}};
  const double limit = run_method(*find_method("physical_limit"), example, {}).s_max;
  BOOST_TEST(rel_diff(limit, 3.9487387725027768) <= 1e-15);
  for (const auto& [degree, value] : design) {
    for (const char* method : {"general_poly", "general_poly_slsqp"}) {
      OptionOverrides o;
      add_override(o, std::string(method) + ".degree=" + std::to_string(degree));
      const MethodResult r = run_method(*find_method(method), example, o);
      BOOST_TEST_CONTEXT(method << " degree " << degree) {
        BOOST_TEST_REQUIRE(r.status == Status::ok, r.message);
        BOOST_TEST(r.s_bracket->first <= r.s_bracket->second);
        // 3.8309 is given to 5 digits.
        BOOST_TEST(std::abs(r.s_max - value) <= (degree == 7 ? 5e-5 : measured_to * value));
        BOOST_TEST(r.s_bracket->second >= value * (1 - measured_to));
        BOOST_TEST(r.s_max < limit);
        BOOST_TEST(r.max_accel_ratio <= 1.0);
      }
    }
  }
  const MethodResult two_term = run_method(*find_method(reference_method()), example, {});
  BOOST_TEST(rel_diff(two_term.s_max, 1.25) <= 1e-12);
}

// general_poly's exchange is SLSQP's, then Ipopt's from its point and nodes (seed_slsqp = 1, the
// default); alone (0) Ipopt runs the whole exchange. Both must give the same bracket: the lower
// ends agree to their feasibility scaling (feasibility_tol 1e-8), both brackets hold
// docs/science.md §4's value, and each is within bracket_tol. At the example (degree 5, 7, 10) and
// in the cruise (kappa = 1e4).
BOOST_AUTO_TEST_CASE(general_poly_seeded_by_slsqp_gives_the_bracket_of_ipopt_alone) {
  constexpr double scaling = 1e-8;  // GeneralOptions::feasibility_tol
  const Problem example{5, 5.0, 1.0, 1.0}, cruise{5, 10.0, 1e2, 1.0};
  const std::map<int, double> design{{5, 3.5}, {7, 3.83090}, {10, 0.0}};
  for (const Problem& p : {example, cruise}) {
    for (const auto& [degree, value] : design) {
      MethodResult r[2];
      for (int seeded = 0; seeded < 2; ++seeded) {
        OptionOverrides o;
        add_override(o, "general_poly.degree=" + std::to_string(degree));
        add_override(o, "general_poly.seed_slsqp=" + std::to_string(seeded));
        r[seeded] = run_method(*find_method("general_poly"), p, o);
      }
      BOOST_TEST_CONTEXT(describe(p) << " degree " << degree << ": " << r[1].message) {
        BOOST_TEST_REQUIRE((r[0].status == Status::ok && r[1].status == Status::ok));
        BOOST_TEST(r[1].message.find("nodes and start from NLopt LD_SLSQP") != std::string::npos);
        BOOST_TEST(rel_diff(r[1].s_max, r[0].s_max) <= scaling);
        BOOST_TEST(r[1].s_bracket->first <= r[0].s_bracket->second);
        BOOST_TEST(r[0].s_bracket->first <= r[1].s_bracket->second);
        BOOST_TEST((r[1].s_bracket->second - r[1].s_bracket->first) / r[1].s_max <= 1e-3);
        BOOST_TEST(r[1].max_accel_ratio <= 1.0);
        if (&p == &example && value > 0) {
          BOOST_TEST(r[1].s_bracket->first <= value * (1 + 1e-6));
          BOOST_TEST(r[1].s_bracket->second >= value * (1 - 1e-6));
        }
      }
    }
  }
}

// Where the seed gives no usable point, or a point with a failed status, the exchange starts
// again from the uniform nodes with its own solver: the result is then exactly the unseeded one,
// and says so. Where the seed succeeds, the same solver after it gives the same bracket.
BOOST_AUTO_TEST_CASE(a_seed_that_fails_leaves_the_whole_exchange_to_the_solver) {
  using namespace arcverify::detail;
  const Problem example{5, 5.0, 1.0, 1.0};
  GeneralOptions options;
  options.degree = 7;
  const GeneralSlsqpOptions slsqp_options;
  const GeneralInnerSolve slsqp = [&](const GeneralFormulation& f, const Eigen::VectorXd& start,
                                      const Eigen::VectorXd&) {
    return general_slsqp_solve(slsqp_options, f, start);
  };
  const MethodResult alone = solve_general(example, options, slsqp);
  BOOST_TEST_REQUIRE(alone.status == Status::ok, alone.message);
  for (const bool usable : {false, true}) {
    const GeneralInnerSolve planted = [&](const GeneralFormulation& f, const Eigen::VectorXd& start,
                                          const Eigen::VectorXd&) {
      GeneralInnerOutcome out;
      out.message = "planted failure";
      out.y = start;
      out.point_usable = usable;  // status failed either way
      (void)f;
      return out;
    };
    const MethodResult r = solve_general(example, options, slsqp, &planted);
    BOOST_TEST_CONTEXT("usable " << usable << ": " << r.message) {
      BOOST_TEST(r.status == Status::ok);
      BOOST_TEST(r.s_max == alone.s_max);
      BOOST_TEST(r.s_bracket->second == alone.s_bracket->second);
      BOOST_TEST(r.message.find("the seed gave no point (planted failure): from the uniform "
                                "nodes") != std::string::npos);
    }
  }
  const MethodResult seeded = solve_general(example, options, slsqp, &slsqp);
  BOOST_TEST(seeded.status == Status::ok, seeded.message);
  BOOST_TEST(rel_diff(seeded.s_max, alone.s_max) <= 1e-12);
}

// The transcription approaches the closed form from below as N grows (docs/design.md §2.10), within
// the gap the check allows; at kappa = 25 and kappa = 0.5 (no cruise).
BOOST_AUTO_TEST_CASE(the_transcription_approaches_the_limit_from_below) {
  for (const Problem p : {Problem{3, 5.0, 1.0, 1.0}, Problem{3, 1.0, 0.5, 1.0}}) {
    const double limit = run_method(*find_method("physical_limit"), p, {}).s_max;
    double previous_gap = 1.0;
    for (const long long n : {25LL, 100LL}) {
      OptionOverrides o;
      add_override(o, "limit_transcription.intervals=" + std::to_string(n));
      const MethodResult r = run_method(*find_method("limit_transcription"), p, o);
      BOOST_TEST_CONTEXT("kappa " << kappa(p) << ", N = " << n) {
        BOOST_TEST_REQUIRE(r.status == Status::ok, r.message);
        BOOST_TEST(r.max_accel_ratio <= 1.0);
        const double gap = (limit - r.s_max) / limit;
        BOOST_TEST(gap >= 0.0);
        BOOST_TEST(gap < previous_gap);
        BOOST_TEST(gap <= 2.0 / static_cast<double>(n));
        previous_gap = gap;
      }
    }
  }
}

// nlopt:NAME (docs/design.md §2.8): every NLopt algorithm of this build that can take the problem
// solves the paper's example (n = 3, 4, 5) to its family's tolerance against certified (the named
// method of its kind: SLSQP, COBYLA, MMA, AUGLAG or ISRES), the AUGLAG family with its default
// local optimizer.
BOOST_AUTO_TEST_CASE(every_nlopt_algorithm_that_fits_solves_the_papers_example) {
  const auto names = nlopt_algorithm_methods();
  BOOST_TEST(names.size() >= 12u);
  for (const auto& name : names) {
    const MethodSpec* spec = find_method(name);
    BOOST_TEST_REQUIRE(spec != nullptr, name);
    BOOST_TEST((spec->role == MethodRole::optimizer), name);
    for (int n : {3, 4, 5}) {
      const Problem p{n, 5, 1, 1};
      const auto reference = certified(p);
      const auto r = run_method(*find_method(name), p, {});
      BOOST_TEST_CONTEXT(name << " " << describe(p) << ": " << r.message) {
        BOOST_TEST(r.status == Status::ok);
        BOOST_TEST(rel_diff(r.s_max, reference.s_max) <= find_method(name)->tolerance->s_max_rel);
        BOOST_TEST(r.max_accel_ratio - 1.0 <= find_method(name)->tolerance->feasibility);
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(an_nlopt_algorithm_that_cannot_take_the_constraint_is_refused_with_the_list) {
  for (const char* name : {"nlopt:LN_BOBYQA", "nlopt:LD_LBFGS", "nlopt:GN_CRS2_LM"}) {
    BOOST_TEST(find_method(name) == nullptr, name);
    try {
      parse_method_list(name);
      BOOST_FAIL(name << " was accepted");
    } catch (const InvalidInput& e) {
      const std::string what = e.what();
      BOOST_TEST(what.find("takes no nonlinear inequality constraint") != std::string::npos, what);
      BOOST_TEST(what.find("those that can: GN_ORIG_DIRECT, GN_ORIG_DIRECT_L, LD_MMA") !=
                     std::string::npos,
                 what);
    }
  }
  BOOST_CHECK_THROW(parse_method_list("nlopt:NO_SUCH"), InvalidInput);
  // Inside AUGLAG it runs: the same algorithm as a local optimizer.
  OptionOverrides o;
  add_override(o, "nlopt:AUGLAG.local_algorithm=LN_BOBYQA");
  const Problem p{5, 5, 1, 1};
  const auto r = run_method(*find_method("nlopt:AUGLAG"), p, o);
  BOOST_TEST(r.status == Status::ok, r.message);
  BOOST_TEST(rel_diff(r.s_max, certified(p).s_max) <= tol::method::nlopt_auglag.s_max_rel);
  BOOST_CHECK_THROW(add_override(o, "nlopt:AUGLAG.algorithm=LD_MMA"), InvalidInput);
  BOOST_CHECK_THROW(add_override(o, "nlopt:AUGLAG_EQ.local_algorithm=LN_BOBYQA"), InvalidInput);
}

// MMA (docs/design.md §2.8) sees the node constraints as one, their maximum. At the switch (two
// nodes binding at one value of its variable) it converges to the certified optimum; where the
// maximum changes node at the optimum it runs out of evaluations and the nodes apart finish it.
// The nodes apart, and a value that is neither, are options too.
// ISRES takes NLopt's population above population_up_to_degree (36); on a soak's cases (n = 41
// and 55) it is accurate. The rule was set where a population of 25 ended with every node slack,
// a symptom of the a-priori scale that sampled tau uniformly (docs/design.md §2.6); with U right,
// both populations solve these cases. The boundary: with the rule at 40 the n = 41 case takes
// NLopt's population, at 41 it keeps 25 — two different searches, both ok.
BOOST_AUTO_TEST_CASE(isres_takes_nlopts_population_above_its_degree_limit) {
  const Problem cases[] = {{5, 5, 1, 1},
                           {41, 0.6459777008657351, 4268917.052298188, 0.22939695586776446},
                           {55, 2.493239414645305, 2298035560.792596, 7.089803528175598}};
  for (const auto& p : cases) {
    const auto r = run_method(*find_method("nlopt_isres"), p, {});
    BOOST_TEST_CONTEXT(describe(p) << ": " << r.message) {
      BOOST_TEST(r.status == Status::ok);
      BOOST_TEST(rel_diff(r.s_max, certified(p).s_max) <= tol::method::nlopt_isres.s_max_rel);
      BOOST_TEST(r.max_accel_ratio - 1.0 <= tol::method::nlopt_isres.feasibility);
    }
  }
  auto run_with = [&](const std::string& rule) {
    OptionOverrides o;
    add_override(o, "nlopt_isres.population_up_to_degree=" + rule);
    return run_method(*find_method("nlopt_isres"), cases[1], o);
  };
  const auto nlopts = run_with("40");
  const auto kept = run_with("41");
  const double truth = certified(cases[1]).s_max;
  for (const auto* r : {&nlopts, &kept}) {
    BOOST_TEST(r->status == Status::ok, r->message);
    BOOST_TEST(rel_diff(r->s_max, truth) <= tol::method::nlopt_isres.s_max_rel);
  }
  BOOST_TEST(nlopts.s_max != kept.s_max, "the rule at 40 and at 41 ran the same search");
  OptionOverrides bad;
  BOOST_CHECK_THROW(add_override(bad, "nlopt_isres.population_up_to_degree=-1"), InvalidInput);
}

BOOST_AUTO_TEST_CASE(mma_takes_the_nodes_as_one_maximum_and_finishes_apart_where_it_creeps) {
  struct Case {
    Problem problem;
    bool finished_apart;
  };
  const Case cases[] = {
      {{4, 2, 45.5625455625, 4}, false},  // kappa = 45.5625, the switch of n = 4
      {{18, 0.38620691213162672, 0.017143674765973067, 0.12523287783110734}, true}};
  for (const auto& [p, finished_apart] : cases) {
    const auto r = run_method(*find_method("nlopt_mma"), p, {});
    BOOST_TEST_CONTEXT(describe(p) << ": " << r.message) {
      BOOST_TEST(r.status == Status::ok);
      BOOST_TEST(rel_diff(r.s_max, certified(p).s_max) <= tol::method::nlopt_mma.s_max_rel);
      BOOST_TEST(r.max_accel_ratio - 1.0 <= tol::method::nlopt_mma.feasibility);
      BOOST_TEST((r.message.find("after MAXEVAL_REACHED") != std::string::npos) == finished_apart);
    }
  }
  OptionOverrides apart;
  add_override(apart, "nlopt_mma.node_constraints=each");
  const Problem example{5, 5, 1, 1};
  const auto r = run_method(*find_method("nlopt_mma"), example, apart);
  BOOST_TEST(r.status == Status::ok, r.message);
  BOOST_TEST(rel_diff(r.s_max, certified(example).s_max) <= tol::method::nlopt_mma.s_max_rel);
  BOOST_CHECK_THROW(add_override(apart, "nlopt_mma.node_constraints=sum"), InvalidInput);
}
