// The hunt's part of runs/ID.html (docs/design.md §4.10, §7): a hunt's settings, each method's
// evaluations and best badness (the figure its series follows), and its findings — the method,
// the kind, new or known, whether the previous run of the series had it, the badness, the case
// found and the case it shrank to, and the reproduce command of the shrunk case.
#include <fmt/format.h>

#include "arcverify/reports/hunt_report.hpp"
#include "site_pages.hpp"

namespace arcverify::reports {
namespace {

std::string case_text(const HuntDocument::Case& c) {
  return fmt::format("n {}, kappa {:.6g}, t_f {:.6g} s, phi {:.6g}, c {:.6g} m", c.n, c.kappa, c.tf,
                     c.phi, c.c);
}

const Summary::Flag* flag_of(const Summary& s, const std::string& method, const std::string& kind) {
  for (const auto& f : s.flags)
    if (f.method == method && f.kind == kind) return &f;
  return nullptr;
}

// New or known is the registry's (as a sweep's flags); whether it is the previous night's too
// is the series' (what `history compare` calls appeared).
std::string status_of(const SiteSeries& series, std::size_t i, const std::string& method,
                      const std::string& kind) {
  const Summary::Flag* f = flag_of(series.summaries[i], method, kind);
  return f && f->known ? "known: " + f->finding : "new";
}

std::string previous_of(const SiteSeries& series, std::size_t i, const std::string& method,
                        const std::string& kind) {
  if (i == 0) return "– (the series' first run)";
  const long long id = series.trend.runs[i - 1].id;
  return flag_of(series.summaries[i - 1], method, kind)
             ? fmt::format("yes (run {})", id)
             : fmt::format("no: appeared since run {}", id);
}

void methods_table(Document& doc, const HuntDocument& hunt) {
  Table t{{"method", "evaluations", "best badness", "best case", "findings"}, {}};
  for (const auto& m : hunt.methods) {
    t.rows.push_back({m.method, std::to_string(m.evaluations),
                      fmt::format("{:.3g}", m.best_badness), case_text(m.best_case),
                      std::to_string(m.findings.size())});
  }
  doc.heading("Hunted methods");
  doc.table(std::move(t));
}

void findings_table(Document& doc, const SiteSeries& series, std::size_t i,
                    const HuntDocument& hunt) {
  Table t{{"method", "kind", "status", "in the previous run", "badness", "found at", "shrunk to",
           "reproduce"},
          {}};
  for (const auto& m : hunt.methods) {
    for (const auto& f : m.findings) {
      t.rows.push_back({m.method, f.kind, status_of(series, i, m.method, f.kind),
                        previous_of(series, i, m.method, f.kind),
                        fmt::format("{:.3g}", f.shrunk_badness), case_text(f.found),
                        case_text(f.shrunk), f.reproduce});
    }
  }
  doc.heading("Hunt findings");
  if (t.rows.empty())
    doc.paragraph("None: no case the hunt judged earned a flag.");
  else
    doc.table(std::move(t));
}

}  // namespace

bool hunt_sections(Document& doc, const SiteSeries& series, std::size_t i) {
  if (!series.hunts[i]) return false;
  const HuntDocument hunt = hunt_document_from_json(
      *series.hunts[i], "run " + std::to_string(series.trend.runs[i].id) + "'s hunt");
  const HuntBox& b = hunt.box;
  doc.paragraph(fmt::format(
      "A hunt (design.md §4.10): seed {}, {} evaluations of at most {}{}, {:.1f} s; box n {}..{}, "
      "kappa {:g}..{:g}, t_f {:g}..{:g} s, c {:g}..{:g} m. Badness is log10(size / tolerance) "
      "of the worst check: above 0 the case earns a flag. Its series follows each method's best "
      "badness.",
      hunt.seed, hunt.evaluations, hunt.evaluations_limit,
      hunt.budget_cut ? " (cut by --budget-s)" : "", hunt.wall_time_s, b.n_lo, b.n_hi, b.kappa_lo,
      b.kappa_hi, b.tf_lo, b.tf_hi, b.c_lo, b.c_hi));
  methods_table(doc, hunt);
  findings_table(doc, series, i, hunt);
  return true;
}

}  // namespace arcverify::reports
