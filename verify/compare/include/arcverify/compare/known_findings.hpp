#pragma once
// The registry of known findings (reports/known_findings.toml): flags the project expects (the
// paper's errata, measured solver weaknesses), each with its reason. A flag one of them matches
// is known and does not fail a run; an entry that matches nothing is stale.
#include <string>
#include <vector>

namespace arcverify {

struct Flag;

struct KnownFinding {
  std::string id;
  std::string reason;
  // What it matches; each non-empty key narrows the match.
  std::string method;
  std::string kind;
  std::string detail;           // exact
  std::string detail_contains;  // substring
  long long matched = 0;        // flags it matched in this comparison
};

// The registry file (TOML, [[finding]] tables); throws InvalidInput naming file, line, key.
std::vector<KnownFinding> load_registry(const std::string& path);

bool matches(const KnownFinding& finding, const Flag& flag);

// Marks each flag with the first entry that matches it and counts the matches per entry.
// Returns the number of flags that are known.
long long mark_known(std::vector<Flag>& flags, std::vector<KnownFinding>& registry);

}  // namespace arcverify
