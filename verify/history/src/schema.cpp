#include "arcverify/history/schema.hpp"

#include <array>
#include <string>

#include "arcverify/solver/problem.hpp"
#include "sqlite.hpp"

namespace arcverify::history {
namespace {

// Migration k takes a store from version k to k + 1. Append only; never edit a shipped one.
const std::array<const char*, latest_schema> migrations = {
    // 1: runs, their library versions, per-method figures, flags by kind and by known finding.
    R"sql(
CREATE TABLE runs(
  id INTEGER PRIMARY KEY,
  added_at TEXT NOT NULL,             -- UTC, ISO 8601
  run_dir TEXT NOT NULL,              -- absolute, as added
  started TEXT NOT NULL, finished TEXT NOT NULL, host TEXT NOT NULL,
  revision TEXT NOT NULL, arcverify_version TEXT NOT NULL,
  grid_hash TEXT NOT NULL, grid_source TEXT NOT NULL, command TEXT NOT NULL,
  cases INTEGER NOT NULL, results INTEGER NOT NULL, complete INTEGER NOT NULL,
  verdict TEXT NOT NULL, new_flags INTEGER NOT NULL, known_flags INTEGER NOT NULL,
  manifest TEXT NOT NULL,             -- manifest.json as written by the sweep
  UNIQUE(run_dir, started));
CREATE INDEX runs_by_grid ON runs(grid_hash, started);
CREATE TABLE run_versions(
  run_id INTEGER NOT NULL REFERENCES runs(id) ON DELETE CASCADE,
  library TEXT NOT NULL, version TEXT NOT NULL,
  PRIMARY KEY(run_id, library));
CREATE TABLE method_figures(
  run_id INTEGER NOT NULL REFERENCES runs(id) ON DELETE CASCADE,
  position INTEGER NOT NULL, method TEXT NOT NULL,
  results INTEGER NOT NULL, ok INTEGER NOT NULL,
  worst_error REAL, median_error REAL, worst_violation REAL,  -- NULL: no reference to judge by
  median_time_s REAL, total_time_s REAL,
  new_flags INTEGER NOT NULL, known_flags INTEGER NOT NULL,
  tolerance_s_max REAL, tolerance_feasibility REAL,
  PRIMARY KEY(run_id, method));
CREATE TABLE flag_counts(
  run_id INTEGER NOT NULL REFERENCES runs(id) ON DELETE CASCADE,
  method TEXT NOT NULL, kind TEXT NOT NULL,
  finding TEXT NOT NULL,              -- '' for a new flag
  over_bound INTEGER NOT NULL, count INTEGER NOT NULL,
  PRIMARY KEY(run_id, method, kind, finding, over_bound));
CREATE TABLE finding_counts(
  run_id INTEGER NOT NULL REFERENCES runs(id) ON DELETE CASCADE,
  finding TEXT NOT NULL, matched INTEGER NOT NULL, allowed INTEGER NOT NULL,
  exceeded INTEGER NOT NULL,
  PRIMARY KEY(run_id, finding));
)sql",
    // 2: the whole summary.json, so that a stored run can be a report's baseline. Runs stored
    // at version 1 keep NULL and cannot be one.
    "ALTER TABLE runs ADD COLUMN summary TEXT;",
    // 3: figures of a run that are no method's (the mutation score), recorded after its add.
    R"sql(
CREATE TABLE run_figures(
  run_id INTEGER NOT NULL REFERENCES runs(id) ON DELETE CASCADE,
  name TEXT NOT NULL, value REAL NOT NULL,
  PRIMARY KEY(run_id, name));
)sql",
    // 4: a hunt recorded as a run of its own series (design.md §4.10): each method's evaluations
    // and best badness (NULL on a sweep's rows) and the whole hunt.json (NULL for a sweep).
    R"sql(
ALTER TABLE method_figures ADD COLUMN evaluations INTEGER;
ALTER TABLE method_figures ADD COLUMN best_badness REAL;
ALTER TABLE runs ADD COLUMN hunt TEXT;
)sql",
};

}  // namespace

int schema_version(Database& db) {
  Statement s(db, "PRAGMA user_version");
  s.step();
  return static_cast<int>(s.integer(0));
}

void migrate(Database& db, int target) {
  const int found = [&] {
    try {
      return schema_version(db);
    } catch (const std::runtime_error& e) {
      throw InvalidInput(std::string(e.what()) + " (not an arcverify history store)");
    }
  }();
  if (found == 0) {
    Statement tables(db, "SELECT count(*) FROM sqlite_master");
    tables.step();
    if (tables.integer(0) > 0)
      throw InvalidInput(db.path() +
                         ": an SQLite file with tables of its own, not an arcverify history store");
  }
  if (found > latest_schema) {
    throw InvalidInput(db.path() + ": history store of schema " + std::to_string(found) +
                       "; this arcverify knows schemas up to " + std::to_string(latest_schema) +
                       " (use a newer arcverify)");
  }
  for (int v = found; v < target; ++v) {
    WriteTransaction t(db);
    // Another process may have migrated while this one waited for the lock.
    if (schema_version(db) > v) continue;
    db.exec(migrations[static_cast<std::size_t>(v)]);
    db.exec("PRAGMA user_version = " + std::to_string(v + 1));
    t.commit();
  }
}

int store_schema_version(const std::string& path) {
  Database db(path);
  return schema_version(db);
}

void migrate_store(const std::string& path, int target) {
  Database db(path);
  migrate(db, target);
}

}  // namespace arcverify::history
