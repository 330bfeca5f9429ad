#include "arcverify/reports/hunt_summary.hpp"

#include <fmt/format.h>

#include "arcverify/compare/checks.hpp"
#include "arcverify/compare/comparison.hpp"
#include "arcverify/hunt/hunt_series.hpp"
#include "arcverify/reports/hunt_report.hpp"
#include "arcverify/sweep/manifest.hpp"

namespace arcverify::reports {
namespace {

// The registry entry that expects a known finding: the first whose method, kind and where match
// its case (the judge marked it known; an entry that matches by a flag's detail alone, which a
// hunt's verdict does not keep, is named generically).
std::string finding_id(const Finding& f, const std::vector<KnownFinding>& registry) {
  Flag flag;
  flag.case_id = f.original.id();
  flag.problem = f.original.problem();
  flag.method = f.method;
  for (const auto& spec : check_table())
    if (spec.name == f.kind) flag.kind = spec.kind;
  for (const auto& k : registry)
    if (matches(k, flag)) return k.id;
  return "(a registry entry)";
}

// A finding as a flag of the run: its shrunk case, which its reproduce command re-judges.
Summary::Flag finding_flag(const Finding& f, const HuntDocument::Finding& finding,
                           const HuntOptions& o) {
  Summary::Flag flag;
  flag.case_id = f.shrunk.id();
  flag.problem = f.shrunk.problem();
  flag.method = f.method;
  flag.kind = f.kind;
  flag.detail = fmt::format("hunt: badness {:.3g} shrunk from {} (badness {:.3g})",
                            f.shrunk_badness, f.original.id(), f.badness);
  flag.known = f.known;
  if (f.known) flag.finding = finding_id(f, o.registry);
  flag.reproduce = Summary::Reproduce{finding.reproduce};
  return flag;  // size and tolerance stay NaN: a badness is their ratio's logarithm, in detail
}

Manifest hunt_manifest(const HuntResult& hunt, const Grid& grid, const HuntOptions& o,
                       const HuntRun& run) {
  SweepOptions s;
  s.jobs = o.jobs;
  s.command = run.command;
  Manifest m = new_manifest(grid, s);
  const HuntSeries series = hunt_series(grid, o);
  m.grid.source = series.source;
  m.grid.hash = series.hash;
  m.grid.cases = hunt.evaluations;
  m.methods = o.methods;
  m.start = run.started;
  m.end = run.finished;
  m.complete = true;
  m.results = Manifest::ResultCount{hunt.evaluations, hunt.evaluations_limit};
  return m;
}

std::string hunt_verdict(const HuntResult& hunt, long long known) {
  const long long fresh = hunt.new_findings();
  return fmt::format("{}: hunt of {} evaluations, seed {}: {} new findings, {} known",
                     fresh > 0 ? "FAIL" : "PASS", hunt.evaluations, hunt.seed, fresh, known);
}

}  // namespace

HuntRecord hunt_record(const HuntResult& hunt, const Grid& grid, const HuntOptions& options,
                       const Json& document, const HuntRun& run) {
  HuntRecord r;
  Summary& s = r.summary;
  s.manifest = hunt_manifest(hunt, grid, options, run);
  s.results = hunt.evaluations;
  const auto methods = hunt_document_from_json(document, "hunt.json").methods;
  for (std::size_t i = 0; i < hunt.methods.size(); ++i) {
    const MethodHunt& m = hunt.methods[i];
    // No ok tally and no errors: a hunt keeps a badness per case (its figures are below).
    Summary::MethodFigures figures;
    for (std::size_t k = 0; k < m.findings.size(); ++k) {
      const Finding& f = m.findings[k];
      s.flags.push_back(finding_flag(f, methods.at(i).findings.at(k), options));
      ++(f.known ? figures.known_flags : figures.new_flags);
    }
    s.new_flags += figures.new_flags;
    s.known_flags += figures.known_flags;
    s.methods.emplace_back(m.method, figures);
    r.figures.methods.push_back({m.method, m.evaluations, m.best_badness});
  }
  s.verdict = hunt_verdict(hunt, s.known_flags);
  r.figures.document = document;
  return r;
}

}  // namespace arcverify::reports
