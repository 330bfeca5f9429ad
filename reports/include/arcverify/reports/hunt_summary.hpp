#pragma once
// A finished hunt as a run of the history store (docs/design.md §4.10, §7): the summary.json a
// report would write for it — its manifest's grid the hunt's series (hunt_series.hpp), a flag
// per finding (the shrunk case, the kind, known when the registry expects it, the `reproduce`
// command of hunt.json), the verdict — and what only a hunt has: each method's evaluations and
// best badness, and hunt.json itself.
#include <string>
#include <vector>

#include "arcverify/compare/known_findings.hpp"
#include "arcverify/history/history_store.hpp"
#include "arcverify/hunt/hunt.hpp"
#include "arcverify/results/summary.hpp"
#include "arcverify/sweep/grid.hpp"

namespace arcverify::reports {

struct HuntRun {                  // what the command knows of a hunt beyond its result
  std::string command;            // as run, its --seed always in it
  std::string started, finished;  // UTC, ISO 8601
};

struct HuntRecord {
  Summary summary;
  history::HuntFigures figures;
};

// `document`: hunt.json as write_hunt_report returned it; `registry` as the hunt judged with
// (a finding's known-finding id is the first entry that matches its method, kind and case).
HuntRecord hunt_record(const HuntResult& hunt, const Grid& grid, const HuntOptions& options,
                       const Json& document, const HuntRun& run);

}  // namespace arcverify::reports
