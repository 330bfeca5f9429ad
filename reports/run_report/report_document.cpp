#include "report_document.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <map>

#include "arcverify/methods/best_possible.hpp"
#include "arcverify/methods/catalogue.hpp"
#include "arcverify/solver/errata.hpp"
#include "best_possible_section.hpp"
#include "candidate_verdicts.hpp"
#include "profiles_section.hpp"
#include "text_format.hpp"

namespace arcverify::reports {
namespace {

constexpr std::size_t kListedFlags = 200;  // in the documents; all of them in CSV and JSON
constexpr const char* kPlotsHeading = "Plots";

Table flag_table(const std::vector<const Flag*>& flags, const ReproduceContext& reproduce) {
  Table t{{"case", "method", "kind", "size", "tolerance", "detail", "reproduce"}, {}};
  for (std::size_t i = 0; i < flags.size() && i < kListedFlags; ++i) {
    const Flag& f = *flags[i];
    const std::string command = reproduce_command(f, reproduce);
    t.rows.push_back({f.case_id, f.method, std::string(check_name(f.kind)), sci(f.size),
                      sci(f.tolerance), f.detail, command.empty() ? "-" : command});
    t.links.push_back({"", anchor_link("method-", f.method)});
  }
  return t;
}

// One row per external candidate: its verdict, and what it said it is (as text).
void candidates_table(Document& doc, const ReportInputs& in) {
  const auto verdicts = candidate_verdicts(in.comparison, in.manifest);
  if (verdicts.empty()) return;
  Table t{{"candidate", "says it is", "command", "verdict"}, {}};
  for (const auto& v : verdicts) t.rows.push_back({v.name, v.says, v.command, v.verdict});
  doc.table(std::move(t));
}

void run_section(Document& doc, const ReportInputs& in) {
  const Manifest& manifest = in.manifest;
  doc.paragraph("**" + in.verdict + "**");
  candidates_table(doc, in);
  doc.paragraph(fmt::format(
      "Run: grid `{}` (hash `{}`), {} results over {} methods; shard {}/{}; jobs {}; host `{}`; "
      "{} to {}. arcverify {} ({}).",
      manifest.grid.source, manifest.grid.hash, in.comparison.rows.size(),
      in.comparison.method_order.size(), manifest.shard.k, manifest.shard.n, manifest.jobs,
      manifest.host, manifest.start, manifest.end.value_or("(not finished)"),
      manifest.version("arcverify"), manifest.version("git_revision")));
  doc.paragraph(
      "Every result is compared with `" + reference_method() +
      "`, the certified optimum of the two-term problem "
      "(an interval of relative width <= 1e-12 whose lower end is certified feasible on the whole "
      "interval). Feasibility of every method is the certified maximum of |a|/phi over the "
      "continuous interval, never an optimizer's grid.");
}

void summary_section(Document& doc, const Comparison& cmp) {
  doc.heading("Summary per method");
  Table table{
      {"method", "results", "ok", "worst s_max error", "median s_max error", "worst violation",
       "median time", "tolerance (s_max / feas.)", "new flags", "known flags"},
      {}};
  for (const auto& m : cmp.method_order) {
    const auto& s = cmp.methods.at(m);
    const bool has_tol = std::isfinite(s.tolerance_s_max) && s.tolerance_s_max > 0;
    const bool printed = has_role(m, MethodRole::printed);
    table.rows.push_back(
        {m, std::to_string(s.results), std::to_string(s.ok),
         printed ? "(errata)" : sci(s.worst_error), printed ? "(errata)" : sci(s.median_error),
         sci(s.worst_violation), seconds(s.median_time_s),
         has_tol ? sci(s.tolerance_s_max) + " / " + sci(s.tolerance_feasibility) : "-",
         std::to_string(s.new_flags), std::to_string(s.known_flags)});
    // Its anchor, which every flag of it links to; its name links on to the plots.
    table.row_ids.push_back(anchor_id("method-", m));
    table.links.push_back({anchor_link("sec-", kPlotsHeading)});
  }
  doc.table(table);
  const auto& ref = cmp.methods.find(reference_method());
  if (ref != cmp.methods.end()) {
    doc.paragraph(fmt::format(
        "Intervals of {} proved in ball arithmetic (Arb): {} of {} ok results; any other rests "
        "on the rounding model of the certified maximum and is flagged `unproved` with the "
        "reason.",
        reference_method(), ref->second.proved, ref->second.ok));
  }
  // Beside them, the general family's brackets (docs/design.md §2.9), one count per method.
  std::vector<std::string> brackets;
  for (const auto& m : cmp.method_order) {
    if (bound_kind_of(m) != BoundKind::polynomial) continue;
    const auto& s = cmp.methods.at(m);
    brackets.push_back(fmt::format("{} {} of {}", m, s.proved, s.ok));
  }
  if (!brackets.empty()) {
    doc.paragraph(fmt::format(
        "Brackets of the general polynomial proved in ball arithmetic (both ends): {} ok "
        "results; any other is flagged `unproved` with the reason.",
        fmt::join(brackets, ", ")));
  }
}

void flags_sections(Document& doc, const ReportInputs& in) {
  const Comparison& cmp = in.comparison;
  std::vector<const Flag*> new_flags, known_flags;
  for (const auto& f : cmp.flags) (f.known() ? known_flags : new_flags).push_back(&f);
  doc.heading("New flags");
  for (const auto& k : cmp.registry) {
    if (k.exceeded == 0) continue;
    doc.paragraph(
        fmt::format("**Known finding {} exceeded its bound: {} > {}** ({}); the {} "
                    "flags past it are new.",
                    k.id, k.matched + k.exceeded, k.allowed, bound_text(k), k.exceeded));
  }
  if (new_flags.empty()) {
    doc.paragraph("None.");
  } else {
    doc.paragraph(fmt::format(
        "{} new flags{}; every one is in results.csv and summary.json.", new_flags.size(),
        new_flags.size() > kListedFlags ? fmt::format(" (the first {} listed)", kListedFlags)
                                        : ""));
    doc.table(flag_table(new_flags, in.reproduce));
  }
  doc.heading("Known findings");
  doc.paragraph(
      "Flags the registry (" + in.registry_path +
      ") expects, each with its reason; they do not fail a run. Every one is in results.csv and "
      "summary.json.");
  std::map<std::string, std::string> example;
  for (const Flag* f : known_flags) {
    if (!example.count(f->known_id)) example[f->known_id] = f->case_id + " (" + f->method + ")";
  }
  Table known{
      {"finding", "flags matched", "bound", "past the bound (new)", "for example", "reason"}, {}};
  std::string stale;
  for (const auto& k : cmp.registry) {
    known.rows.push_back({k.id, std::to_string(k.matched), bound_text(k),
                          std::to_string(k.exceeded), example.count(k.id) ? example[k.id] : "-",
                          k.reason});
    if (k.stale) stale += (stale.empty() ? "" : ", ") + k.id;
  }
  doc.table(known);
  doc.paragraph(stale.empty()
                    ? "No stale registry entries."
                    : "Stale registry entries (matched nothing in this run): " + stale + ".");
}

void errata_section(Document& doc, const Comparison& cmp) {
  doc.heading("The paper's errata");
  std::map<std::string, std::pair<long long, double>> bites;
  long long printed_cases = 0;
  for (const auto& [method, s] : cmp.methods) {
    if (has_role(method, MethodRole::printed)) printed_cases += s.results;
  }
  for (const auto& f : cmp.flags) {
    if (f.kind != CheckKind::erratum) continue;
    auto& b = bites[f.detail];
    ++b.first;
    b.second = std::max(b.second, std::abs(f.size));
  }
  Table errata{{"erratum", "equations", "bites in", "largest relative effect", "what is wrong"},
               {}};
  for (const auto& e : check_errata({4, 5, 1, 1})) {
    const auto it = bites.find(e.id);
    errata.rows.push_back(
        {e.id, e.equations,
         fmt::format("{} of {} cases", it == bites.end() ? 0 : it->second.first, printed_cases),
         it == bites.end() ? "-" : sci(it->second.second), e.description});
  }
  doc.table(errata);
}

void plots_section(Document& doc, const ReportInputs& in) {
  doc.heading(kPlotsHeading);
  if (!in.plot_problem.empty()) {
    doc.paragraph("**Plots not written: " + in.plot_problem +
                  ".** The rest of the report is complete.");
  }
  for (const auto& p : in.plots) {
    doc.heading(p.title, 3);
    doc.plot(p);
  }
}

std::string ratio_text(double ratio) {
  return std::isfinite(ratio) ? fmt::format("{:.2f}", ratio) : "-";
}

void baseline_section(Document& doc, const BaselineDiff& baseline, const std::string& dir) {
  if (!baseline) return;
  doc.heading("Changes since the baseline");
  doc.paragraph(fmt::format("Baseline `{}`: {} flags appeared, {} vanished.", dir,
                            baseline->appeared_flags.size(), baseline->vanished_flags.size()));
  Table changes{
      {"method", "ok before → now", "worst error before → now", "median time ratio", "regression"},
      {}};
  auto text = [](double v) { return std::isfinite(v) ? sci(v) : std::string("-"); };
  for (const auto& [m, c] : baseline->methods) {
    std::string regression;
    if (c.accuracy_regression) regression += "accuracy ";
    if (c.speed_regression) regression += "speed";
    changes.rows.push_back({m, fmt::format("{} → {}", c.ok_before, c.ok_now),
                            text(c.worst_error_before) + " → " + text(c.worst_error_now),
                            ratio_text(c.median_time_ratio),
                            regression.empty() ? "none" : regression});
  }
  doc.table(changes);
  for (const auto& [title, list] : {std::pair{"Appeared", &baseline->appeared_flags},
                                    std::pair{"Vanished", &baseline->vanished_flags}}) {
    if (list->empty()) continue;
    Table t{{"case", "method", "kind", "detail", "known"}, {}};
    for (std::size_t i = 0; i < list->size() && i < kListedFlags; ++i) {
      const Summary::Flag& f = (*list)[i];
      t.rows.push_back({f.case_id, f.method, f.kind, f.detail, f.known ? "known" : "new"});
    }
    doc.heading(title, 3);
    doc.table(t);
  }
}

// A per-method tolerance's rows: one per method the check applies to, with its value in force.
void per_method_rows(Table& t, const CheckSpec& check, const ToleranceSpec& spec,
                     const ToleranceOverrides& overrides) {
  for (const auto& m : all_methods()) {
    if (!m.tolerance || !applies_to(check, m.name, false)) continue;
    const auto eff = effective_tolerance(m.name, overrides);
    const double value = spec.name == ToleranceName::feasibility ? eff.feasibility : eff.s_max_rel;
    t.rows.push_back({std::string(check.name), m.name, std::string(spec.key) + " = " + sci(value),
                      std::string(spec.meaning)});
  }
}

// Every check of the table with every tolerance it is judged by (checks.hpp).
void tolerances_section(Document& doc, const ReportInputs& in) {
  doc.heading("Tolerances");
  Table t{{"check", "applies to", "tolerance", "meaning"}, {}};
  for (const auto& check : in.checks) {
    const std::string applies = targets_text(check.targets);
    bool any = false;
    for (const auto& name : check.tolerances) {
      if (!name) continue;
      any = true;
      const ToleranceSpec& spec = tolerance_spec(*name);
      if (spec.per_method) {
        per_method_rows(t, check, spec, in.overrides);
      } else {
        t.rows.push_back({std::string(check.name), applies,
                          std::string(spec.key) + " = " + sci(spec.value),
                          std::string(spec.meaning)});
      }
    }
    if (!any) {
      t.rows.push_back({std::string(check.name), applies, "none", std::string(check.meaning)});
    } else if (!check.tolerance_note.empty()) {
      t.rows.push_back(
          {std::string(check.name), applies, "(how)", std::string(check.tolerance_note)});
    }
  }
  doc.table(t);
}

// The manifest as written, its grid text and method options shown apart.
void manifest_section(Document& doc, const Manifest& manifest) {
  doc.heading("Manifest");
  doc.preformatted(manifest_shown_json(manifest).dump(2));
  if (!manifest.grid.text.empty()) {
    doc.heading("Grid", 3);
    doc.preformatted(manifest.grid.text);
  }
  doc.heading("Method options", 3);
  doc.preformatted(recorded_options_json(manifest.options).dump(2));
}

}  // namespace

Document report_document(const ReportInputs& in) {
  Document doc;
  doc.title = "arcverify report";
  run_section(doc, in);
  summary_section(doc, in.comparison);
  flags_sections(doc, in);
  triage_section(doc, in.triage);
  errata_section(doc, in.comparison);
  best_possible_section(doc, in.comparison);
  profiles_section(doc, in.profiles);
  plots_section(doc, in);
  baseline_section(doc, in.baseline, in.baseline_dir);
  tolerances_section(doc, in);
  manifest_section(doc, in.manifest);
  return doc;
}

}  // namespace arcverify::reports
