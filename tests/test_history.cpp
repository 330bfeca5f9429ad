// The history of runs (docs/design.md §7): the store round-trips a run, refuses what is not one,
// migrates an old schema, survives a killed add and two writers at once; the step detection
// fires just past its smallest step and not inside it, and never on one noisy night; the trend
// marks steps and library changes; the CLI refuses bad input and keeps gnuplot's stream clean.
#define BOOST_TEST_MODULE history
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>

#include <array>
#include <chrono>
#include <regex>
#include <thread>

#include "arcverify/history/history_store.hpp"
#include "arcverify/history/run_comparison.hpp"
#include "arcverify/history/schema.hpp"
#include "arcverify/history/step_detection.hpp"
#include "arcverify/history/trend.hpp"
#include "arcverify/reports/site.hpp"
#include "test_support.hpp"

using namespace arcverify;
using namespace arcverify::history;
using namespace arcverify::test;
using json = nlohmann::json;
namespace fs = std::filesystem;

namespace {

json figures(long long results, long long ok, double worst_error, double time_s) {
  return {{"results", results},
          {"ok", ok},
          {"worst_error", worst_error},
          {"median_error", worst_error / 10},
          {"worst_violation", -1e-13},
          {"median_time_s", time_s},
          {"total_time_s", time_s * static_cast<double>(results)},
          {"new_flags", 0},
          {"known_flags", 0},
          {"proved", 0},
          {"tolerance_s_max", 1e-8},
          {"tolerance_feasibility", 1e-9}};
}

struct Night {
  std::string start = "2026-12-01T02:30:00Z";
  double slsqp_time_s = 1e-3;
  long long slsqp_ok = 40;
  std::string ipopt = "3.11.9";
  bool extra_new_flag = false;  // nlopt_slsqp bound_violation on case n5, with its reproduce
};

// A summary.json as `report` writes it, with the figures of the night: 40 cases, two methods
// (the manifest lists nlopt_slsqp first), two known flags and two new, one of them past the
// bound of the known finding that matched it.
json summary_json_of(const Night& night) {
  json flag = {{"case_id", "n4"},
               {"case", {{"n", 4}, {"tf", 5.0}, {"phi", 1.0}, {"c", 1.0}}},
               {"method", "nlopt_slsqp"},
               {"kind", "s_max_error"},
               {"detail", ""},
               {"size", 2e-8},
               {"tolerance", 1e-8},
               {"known", true},
               {"finding", "slsqp-roundoff-at-switch"},
               {"over_bound", ""}};
  json new_flag = flag;
  new_flag["kind"] = "end_velocity";
  new_flag["known"] = false;
  new_flag["finding"] = "";
  json over_bound = flag;  // the finding matched it, but past its bound: new
  over_bound["known"] = false;
  over_bound["finding"] = "";
  over_bound["over_bound"] = "slsqp-roundoff-at-switch";
  json manifest = {
      {"versions",
       {{"arcverify", "0.1.0"}, {"git_revision", "abc1234def56"}, {"ipopt", night.ipopt}}},
      {"grid", {{"hash", "g1"}, {"source", "g.toml"}, {"cases", 40}, {"text", "[grid]\n"}}},
      {"shard", {{"k", 1}, {"n", 1}}},
      {"jobs", 2},
      {"host", "h"},
      {"start", night.start},
      {"end", night.start},
      {"complete", true},
      {"command", "arcverify run"},
      {"methods", {"nlopt_slsqp", "closed_form"}}};
  json flags = {flag, flag, new_flag, over_bound};
  if (night.extra_new_flag) {
    json extra = new_flag;
    extra["case_id"] = "n5";
    extra["kind"] = "bound_violation";
    extra["reproduce"] = "arcverify solve --n 5 --tf 5 --phi 1 --c 1 --methods nlopt_slsqp --check";
    flags.push_back(extra);
  }
  return {{"verdict",
           night.extra_new_flag ? "FAIL: 3 new flags (2 known)" : "FAIL: 2 new flags (2 known)"},
          {"new_flags", night.extra_new_flag ? 3 : 2},
          {"known_flags", 2},
          {"results", 80},
          {"methods",
           {{"closed_form", figures(40, 40, 1e-16, 5e-6)},
            {"nlopt_slsqp", figures(40, night.slsqp_ok, 1e-12, night.slsqp_time_s)}}},
          {"flags", flags},
          {"registry",
           {{{"id", "slsqp-roundoff-at-switch"},
             {"reason", "SLSQP's round-off where the active bound switches"},
             {"matched", 2},
             {"bound", "at most 5"},
             {"allowed", 5},
             {"exceeded", 0},
             {"stale", false}}}},
          {"tolerances", {{"methods", json::object()}}},  // as a report writes it, at least
          {"manifest", manifest}};
}

// A summary in JSON as the store takes it: read, as `history add` reads summary.json.
Summary summary_from(const json& j) {
  return summary_from_json(Json::parse(j.dump()), "summary.json");
}

Summary summary_of(const Night& night) {
  return summary_from(summary_json_of(night));
}

std::string night_start(int day) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "2026-12-%02dT02:30:00Z", day);
  return buf;
}

Night night(int day) {
  Night n;
  n.start = night_start(day);
  return n;
}

long long run_count(HistoryStore& store) {
  return static_cast<long long>(store.runs().size());
}

// PRAGMA integrity_check through a connection of the test's own.
std::string integrity(const std::string& path) {
  sqlite3* db = nullptr;
  sqlite3_open(path.c_str(), &db);
  sqlite3_stmt* s = nullptr;
  sqlite3_prepare_v2(db, "PRAGMA integrity_check", -1, &s, nullptr);
  std::string out = sqlite3_step(s) == SQLITE_ROW
                        ? reinterpret_cast<const char*>(sqlite3_column_text(s, 0))
                        : "no answer";
  sqlite3_finalize(s);
  sqlite3_close(db);
  return out;
}

void raw_exec(const std::string& path, const std::string& sql) {
  sqlite3* db = nullptr;
  sqlite3_open(path.c_str(), &db);
  char* error = nullptr;
  const int rc = sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &error);
  const std::string message = error ? error : "";
  sqlite3_free(error);
  sqlite3_close(db);
  BOOST_TEST_REQUIRE(rc == SQLITE_OK, sql.substr(0, 60) << ": " << message);
}

