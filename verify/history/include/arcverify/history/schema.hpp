#pragma once
// The store's schema, as a list of migrations. PRAGMA user_version holds the number of
// migrations applied; opening a store applies the missing ones, each in its own write
// transaction, so a store is always at one version or the next, never between.
#include <string>

namespace arcverify::history {

class Database;

// The version this build writes; also the number of migrations it knows.
inline constexpr int latest_schema = 4;

int schema_version(Database& db);
// Applies migrations up to `target` (default: latest_schema). Throws InvalidInput for a store
// of a newer schema than this build knows, or a file that is not a store.
void migrate(Database& db, int target = latest_schema);

// The same on a store's file (created if absent), for tools and for the migration tests.
int store_schema_version(const std::string& path);
void migrate_store(const std::string& path, int target = latest_schema);

}  // namespace arcverify::history
