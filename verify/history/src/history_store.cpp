#include "arcverify/history/history_store.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <tuple>

#include "arcverify/history/schema.hpp"
#include "arcverify/solver/problem.hpp"
#include "sqlite.hpp"

namespace arcverify::history {
namespace {

// How long a writer waits for another's transaction before giving up: far longer than adding
// one run takes (milliseconds), short enough that a wedged store is reported.
constexpr int busy_timeout_ms = 60'000;

std::string utc_now() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

long long insert_run(Database& db, const Summary& summary, const std::string& run_dir) {
  const Manifest& m = summary.manifest;
  Statement s(db,
              "INSERT INTO runs(added_at, run_dir, started, finished, host, revision, "
              "arcverify_version, grid_hash, grid_source, command, cases, results, complete, "
              "verdict, new_flags, known_flags, manifest, summary) "
              "VALUES(?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?)");
  s.bind(1, utc_now())
      .bind(2, run_dir)
      .bind(3, m.start)
      .bind(4, m.end.value_or(""))
      .bind(5, m.host)
      .bind(6, m.version("git_revision"))
      .bind(7, m.version("arcverify"))
      .bind(8, m.grid.hash)
      .bind(9, m.grid.source)
      .bind(10, m.command)
      .bind(11, m.grid.cases)
      .bind(12, summary.results)
      .bind(13, static_cast<long long>(m.complete))
      .bind(14, summary.verdict)
      .bind(15, summary.new_flags)
      .bind(16, summary.known_flags)
      .bind(17, manifest_json(m).dump())
      .bind(18, summary_json(summary).dump());
  s.run();
  const long long id = sqlite3_last_insert_rowid(db.handle());
  for (const auto& [library, version] : m.versions) {
    Statement v(db, "INSERT INTO run_versions VALUES(?,?,?)");
    v.bind(1, id).bind(2, library).bind(3, version);
    v.run();
  }
  return id;
}

std::optional<double> number(double v) {
  return std::isfinite(v) ? std::optional<double>(v) : std::nullopt;
}

void insert_methods(Database& db, long long id, const Summary& summary) {
  // The manifest's order is the report's, and the summary's.
  std::vector<const std::pair<std::string, Summary::MethodFigures>*> order;
  for (const auto& name : summary.manifest.methods) {
    for (const auto& entry : summary.methods)
      if (entry.first == name) order.push_back(&entry);
  }
  for (const auto& entry : summary.methods)
    if (std::find(order.begin(), order.end(), &entry) == order.end()) order.push_back(&entry);
  long long position = 0;
  for (const auto* entry : order) {
    const auto& [name, f] = *entry;
    Statement s(db,
                "INSERT INTO method_figures(run_id, position, method, results, ok, worst_error, "
                "median_error, worst_violation, median_time_s, total_time_s, new_flags, "
                "known_flags, tolerance_s_max, tolerance_feasibility) "
                "VALUES(?,?,?,?,?,?,?,?,?,?,?,?,?,?)");
    s.bind(1, id)
        .bind(2, position++)
        .bind(3, name)
        .bind(4, f.results)
        .bind(5, f.ok)
        .bind(6, number(f.worst_error))
        .bind(7, number(f.median_error))
        .bind(8, number(f.worst_violation))
        .bind(9, number(f.median_time_s))
        .bind(10, number(f.total_time_s))
        .bind(11, f.new_flags)
        .bind(12, f.known_flags)
        .bind(13, number(f.tolerance_s_max))
        .bind(14, number(f.tolerance_feasibility));
    s.run();
  }
}

void insert_flags(Database& db, long long id, const Summary& summary) {
  std::map<std::tuple<std::string, std::string, std::string, bool>, long long> counts;
  for (const auto& f : summary.flags) {
    // A flag past its finding's bound is new, and names that finding in over_bound.
    const std::string& finding = f.over_bound.empty() ? f.finding : f.over_bound;
    ++counts[{f.method, f.kind, finding, !f.over_bound.empty()}];
  }
  for (const auto& [key, count] : counts) {
    const auto& [method, kind, finding, over_bound] = key;
    Statement s(db, "INSERT INTO flag_counts VALUES(?,?,?,?,?,?)");
    s.bind(1, id).bind(2, method).bind(3, kind).bind(4, finding);
    s.bind(5, static_cast<long long>(over_bound)).bind(6, count);
    s.run();
  }
  for (const auto& k : summary.registry) {
    Statement s(db, "INSERT INTO finding_counts VALUES(?,?,?,?,?)");
    s.bind(1, id).bind(2, k.id);
    s.bind(3, k.matched).bind(4, k.allowed);
    s.bind(5, k.exceeded);
    s.run();
  }
}

// A hunt's part of its run: the methods' evaluations and best badness, and hunt.json.
void insert_hunt(Database& db, long long id, const HuntFigures& hunt) {
  Statement r(db, "UPDATE runs SET hunt = ? WHERE id = ?");
  r.bind(1, hunt.document.dump()).bind(2, id);
  r.run();
  for (const auto& m : hunt.methods) {
    Statement s(db,
                "UPDATE method_figures SET evaluations = ?, best_badness = ? "
                "WHERE run_id = ? AND method = ?");
    s.bind(1, m.evaluations).bind(2, number(m.best_badness)).bind(3, id).bind(4, m.method);
    s.run();
  }
}

constexpr const char* run_columns =
    "id, added_at, run_dir, started, finished, host, revision, arcverify_version, grid_hash, "
    "grid_source, command, cases, results, complete, verdict, new_flags, known_flags";

RunRecord run_from(Statement& s) {
  RunRecord r;
  r.id = s.integer(0);
  r.added_at = s.text(1);
  r.run_dir = s.text(2);
  r.started = s.text(3);
  r.finished = s.text(4);
  r.host = s.text(5);
  r.revision = s.text(6);
  r.arcverify_version = s.text(7);
  r.grid_hash = s.text(8);
  r.grid_source = s.text(9);
  r.command = s.text(10);
  r.cases = s.integer(11);
  r.results = s.integer(12);
  r.complete = s.integer(13) != 0;
  r.verdict = s.text(14);
  r.new_flags = s.integer(15);
  r.known_flags = s.integer(16);
  return r;
}

void read_versions(Database& db, RunRecord& r) {
  Statement s(db, "SELECT library, version FROM run_versions WHERE run_id = ?");
  s.bind(1, r.id);
  while (s.step()) r.versions[s.text(0)] = s.text(1);
}

// A run id the store does not hold, as bad input naming the store.
InvalidInput no_such_run(long long id, const std::string& path) {
  return InvalidInput("run " + std::to_string(id) + ": no such run in " + path);
}

}  // namespace

HistoryStore::HistoryStore(const std::string& path, Open mode) {
  if (std::filesystem::is_directory(path))
    throw InvalidInput(path + ": a directory, not a history store file");
  if (mode == Open::existing && !std::filesystem::exists(path))
    throw InvalidInput(path + ": no history store there (history add or run --history makes one)");
  try {
    db_ = std::make_unique<Database>(path);
  } catch (const std::runtime_error& e) {
    throw InvalidInput(std::string("cannot open the history store ") + e.what());
  }
  sqlite3_busy_timeout(db_->handle(), busy_timeout_ms);
  migrate(*db_);
  // WAL: readers never block the writer, and a killed writer's transaction is rolled back
  // from the log on the next open. Persistent in the file once set.
  Statement wal(*db_, "PRAGMA journal_mode = WAL");
  wal.step();
  db_->exec("PRAGMA foreign_keys = ON");
}

HistoryStore::~HistoryStore() = default;

HistoryStore::Added HistoryStore::add_run(const Summary& summary, const std::string& run_dir,
                                          const std::function<void()>& inside_transaction) {
  return add(summary, run_dir, nullptr, inside_transaction);
}

HistoryStore::Added HistoryStore::add_hunt(const Summary& summary, const std::string& run_dir,
                                           const HuntFigures& figures) {
  return add(summary, run_dir, &figures, {});
}

HistoryStore::Added HistoryStore::add(const Summary& summary, const std::string& run_dir,
                                      const HuntFigures* hunt,
                                      const std::function<void()>& inside_transaction) {
  const std::string dir = std::filesystem::absolute(run_dir).lexically_normal().string();
  const std::string& started = summary.manifest.start;
  WriteTransaction t(*db_);
  {
    Statement s(*db_, "SELECT id FROM runs WHERE run_dir = ? AND started = ?");
    s.bind(1, dir).bind(2, started);
    if (s.step()) return {s.integer(0), true};
  }
  const long long id = insert_run(*db_, summary, dir);
  if (inside_transaction) inside_transaction();
  insert_methods(*db_, id, summary);
  insert_flags(*db_, id, summary);
  if (hunt) insert_hunt(*db_, id, *hunt);
  t.commit();
  return {id, false};
}

std::vector<RunRecord> HistoryStore::runs(const std::string& grid_hash, int last) {
  // Newest `last` first, then reversed: oldest first.
  Statement s(*db_, std::string("SELECT ") + run_columns +
                        " FROM runs WHERE (?1 = '' OR grid_hash = ?1) ORDER BY started DESC, id "
                        "DESC LIMIT ?2");
  s.bind(1, grid_hash).bind(2, last > 0 ? static_cast<long long>(last) : -1LL);
  std::vector<RunRecord> out;
  while (s.step()) out.push_back(run_from(s));
  std::reverse(out.begin(), out.end());
  for (auto& r : out) read_versions(*db_, r);
  return out;
}

RunDetail HistoryStore::detail(long long id) {
  RunDetail d;
  {
    Statement s(*db_, std::string("SELECT ") + run_columns + " FROM runs WHERE id = ?");
    s.bind(1, id);
    if (!s.step()) throw no_such_run(id, db_->path());
    d.run = run_from(s);
  }
  read_versions(*db_, d.run);
  Statement m(*db_, "SELECT * FROM method_figures WHERE run_id = ? ORDER BY position");
  m.bind(1, id);
  while (m.step()) {
    d.methods.push_back({m.text(2), m.integer(3), m.integer(4), m.real(5), m.real(6), m.real(7),
                         m.real(8), m.real(9), m.integer(10), m.integer(11), m.real(12), m.real(13),
                         m.is_null(14) ? std::nullopt : std::optional<long long>(m.integer(14)),
                         m.real(15)});
  }
  Statement f(*db_,
              "SELECT method, kind, finding, over_bound, count FROM flag_counts "
              "WHERE run_id = ? ORDER BY method, kind, finding, over_bound");
  f.bind(1, id);
  while (f.step()) {
    d.flags.push_back({f.text(0), f.text(1), f.text(2), f.integer(3) != 0, f.integer(4)});
  }
  Statement k(*db_,
              "SELECT finding, matched, allowed, exceeded FROM finding_counts "
              "WHERE run_id = ? ORDER BY finding");
  k.bind(1, id);
  while (k.step()) d.findings.push_back({k.text(0), k.integer(1), k.integer(2), k.integer(3)});
  Statement g(*db_, "SELECT name, value FROM run_figures WHERE run_id = ? ORDER BY name");
  g.bind(1, id);
  while (g.step()) d.figures[g.text(0)] = g.real(1).value_or(0.0);
  return d;
}

void HistoryStore::set_figure(long long id, const std::string& name, double value) {
  WriteTransaction t(*db_);
  {
    Statement s(*db_, "SELECT id FROM runs WHERE id = ?");
    s.bind(1, id);
    if (!s.step()) throw no_such_run(id, db_->path());
  }
  Statement s(*db_, "INSERT OR REPLACE INTO run_figures(run_id, name, value) VALUES (?, ?, ?)");
  s.bind(1, id).bind(2, name).bind(3, std::optional<double>(value));
  s.step();
  t.commit();
}

Json HistoryStore::summary(long long id) {
  Statement s(*db_, "SELECT summary FROM runs WHERE id = ?");
  s.bind(1, id);
  if (!s.step()) throw no_such_run(id, db_->path());
  if (s.is_null(0)) {
    throw InvalidInput("run " + std::to_string(id) +
                       " was stored before the store kept summaries (schema 1): it cannot be a "
                       "baseline");
  }
  return Json::parse(s.text(0));
}

long long HistoryStore::latest_sweep_id() {
  Statement s(*db_,
              "SELECT id FROM runs WHERE hunt IS NULL ORDER BY started DESC, id DESC LIMIT 1");
  if (!s.step()) throw InvalidInput(db_->path() + ": the history store has no run but hunts");
  return s.integer(0);
}

std::optional<Json> HistoryStore::hunt(long long id) {
  Statement s(*db_, "SELECT hunt FROM runs WHERE id = ?");
  s.bind(1, id);
  if (!s.step()) throw no_such_run(id, db_->path());
  if (s.is_null(0)) return std::nullopt;
  return Json::parse(s.text(0));
}

long long HistoryStore::latest_id() {
  Statement s(*db_, "SELECT id FROM runs ORDER BY started DESC, id DESC LIMIT 1");
  if (!s.step()) throw InvalidInput(db_->path() + ": the history store has no runs");
  return s.integer(0);
}

}  // namespace arcverify::history
