#pragma once
// The registry of known findings (reports/known_findings.toml): flags the project expects (the
// paper's errata, measured solver weaknesses), each with its reason. A flag one of them matches
// is known and does not fail a run; an entry that matches nothing is stale.
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace arcverify {

struct Flag;
struct Problem;

// Where a finding may occur (docs/design.md §5): each given range narrows it, bounds inclusive. A
// flag outside is not matched by the entry.
struct FindingWhere {
  std::optional<std::pair<double, double>> n, kappa;
  // |kappa / kappa_switch(n) - 1| <= this: near the closed form's switch between regimes.
  std::optional<double> near_switch;
};

struct KnownFinding {
  std::string id;
  std::string reason;
  // What it matches; each non-empty key narrows the match.
  std::string method;
  std::string kind;
  std::string detail;           // exact
  std::string detail_contains;  // substring
  FindingWhere where;
  // How often it may occur: at most the larger of max_count and max_share x the results of the
  // flag's method (max_count is a floor for small grids, max_share scales with the grid). The
  // flags past it are new, and the entry says it was exceeded. Neither given: unbounded.
  std::optional<long long> max_count;
  std::optional<double> max_share;
  long long matched = 0;   // flags it matched in this comparison, within its bound
  long long exceeded = 0;  // matching flags past its bound (new)
  long long allowed = -1;  // the bound for this comparison; -1: unbounded
  // Matched nothing although it could have: its method ran and a case of the run lies in its
  // where. An entry for a method the run did not run, or for cases it did not have, is not.
  bool stale = false;
};

// The registry file (TOML, [[finding]] tables); throws InvalidInput naming file, line, key.
std::vector<KnownFinding> load_registry(const std::string& path);

// The match keys and the where; not the bound.
bool matches(const KnownFinding& finding, const Flag& flag);

// Marks each flag with the first entry that matches it and counts the matches per entry; a flag
// past its entry's bound is new, marked over_bound with the entry's id. `results` counts the
// results per method (the shares' denominators). Returns the number of flags that are known.
long long mark_known(std::vector<Flag>& flags, std::vector<KnownFinding>& registry,
                     const std::map<std::string, long long>& results);

// Sets each entry's `stale` from its counts, `results` (per method) and the run's cases.
void mark_stale(std::vector<KnownFinding>& registry,
                const std::map<std::string, long long>& results, const std::vector<Problem>& cases);

// "at most 35 % of the method's results (at least 5)", for reports.
std::string bound_text(const KnownFinding& finding);

}  // namespace arcverify