int wait_exit(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// y with Gaussian noise of `sigma` around `level`, seeded.
std::vector<double> noisy(std::size_t count, double level, double sigma, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  std::vector<double> y;
  for (std::size_t i = 0; i < count; ++i) y.push_back(level + noise(rng));
  return y;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(store)

BOOST_AUTO_TEST_CASE(a_run_round_trips_and_is_added_once) {
  TempDir t;
  const std::string db = t.path + "/h.sqlite";
  HistoryStore store(db, HistoryStore::Open::create);
  const Summary summary = summary_of(night(1));
  const auto added = store.add_run(summary, t.path + "/run1");
  BOOST_TEST(!added.already_present);
  const RunDetail d = store.detail(added.id);
  BOOST_TEST(d.run.grid_hash == "g1");
  BOOST_TEST(d.run.revision == "abc1234def56");
  BOOST_TEST(d.run.started == night_start(1));
  BOOST_TEST(d.run.cases == 40);
  BOOST_TEST(d.run.new_flags == 2);
  BOOST_TEST(!d.run.passed());
  BOOST_TEST(d.run.versions.at("ipopt") == "3.11.9");
  BOOST_TEST(d.run.run_dir == t.path + "/run1");
  // The manifest's order, not the JSON object's alphabetical one.
  BOOST_TEST_REQUIRE(d.methods.size() == 2u);
  BOOST_TEST(d.methods[0].method == "nlopt_slsqp");
  BOOST_TEST(*d.methods[0].worst_error == 1e-12);
  BOOST_TEST(*d.methods[0].median_time_s == 1e-3);
  BOOST_TEST(*d.methods[1].worst_violation == -1e-13);
  // Flags by kind and finding: one new end_velocity, two known s_max_error and one over the
  // finding's bound.
  BOOST_TEST_REQUIRE(d.flags.size() == 3u);
  BOOST_TEST(d.flags[0].kind == "end_velocity");
  BOOST_TEST(d.flags[0].finding == "");
  BOOST_TEST(d.flags[0].count == 1);
  BOOST_TEST(d.flags[1].finding == "slsqp-roundoff-at-switch");
  BOOST_TEST(!d.flags[1].over_bound);
  BOOST_TEST(d.flags[1].count == 2);
  BOOST_TEST(d.flags[2].finding == "slsqp-roundoff-at-switch");
  BOOST_TEST(d.flags[2].over_bound);
  BOOST_TEST(d.flags[2].count == 1);
  BOOST_TEST_REQUIRE(d.findings.size() == 1u);
  BOOST_TEST(d.findings[0].allowed == 5);
  BOOST_TEST(store.summary(added.id) == summary_json(summary));
  // The same directory and start time again: the stored run, not a second one.
  const auto again = store.add_run(summary, t.path + "/run1");
  BOOST_TEST(again.already_present);
  BOOST_TEST(again.id == added.id);
  BOOST_TEST(run_count(store) == 1);
}

BOOST_AUTO_TEST_CASE(a_summary_without_a_field_is_refused_naming_it_and_nothing_is_stored) {
  TempDir t;
  HistoryStore store(t.path + "/h.sqlite", HistoryStore::Open::create);
  json summary = summary_json_of(night(1));
  summary["manifest"]["grid"].erase("hash");
  try {
    store.add_run(summary_from(summary), t.path);
    BOOST_FAIL("a summary without manifest.grid.hash was stored");
  } catch (const InvalidInput& e) {
    BOOST_TEST(std::string(e.what()) ==
               "summary.json: key 'manifest.grid.hash' missing: must be a string");
  }
  summary = summary_json_of(night(1));
  summary["methods"]["closed_form"]["ok"] = "forty";
  try {
    store.add_run(summary_from(summary), t.path);
    BOOST_FAIL("a summary with ok = \"forty\" was stored");
  } catch (const InvalidInput& e) {
    BOOST_TEST(std::string(e.what()) ==
               "summary.json: key 'methods.closed_form.ok' of another type: must be an integer");
  }
  BOOST_TEST(run_count(store) == 0);
}

BOOST_AUTO_TEST_CASE(a_schema_1_store_is_migrated_and_keeps_its_runs) {
  TempDir t;
  const std::string db = t.path + "/h.sqlite";
  migrate_store(db, 1);
  BOOST_TEST(store_schema_version(db) == 1);
  // A run as a schema-1 arcverify stored it: no summary column yet.
  raw_exec(db,
           "INSERT INTO runs VALUES(1, '2026-11-30T03:00:00Z', '/old', '2026-11-30T02:30:00Z', "
           "'2026-11-30T02:31:00Z', 'h', 'old0000', '0.1.0', 'g1', 'g.toml', 'arcverify run', 40, "
           "80, 1, 'PASS: no new flags', 0, 0, '{}');"
           "INSERT INTO method_figures VALUES(1, 0, 'nlopt_slsqp', 40, 40, 1e-12, 1e-13, 0, 1e-3, "
           "0.04, 0, 0, 1e-8, 1e-9);");
  HistoryStore store(db);
  BOOST_TEST(store_schema_version(db) == latest_schema);
  BOOST_TEST(run_count(store) == 1);
  BOOST_TEST(*store.detail(1).methods.at(0).median_time_s == 1e-3);
  try {
    store.summary(1);
    BOOST_FAIL("a schema-1 run gave a summary");
  } catch (const InvalidInput& e) {
    BOOST_TEST(std::string(e.what()).find("schema 1") != std::string::npos, e.what());
  }
  store.add_run(summary_of(night(1)), t.path + "/new");
  BOOST_TEST(run_count(store) == 2);
}

BOOST_AUTO_TEST_CASE(what_is_not_a_store_of_this_schema_is_refused) {
  TempDir t;
  const std::string newer = t.path + "/newer.sqlite";
  raw_exec(newer, "PRAGMA user_version = 99");
  try {
    HistoryStore s(newer);
    BOOST_FAIL("a schema-99 store was opened");
  } catch (const InvalidInput& e) {
    BOOST_TEST(std::string(e.what()).find("history store of schema 99; this arcverify knows "
                                          "schemas up to " +
                                          std::to_string(latest_schema)) != std::string::npos,
               e.what());
  }
  const std::string text = t.path + "/notes.txt";
  std::ofstream(text) << "not a database, but long enough to have a header of sorts......\n";
  BOOST_CHECK_THROW(HistoryStore s(text), InvalidInput);
  const std::string foreign = t.path + "/foreign.sqlite";
  raw_exec(foreign, "CREATE TABLE customers(name TEXT)");
  BOOST_CHECK_THROW(HistoryStore s(foreign), InvalidInput);
  BOOST_CHECK_THROW(HistoryStore s(t.path + "/absent.sqlite"), InvalidInput);
  BOOST_TEST(!fs::exists(t.path + "/absent.sqlite"));  // reading never creates one
  BOOST_CHECK_THROW(HistoryStore s(t.path, HistoryStore::Open::create), InvalidInput);
}

BOOST_AUTO_TEST_CASE(a_killed_add_leaves_the_store_as_it_was) {
  TempDir t;
  const std::string db = t.path + "/h.sqlite";
  {
    HistoryStore store(db, HistoryStore::Open::create);
    store.add_run(summary_of(night(1)), t.path + "/run1");
  }
  // The child dies by SIGKILL inside its transaction, after the run's first row is written.
  const pid_t pid = fork();
  if (pid == 0) {
    try {
      HistoryStore store(db);
      store.add_run(summary_of(night(2)), t.path + "/run2", [] { raise(SIGKILL); });
    } catch (...) {
    }
    _exit(0);
  }
  BOOST_TEST_REQUIRE(wait_exit(pid) == 128 + SIGKILL);
  BOOST_TEST(integrity(db) == "ok");
  HistoryStore store(db);
  BOOST_TEST(run_count(store) == 1);
  // The next add lands whole: no lock or half row was left behind.
  const auto added = store.add_run(summary_of(night(2)), t.path + "/run2");
  BOOST_TEST(!added.already_present);
  BOOST_TEST(store.detail(added.id).methods.size() == 2u);
  BOOST_TEST(run_count(store) == 2);
}

BOOST_AUTO_TEST_CASE(two_writers_at_once_both_land) {
  TempDir t;
  const std::string db = t.path + "/h.sqlite";
  { HistoryStore create(db, HistoryStore::Open::create); }
  constexpr int per_writer = 15;
  std::vector<pid_t> writers;
  for (int w = 0; w < 2; ++w) {
    const pid_t pid = fork();
    if (pid == 0) {
      try {
        HistoryStore store(db);
        for (int i = 0; i < per_writer; ++i) {
          store.add_run(summary_of(night(1 + i)),
                        t.path + "/writer" + std::to_string(w) + "/run" + std::to_string(i));
        }
      } catch (const std::exception& e) {
        std::fprintf(stderr, "writer %d: %s\n", w, e.what());
        _exit(1);
      }
      _exit(0);
    }
    writers.push_back(pid);
  }
  for (const pid_t pid : writers) BOOST_TEST(wait_exit(pid) == 0);
  HistoryStore store(db);
  BOOST_TEST(run_count(store) == 2 * per_writer);
  BOOST_TEST(integrity(db) == "ok");
}

// Another process holds the write lock for 0.7 s; `arcverify history add` started meanwhile
// must wait (the busy timeout) and land, not fail with "database is locked". (SQLite
// connections must not cross fork(): each process here opens its own after forking.)
BOOST_AUTO_TEST_CASE(a_writer_waits_for_a_held_lock_instead_of_failing) {
  TempDir t;
  const std::string db = t.path + "/h.sqlite";
  { HistoryStore create(db, HistoryStore::Open::create); }
  fs::create_directories(t.path + "/run1");
  std::ofstream(t.path + "/run1/summary.json") << summary_json_of(night(1)).dump();
  const std::string locked = t.path + "/locked";
  const pid_t holder = fork();
  if (holder == 0) {
    sqlite3* h = nullptr;
    sqlite3_open(db.c_str(), &h);
    if (sqlite3_exec(h, "BEGIN IMMEDIATE", nullptr, nullptr, nullptr) != SQLITE_OK) _exit(1);
    std::ofstream(locked) << "held";
    std::this_thread::sleep_for(std::chrono::milliseconds(700));
    sqlite3_exec(h, "COMMIT", nullptr, nullptr, nullptr);
    sqlite3_close(h);
    _exit(0);
  }
  while (!fs::exists(locked)) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  const auto start = std::chrono::steady_clock::now();
  const auto r = run_arcverify("history add " + t.path + "/run1 --db " + db);
  const double waited =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  BOOST_TEST(r.exit_code == 0, r.out << r.err);
  BOOST_TEST(r.out.find("as run 1") != std::string::npos, r.out);
  BOOST_TEST(waited >= 0.5, "landed after " << waited << " s: it did not wait for the lock");
  BOOST_TEST(wait_exit(holder) == 0);
  HistoryStore store(db);
  BOOST_TEST(run_count(store) == 1);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(steps)

// On a noiseless series of 5 points the penalty is min_step: the latest night alone starts a
// step when it moves by more than min_step and not when it moves by less.
BOOST_AUTO_TEST_CASE(the_latest_night_starts_a_step_just_past_min_step_not_inside) {
  const StepRules rules{1.0};
  const auto past = fit_segments({0, 0, 0, 0, 1.001}, rules);
  BOOST_TEST_REQUIRE(past.size() == 2u);
  BOOST_TEST(past[1].first == 4u);
  BOOST_TEST(past[1].level == 1.001);
  BOOST_TEST(fit_segments({0, 0, 0, 0, 0.999}, rules).size() == 1u);
  // Two nights at +0.6: each alone is inside min_step, together they would pay the penalty,
  // but the step is still smaller than min_step: merged.
  BOOST_TEST(fit_segments({0, 0, 0, 0.6, 0.6}, rules).size() == 1u);
}

BOOST_AUTO_TEST_CASE(one_noisy_night_in_the_middle_is_never_a_step) {
  const StepRules rules{1.0};
  BOOST_TEST(fit_segments({0, 0, 0, 50, 0, 0, 0}, rules).size() == 1u);
  BOOST_TEST(fit_segments({0, 0, 50, 0, 0, 50, 0, 0}, rules).size() == 1u);
  // Two nights at the new level in the middle are a step there, and one back.
  const auto two = fit_segments({0, 0, 0, 50, 50, 0, 0}, rules);
  BOOST_TEST_REQUIRE(two.size() == 3u);
  BOOST_TEST(two[1].first == 3u);
  BOOST_TEST(two[1].last == 4u);
}

BOOST_AUTO_TEST_CASE(a_persisting_step_is_found_where_it_starts_among_noise) {
  std::vector<double> y = noisy(20, 0.0, 0.1, 1);
  const auto after = noisy(10, 2.0, 0.1, 2);
  y.insert(y.end(), after.begin(), after.end());
  const auto s = fit_segments(y, {0.5});
  BOOST_TEST_REQUIRE(s.size() == 2u);
  BOOST_TEST(s[1].first == 20u);
  BOOST_TEST(std::abs(s[0].level - 0.0) < 0.1);  // the median of 20 draws of N(0, 0.1)
  BOOST_TEST(std::abs(s[1].level - 2.0) < 0.1);
}

BOOST_AUTO_TEST_CASE(noise_raises_the_penalty_above_min_step) {
  // sigma 0.5: the estimate is within 15 % of it over 400 points...
  const double sigma = noise_estimate(noisy(400, 0.0, 0.5, 3));
  BOOST_TEST(std::abs(sigma - 0.5) < 0.075, "estimate " << sigma);
  // ...and a latest night 1.2 above a series that noisy is no step (the penalty is about 4
  // sigma = 2), while the same jump on a quiet series is (past min_step 1).
  std::vector<double> loud = noisy(100, 0.0, 0.5, 4), quiet(100, 0.0);
  loud.push_back(1.2);
  quiet.push_back(1.2);
  BOOST_TEST(fit_segments(loud, {1.0}).size() == 1u);
  BOOST_TEST(fit_segments(quiet, {1.0}).size() == 2u);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(trend)

// Five nights: nlopt_slsqp loses 2 of 40 cases from night 3 on (a 5-point ok-rate step, a
// regression, not started by the latest run); Ipopt's library changes at night 4; night 5
// makes nlopt_slsqp 3x slower (a tentative regression step the latest run starts).
BOOST_AUTO_TEST_CASE(steps_regressions_and_library_changes_are_marked) {
  TempDir t;
  HistoryStore store(t.path + "/h.sqlite", HistoryStore::Open::create);
  for (int day = 1; day <= 5; ++day) {
    Night n = night(day);
    if (day >= 3) n.slsqp_ok = 38;
    if (day >= 4) n.ipopt = "3.14.4";
    if (day == 5) n.slsqp_time_s = 3e-3;
    store.add_run(summary_of(n), t.path + "/run" + std::to_string(day));
  }
  const Trend trend = build_trend(store, "", 0);
  BOOST_TEST(trend.runs.size() == 5u);
  BOOST_TEST(trend.grid_hash == "g1");
  BOOST_TEST_REQUIRE(trend.version_changes.size() == 1u);
  BOOST_TEST(trend.version_changes[0].run == 3u);
  BOOST_TEST(trend.version_changes[0].before == "3.11.9");
  BOOST_TEST(trend.version_changes[0].after == "3.14.4");
  std::size_t steps = 0;
  for (const auto& s : trend.series) {
    steps += s.steps.size();
    if (s.method == "nlopt_slsqp" && s.figure == Figure::ok_rate) {
      BOOST_TEST_REQUIRE(s.steps.size() == 1u);
      BOOST_TEST(s.steps[0].run == 2u);
      BOOST_TEST(s.steps[0].before == 1.0);
      BOOST_TEST(s.steps[0].after == 0.95);
      BOOST_TEST(s.steps[0].regression);
      BOOST_TEST(!s.steps[0].tentative);
    }
    if (s.method == "nlopt_slsqp" && s.figure == Figure::median_time) {
      BOOST_TEST_REQUIRE(s.steps.size() == 1u);
      BOOST_TEST(s.steps[0].run == 4u);
      BOOST_TEST(s.steps[0].tentative);
      BOOST_TEST(std::abs(s.steps[0].after - 3e-3) < 1e-15);
    }
  }
  BOOST_TEST(steps == 2u);
  BOOST_TEST(trend.latest_regressions == std::vector<std::string>{"nlopt_slsqp median_time_s"});
  // --last 3: nights 3 to 5; the ok-rate step is outside, the slowdown is not. --last 2: one
  // night at the old level is no level, so no step yet.
  const Trend last = build_trend(store, "g1", 3);
  BOOST_TEST(last.runs.size() == 3u);
  BOOST_TEST(last.latest_regressions == trend.latest_regressions);
  BOOST_TEST(build_trend(store, "g1", 2).latest_regressions.empty());
  BOOST_CHECK_THROW(build_trend(store, "nope", 0), InvalidInput);
}

BOOST_AUTO_TEST_SUITE_END()

// `history compare` on planted pairs of nights (docs/design.md §7), each against what was planted.
BOOST_AUTO_TEST_SUITE(compare)

struct Pair {
  TempDir t;
  std::string db = t.path + "/h.sqlite";
  RunComparison c;
  Pair(const Night& a, const Night& b) {
    HistoryStore store(db, HistoryStore::Open::create);
    const long long ia = store.add_run(summary_of(a), t.path + "/a").id;
    const long long ib = store.add_run(summary_of(b), t.path + "/b").id;
    c = compare_runs(store, ia, ib);
  }
  const FigureChange& figure(const std::string& method, Figure f) const {
    for (const auto& x : c.figures)
      if (x.method == method && x.figure == f) return x;
    BOOST_FAIL("no figure " << method << " " << rule_of(f).name);
    return c.figures.front();
  }
};

// Night 2 loses 10 of nlopt_slsqp's 40 cases (ok rate 100 % -> 75 %) and gains a new flag of a
// kind night 1 did not have: both are named, and the command exits 1 with both in its verdict.
BOOST_AUTO_TEST_CASE(a_regression_and_a_new_flag_are_named_and_exit_1) {
  Night b = night(2);
  b.slsqp_ok = 30;
  b.extra_new_flag = true;
  const Pair p(night(1), b);
  BOOST_TEST_REQUIRE(p.c.appeared.size() == 1u);
  const auto& f = p.c.appeared[0];
  BOOST_TEST(f.method == "nlopt_slsqp");
  BOOST_TEST(f.kind == "bound_violation");
  BOOST_TEST(f.finding.empty());
  BOOST_TEST(f.count == 1);
  BOOST_TEST(f.case_id == "n5");
  BOOST_TEST(p.c.disappeared.empty());
  BOOST_TEST(p.c.new_flags == std::vector<std::string>{"nlopt_slsqp bound_violation"});
  BOOST_TEST(p.c.regressions == std::vector<std::string>{"nlopt_slsqp ok_rate"});
  const auto& ok = p.figure("nlopt_slsqp", Figure::ok_rate);
  BOOST_TEST(*ok.a == 1.0);
  BOOST_TEST(*ok.b == 0.75);
  BOOST_TEST(ok.regression);
  BOOST_TEST(ok.change_text() == "-25.00 pp");
  BOOST_TEST(!p.figure("closed_form", Figure::ok_rate).step);
  BOOST_TEST(p.c.verdict().rfind("COMPARE WORSE", 0) == 0, p.c.verdict());
  const auto r = run_arcverify("history compare --db " + p.db + " 1 latest");
  BOOST_TEST(r.exit_code == 1, r.out << r.err);
  BOOST_TEST(r.out.find("bound_violation") != std::string::npos, r.out);
  BOOST_TEST(r.out.find("reproduce: arcverify solve --n 5") != std::string::npos, r.out);
  const auto j = run_arcverify("history compare --db " + p.db + " latest~1 latest --format json");
  BOOST_TEST(j.exit_code == 1, j.err);
  const auto parsed = json::parse(j.out);
  BOOST_TEST(parsed["appeared"][0]["kind"] == "bound_violation");
  BOOST_TEST(parsed["regressions"][0] == "nlopt_slsqp ok_rate");
  BOOST_TEST(parsed["worse"] == true);
}

// The same pair the other way round is a recovery: the flag disappeared, the ok rate's step is an
// improvement, and nothing is worse (exit 0).
BOOST_AUTO_TEST_CASE(a_recovery_is_a_step_and_no_regression) {
  Night a = night(1);
  a.slsqp_ok = 30;
  a.extra_new_flag = true;
  const Pair p(a, night(2));
  BOOST_TEST(p.c.appeared.empty());
  BOOST_TEST_REQUIRE(p.c.disappeared.size() == 1u);
  BOOST_TEST(p.c.disappeared[0].kind == "bound_violation");
  const auto& ok = p.figure("nlopt_slsqp", Figure::ok_rate);
  BOOST_TEST(ok.step);
  BOOST_TEST(!ok.regression);
  BOOST_TEST(!p.c.worse());
  BOOST_TEST(p.c.verdict().rfind("COMPARE OK", 0) == 0, p.c.verdict());
  BOOST_TEST(run_arcverify("history compare --db " + p.db + " 1 2").exit_code == 0);
}

// Ipopt 3.11.9 -> 3.14.4 and nothing else: a library difference, no step, exit 0.
BOOST_AUTO_TEST_CASE(a_library_change_is_named_and_is_not_worse) {
  Night b = night(2);
  b.ipopt = "3.14.4";
  const Pair p(night(1), b);
  BOOST_TEST_REQUIRE(p.c.versions.size() == 1u);
  BOOST_TEST(p.c.versions[0].name == "ipopt");
  BOOST_TEST(p.c.versions[0].a == "3.11.9");
  BOOST_TEST(p.c.versions[0].b == "3.14.4");
  BOOST_TEST(!p.c.worse());
  const auto r = run_arcverify("history compare --db " + p.db + " 1 2");
  BOOST_TEST(r.exit_code == 0, r.err);
  BOOST_TEST(r.out.find("ipopt            3.11.9 -> 3.14.4") != std::string::npos, r.out);
}

// Two nights with the same figures, flags and versions: SAME, no step anywhere.
BOOST_AUTO_TEST_CASE(identical_runs_are_the_same) {
  const Pair p(night(1), night(2));
  BOOST_TEST(p.c.appeared.empty());
  BOOST_TEST(p.c.disappeared.empty());
  BOOST_TEST(p.c.versions.empty());
  for (const auto& f : p.c.figures) BOOST_TEST(!f.step, f.method << " " << rule_of(f.figure).name);
  BOOST_TEST(p.c.verdict().rfind("COMPARE SAME", 0) == 0, p.c.verdict());
}

// The pair's step rule at its boundary: median time's smallest step is a factor of 2. Twice as
// slow is a regression; 1.9 times is not a step.
BOOST_AUTO_TEST_CASE(the_step_rule_on_a_pair_fires_at_its_smallest_step_not_below) {
  for (const double factor : {2.0, 1.9}) {
    Night b = night(2);
    b.slsqp_time_s = 1e-3 * factor;
    const Pair p(night(1), b);
    const auto& t = p.figure("nlopt_slsqp", Figure::median_time);
    BOOST_TEST(t.step == (factor >= 2.0), "factor " << factor);
    BOOST_TEST(t.regression == (factor >= 2.0), "factor " << factor);
    BOOST_TEST(std::abs(*t.change() - factor) < 1e-12, "factor " << factor);
  }
}

// A hunt's best badness on a pair (design.md §7): its smallest step is 1 on its own scale,
// higher is worse, values below -2 are alike. +1.0 is a regression step, +0.9 is none; -5 to -3
// is none (both at the floor), -3 to -1 is one (from the floor). A sweep's runs have no row.
BOOST_AUTO_TEST_CASE(a_hunts_best_badness_steps_at_1_higher_worse_and_alike_below_minus_2) {
  struct Badness {
    double a, b;
    bool step;
  };
  for (const Badness c : {Badness{0.2, 1.2, true}, Badness{0.2, 1.1, false},
                          Badness{-5.0, -3.0, false}, Badness{-3.0, -1.0, true}}) {
    RunDetail a, b;
    a.run.id = 1;
    b.run.id = 2;
    MethodFigures m;
    m.method = "p";
    m.evaluations = 10;
    m.best_badness = c.a;
    a.methods = {m};
    m.best_badness = c.b;
    b.methods = {m};
    const auto cmp = compare_runs(a, Summary{}, b, Summary{});
    const auto f = std::find_if(cmp.figures.begin(), cmp.figures.end(), [](const FigureChange& x) {
      return x.figure == Figure::best_badness;
    });
    BOOST_TEST_REQUIRE((f != cmp.figures.end()), c.a << " to " << c.b);
    BOOST_TEST(f->step == c.step, c.a << " to " << c.b);
    BOOST_TEST(f->regression == c.step, c.a << " to " << c.b);
    BOOST_TEST(std::abs(*f->change() - (c.b - c.a)) < 1e-12);
  }
  RunDetail a, b;
  MethodFigures sweep;
  sweep.method = "closed_form";
  a.methods = b.methods = {sweep};
  for (const auto& f : compare_runs(a, Summary{}, b, Summary{}).figures)
    BOOST_TEST((f.figure != Figure::best_badness), "a sweep's pair has a best badness row");
}

BOOST_AUTO_TEST_CASE(bad_runs_are_refused_with_exit_2) {
  TempDir t;
  const std::string db = t.path + "/h.sqlite";
  {
    HistoryStore store(db, HistoryStore::Open::create);
    store.add_run(summary_of(night(1)), t.path + "/r1");
    store.add_run(summary_of(night(2)), t.path + "/r2");
    json other = summary_json_of(night(3));
    other["manifest"]["grid"]["hash"] = "g2";
    store.add_run(summary_from(other), t.path + "/r3");
    BOOST_TEST(resolve_run(store, "latest") == 3);
    BOOST_TEST(resolve_run(store, "latest~0") == 3);
  }
  struct Case {
    std::string args, message;
  };
  for (const auto& c :
       std::vector<Case>{{"1 latest~1", "the latest run's grid has 1 runs, so at most latest~0"},
                         {"1 abc", "run 'abc': must be a run id"},
                         {"1 latest~", "run 'latest~': must be a run id"},
                         {"1 9", "run 9: no such run"},
                         {"1 3", "are of different grids (g1, g2)"},
                         {"1 2 --format xml", "--format xml: must be text or json"}}) {
    const auto r = run_arcverify("history compare --db " + db + " " + c.args);
    BOOST_TEST(r.exit_code == 2, c.args << ": " << r.err);
    BOOST_TEST(r.err.find(c.message) != std::string::npos, c.args << ": " << r.err);
  }
}

BOOST_AUTO_TEST_SUITE_END()

// `history publish` (docs/design.md §7) over planted nights: night 3 loses 10 of nlopt_slsqp's
// 40 cases and gains a new flag; night 4 confirms the level later.
BOOST_AUTO_TEST_SUITE(publish)

// Every href and src of every page names a file of the site (relative, nothing fetched).
void every_link_resolves(const std::string& site) {
  const std::regex link(R"re((href|src)="([^"#]*)(#[^"]*)?")re");
  std::size_t pages = 0, links = 0;
  for (const auto& e : fs::recursive_directory_iterator(site)) {
    if (e.path().extension() != ".html") continue;
    ++pages;
    const std::string html = slurp(e.path().string());
    for (std::sregex_iterator m(html.begin(), html.end(), link), end; m != end; ++m) {
      const std::string target = (*m)[2];
      if (target.empty()) continue;  // an in-page anchor
      ++links;
      BOOST_TEST(target.find(':') == std::string::npos, e.path() << ": " << target);
      BOOST_TEST(fs::is_regular_file(e.path().parent_path() / target), e.path() << ": " << target);
    }
  }
  BOOST_TEST(pages > 0u);
  BOOST_TEST(links > pages);
}

BOOST_AUTO_TEST_CASE(the_site_shows_the_regression_and_republishing_rewrites_only_what_changed) {
  TempDir t;
  const std::string db = t.path + "/h.sqlite", site = t.path + "/site";
  HistoryStore store(db, HistoryStore::Open::create);
  for (int day = 1; day <= 3; ++day) {
    Night n = night(day);
    if (day == 3) n.slsqp_ok = 30, n.extra_new_flag = true;
    store.add_run(summary_of(n), t.path + "/run" + std::to_string(day));
  }
  const auto first = run_arcverify("history publish --db " + db + " --out " + site);
  BOOST_TEST(first.exit_code == 1, first.out << first.err);  // night 3 starts a regression step
  BOOST_TEST(first.out.find("g1 nlopt_slsqp ok_rate") != std::string::npos, first.out);
  const std::string index = slurp(site + "/index.html");
  BOOST_TEST(index.find("TREND REGRESSION") != std::string::npos);
  BOOST_TEST(index.find("nlopt_slsqp ok_rate at run 3") != std::string::npos);
  BOOST_TEST(occurrences(index, "<svg") == 1u);
  const std::string run3 = slurp(site + "/runs/3.html");
  BOOST_TEST(run3.find("bound_violation") != std::string::npos);
  BOOST_TEST(run3.find("arcverify solve --n 5 --tf 5") != std::string::npos);
  BOOST_TEST(run3.find("href=\"../compare/2-3.html\"") != std::string::npos);
  BOOST_TEST(run3.find("href=\"../compare/1-3.html\"") != std::string::npos);
  const std::string cmp = slurp(site + "/compare/2-3.html");
  BOOST_TEST(cmp.find("COMPARE WORSE") != std::string::npos);
  // The section (the last mention; the contents list the headings first) names the new kind.
  const auto appeared = cmp.rfind("Flags that appeared in B");
  BOOST_TEST(cmp.find("bound_violation", appeared) < cmp.rfind("Flags that disappeared"));
  // The feed: the step, then run 3's new flags (its predecessor had none of that kind), linking
  // the comparison that names them.
  const std::string feed = slurp(site + "/regressions.xml");
  BOOST_TEST(occurrences(feed, "<entry>") == 2u);
  const auto step = feed.find("<id>urn:arcverify:regression:g1:nlopt_slsqp:ok_rate:run-3</id>");
  const auto flags =
      feed.find("<id>urn:arcverify:new-flags:g1:nlopt_slsqp:bound_violation:run-3</id>");
  BOOST_TEST(step < flags);
  BOOST_TEST(flags != std::string::npos);
  BOOST_TEST(feed.find("href=\"compare/2-3.html\"", flags) != std::string::npos);
  BOOST_TEST(feed.find("arcverify solve --n 5 --tf 5", flags) != std::string::npos);
  const auto j = json::parse(slurp(site + "/index.json"));
  BOOST_TEST(j["series"][0]["runs"].size() == 3u);
  BOOST_TEST(j["regressions"].size() == 2u);
  BOOST_TEST(j["regressions"][1]["type"] == "new_flags");
  BOOST_TEST(j["regressions"][1]["count"] == 1);
  every_link_resolves(site);

  // The same store again: nothing written. A fourth night: only what it changes.
  const auto again = run_arcverify("history publish --db " + db + " --out " + site);
  BOOST_TEST(again.out.find("0 files written") != std::string::npos, again.out);
  // A page lost (as by a publish killed before it was written): the next publish writes it alone.
  fs::remove(site + "/runs/2.html");
  const auto mended = run_arcverify("history publish --db " + db + " --out " + site);
  BOOST_TEST(mended.out.find(" 1 files written, 9 unchanged") != std::string::npos, mended.out);
  BOOST_TEST(fs::is_regular_file(site + "/runs/2.html"));
  const auto run1_time = fs::last_write_time(site + "/runs/1.html");
  Night n4 = night(4);
  n4.slsqp_ok = 30, n4.extra_new_flag = true;
  store.add_run(summary_of(n4), t.path + "/run4");
  reports::SiteOptions o;
  o.db = db;
  o.out_dir = site;
  const auto outcome = reports::publish_site(o);
  // index.html, index.json, regressions.xml (its step no longer tentative), the series page,
  // runs/4.html, compare/3-4.html and compare/1-4.html; every other page as it was.
  BOOST_TEST(outcome.written == 7);
  BOOST_TEST(outcome.unchanged == 6);
  BOOST_TEST((fs::last_write_time(site + "/runs/1.html") == run1_time));
  BOOST_TEST(outcome.latest_regressions.empty());
  // Night 4 has as many new bound_violation flags as night 3, not more: no entry of its own.
  BOOST_TEST(occurrences(slurp(site + "/regressions.xml"), "<entry>") == 2u);
  every_link_resolves(site);
}

BOOST_AUTO_TEST_CASE(publish_refuses_bad_input_with_exit_2_and_writes_nothing) {
  TempDir t;
  const std::string db = t.path + "/h.sqlite", site = t.path + "/site";
  HistoryStore store(db, HistoryStore::Open::create);
  store.add_run(summary_of(night(1)), t.path + "/run1");
  struct Case {
    std::string args, message;
  };
  for (const auto& c : std::vector<Case>{{"--compare 1-9", "--compare 1-9: run 9: no such run"},
                                         {"--compare 1:2", "--compare 1:2: must be A-B"},
                                         {"--runs-root " + t.path + "/none", "not a directory"}}) {
    const auto r = run_arcverify("history publish --db " + db + " --out " + site + " " + c.args);
    BOOST_TEST(r.exit_code == 2, c.args << ": " << r.err);
    BOOST_TEST(r.err.find(c.message) != std::string::npos, c.args << ": " << r.err);
    BOOST_TEST(!fs::exists(site), c.args);
  }
}

// `-- --site DIR` on the command line: keep the thousand-run site there (tests/browser/site.py).
std::string site_argument(const std::string& fallback) {
  const auto& suite = boost::unit_test::framework::master_test_suite();
  for (int i = 1; i + 1 < suite.argc; ++i)
    if (std::string(suite.argv[i]) == "--site") return suite.argv[i + 1];
  return fallback;
}

// A store of 1,000 runs over three series, added in process from generated summaries (a run
// an hour; series g2 loses 10 of nlopt_slsqp's cases from its 200th run on), then published:
// every run has its page and its comparison with its predecessor, the feed has the one planted
// regression. The publish's time is printed (docs/performance.md), not asserted.
BOOST_AUTO_TEST_CASE(a_thousand_runs_over_three_series_publish) {
  TempDir t;
  const std::string db = t.path + "/h.sqlite", site = site_argument(t.path + "/site");
  fs::remove_all(site);
  const long long count = argument("--count", 1000);
  {
    HistoryStore store(db, HistoryStore::Open::create);
    for (long long i = 0; i < count; ++i) {
      char start[32];
      const std::time_t when = 1'798'761'600 + i * 3600;  // 2027-01-01 onwards, an hour apart
      std::tm tm{};
      gmtime_r(&when, &tm);
      std::strftime(start, sizeof start, "%Y-%m-%dT%H:%M:%SZ", &tm);
      Night n;
      n.start = start;
      const std::string grid = std::array<const char*, 3>{"g1", "g2", "g3"}[i % 3];
      if (grid == "g2" && i / 3 >= 200) n.slsqp_ok = 30;
      json j = summary_json_of(n);
      j["manifest"]["grid"]["hash"] = grid;
      store.add_run(summary_from(j), t.path + "/run" + std::to_string(i));
    }
  }
  const auto t0 = std::chrono::steady_clock::now();
  reports::SiteOptions o;
  o.db = db;
  o.out_dir = site;
  const auto outcome = reports::publish_site(o);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "publish of " << count << " runs over 3 series: " << seconds << " s, "
            << outcome.written << " files\n";
  BOOST_TEST(outcome.runs == count);
  BOOST_TEST(outcome.series == 3);
  BOOST_TEST(outcome.regressions == 1);
  // Per run its page, per run but a series' first its comparison with its predecessor and (but
  // the second) with the first; per series its page; index.html, index.json, regressions.xml.
  BOOST_TEST(outcome.written == count + (count - 3) + (count - 6) + 3 + 3);
  BOOST_TEST(fs::is_regular_file(site + "/compare/" + std::to_string(count - 3) + "-" +
                                 std::to_string(count) + ".html"));
  BOOST_TEST(occurrences(slurp(site + "/regressions.xml"), "<entry>") == 1u);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(command_line)

BOOST_AUTO_TEST_CASE(history_commands_refuse_bad_input_with_exit_2_and_write_nothing) {
  TempDir t;
  const std::string db = t.path + "/h.sqlite";
  struct Case {
    std::string args, message;
  };
  const std::vector<Case> cases = {
      {"history add " + t.path + "/none --db " + db, "none/summary.json"},
      {"history list --db " + db, "no history store there"},
      {"history report --db " + db + " --out " + t.path + "/trend", "no history store there"},
      {"history show 1 --db " + t.path, "a directory, not a history store file"},
      {"run --history " + t.path + "/no/such/dir/h.sqlite --out " + t.path + "/run",
       "cannot open the history store"},
      {"report " + t.path + " --baseline-db " + db, "--baseline-db and --baseline-run go together"},
  };
  for (const auto& c : cases) {
    const auto r = run_arcverify(c.args);
    BOOST_TEST(r.exit_code == 2, c.args << ": " << r.err);
    BOOST_TEST(r.err.find(c.message) != std::string::npos, c.args << ": " << r.err);
  }
  BOOST_TEST(!fs::exists(db));
  BOOST_TEST(!fs::exists(t.path + "/run"));
  BOOST_TEST(!fs::exists(t.path + "/trend"));
  // With a store: an unknown run, a bad --last, a bad --baseline-run.
  HistoryStore(db, HistoryStore::Open::create).add_run(summary_of(night(1)), t.path + "/r");
  for (const auto& c : std::vector<Case>{
           {"history show 7 --db " + db, "run 7: no such run"},
           {"history list --db " + db + " --last -1", "--last -1: must be a positive count"},
           {"report " + t.path + " --baseline-db " + db + " --baseline-run abc",
            "--baseline-run abc: must be a run id"}}) {
    const auto r = run_arcverify(c.args);
    BOOST_TEST(r.exit_code == 2, c.args << ": " << r.err);
    BOOST_TEST(r.err.find(c.message) != std::string::npos, c.args << ": " << r.err);
  }
}

// A library version (from a manifest: data, not code) that tries to break out of gnuplot's
// string and run a command, and one with a newline, must stay text.
BOOST_AUTO_TEST_CASE(what_a_manifest_says_never_reaches_gnuplot_as_a_command) {
  TempDir t;
  const std::string db = t.path + "/h.sqlite";
  const std::string planted = t.path + "/planted";
  HistoryStore store(db, HistoryStore::Open::create);
  for (int day = 1; day <= 3; ++day) {
    Night n = night(day);
    if (day == 2) n.ipopt = "x' ; system('touch " + planted + "') ; '`touch " + planted + "`";
    if (day == 3) n.ipopt = "3.14\nset output '" + planted + "'";
    store.add_run(summary_of(n), t.path + "/run" + std::to_string(day));
  }
  const auto r = run_arcverify("history report --db " + db + " --out " + t.path + "/trend");
  BOOST_TEST(r.exit_code == 0, r.out << r.err);
  BOOST_TEST(!fs::exists(planted));
  BOOST_TEST(r.err.find("without plots") == std::string::npos, r.err);
  const std::string html = slurp(t.path + "/trend/trend.html");
  BOOST_TEST(occurrences(html, "<svg") >= 4u);
  // The text is shown as text, in the runs table and on the plots' axis.
  BOOST_TEST(occurrences(html, "system('touch " + planted + "')") >= 2u);
}

BOOST_AUTO_TEST_SUITE_END()

// A figure over no data is none: a night whose nlopt_slsqp had no ok result has no worst error
// or violation in the trend (no point, "–" in trend.md), whether its summary.json says null
// (written since) or 0 (written before); the ok rate is a real 0.
BOOST_AUTO_TEST_CASE(a_night_without_ok_results_has_no_error_figures) {
  TempDir t;
  HistoryStore store(t.path + "/h.sqlite", HistoryStore::Open::create);
  for (int day = 1; day <= 3; ++day) {
    Night n = night(day);
    if (day >= 2) n.slsqp_ok = 0;
    json summary = summary_json_of(n);
    if (day == 3) summary["methods"]["nlopt_slsqp"]["worst_error"] = nullptr;
    store.add_run(summary_from(summary), t.path + "/run" + std::to_string(day));
  }
  const Trend trend = build_trend(store, "", 0);
  std::size_t seen = 0;
  for (const auto& s : trend.series) {
    if (s.method != "nlopt_slsqp") continue;
    BOOST_TEST_REQUIRE(s.values.size() == 3u);
    if (s.figure == Figure::worst_error || s.figure == Figure::worst_violation) {
      ++seen;
      BOOST_TEST(s.values[0].has_value());
      BOOST_TEST(!s.values[1].has_value());
      BOOST_TEST(!s.values[2].has_value());
    }
    if (s.figure == Figure::ok_rate) BOOST_TEST(*s.values[1] == 0.0);
  }
  BOOST_TEST(seen == 2u);
}

// The mutation score, a run figure (the nightly recipe records it weekly with `history figure`):
// stored by run, replaced when recorded again, refused for a run that is not there; absent from
// the trend until one is recorded; a drop the latest run starts is a regression, and `history
// report` then exits 1, as it does for a method's figure.
BOOST_AUTO_TEST_CASE(the_mutation_score_is_a_figure_of_the_trend_and_its_drop_fails_the_night) {
  TempDir t;
  const std::string db = t.path + "/h.sqlite";
  {
    HistoryStore store(db, HistoryStore::Open::create);
    for (int day = 1; day <= 4; ++day)
      store.add_run(summary_of(night(day)), t.path + "/run" + std::to_string(day));
    BOOST_TEST(build_trend(store, "", 0).series.size() == 4 * 2u);  // no run figure yet
    store.set_figure(1, "mutation_score", 0.5);
    store.set_figure(1, "mutation_score", 1.0);  // replaced, not a second value
    BOOST_TEST(store.detail(1).figures == (std::map<std::string, double>{{"mutation_score", 1.0}}));
    BOOST_TEST(store.detail(2).figures.empty());
    BOOST_CHECK_THROW(store.set_figure(99, "mutation_score", 1.0), InvalidInput);
  }
  // Weekly: nights 1 and 3 measured it, all caught; night 4 (the latest) drops to 0.948.
  auto r = run_arcverify("history figure --db " + db + " --run 3 --name mutation_score --value 1");
  BOOST_TEST(r.exit_code == 0, r.out << r.err);
  r = run_arcverify("history report --db " + db + " --out " + t.path + "/trend");
  BOOST_TEST(r.exit_code == 0, r.out << r.err);
  BOOST_TEST(slurp(t.path + "/trend/trend.md").find("## mutation score") != std::string::npos);
  r = run_arcverify("history figure --db " + db + " --name mutation_score --value 0.948");
  BOOST_TEST(r.exit_code == 0, r.out << r.err);
  BOOST_TEST(r.out == "run 4: mutation_score = 0.948\n");
  {
    HistoryStore store(db);
    const Trend trend = build_trend(store, "", 0);
    const auto s = std::find_if(trend.series.begin(), trend.series.end(), [](const TrendSeries& x) {
      return x.figure == Figure::mutation_score;
    });
    BOOST_TEST_REQUIRE((s != trend.series.end()));
    BOOST_TEST(s->method == run_series_label);
    BOOST_TEST_REQUIRE(s->values.size() == 4u);
    BOOST_TEST(!s->values[1].has_value());  // night 2 did not measure it: no point, not 0
    BOOST_TEST_REQUIRE(s->steps.size() == 1u);
    BOOST_TEST(s->steps[0].run == 3u);
    BOOST_TEST(s->steps[0].regression);
    BOOST_TEST(trend.latest_regressions == std::vector<std::string>{"(run) mutation_score"});
  }
  r = run_arcverify("history report --db " + db + " --out " + t.path + "/trend --force");
  BOOST_TEST(r.exit_code == 1, r.out << r.err);
  BOOST_TEST(r.out.find("TREND REGRESSION") != std::string::npos, r.out);
  BOOST_TEST(slurp(t.path + "/trend/trend.md").find("| (run) | mutation_score | #4 ") !=
             std::string::npos);
  // Bad input: exit 2 naming the value and what is allowed, the store unchanged.
  struct Case {
    std::string args, message;
  };
  for (const auto& c : std::vector<Case>{
           {"--name ok_rate --value 1",
            "--name ok_rate: not a run figure; allowed: mutation_score"},
           {"--name mutation_score --value 1.5", "--value 1.5: must be a share in [0, 1]"},
           {"--name mutation_score --value 1 --run 99", "run 99: no such run"},
           {"--name mutation_score --value 1 --run 3x", "--run 3x: must be a run id"}}) {
    r = run_arcverify("history figure --db " + db + " " + c.args);
    BOOST_TEST(r.exit_code == 2, c.args << ": " << r.err);
    BOOST_TEST(r.err.find(c.message) != std::string::npos, c.args << ": " << r.err);
  }
  BOOST_TEST(HistoryStore(db).detail(4).figures.at("mutation_score") == 0.948);
}
