#include "arcverify/reports/report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "arcverify/solver/errata.hpp"
#include "arcverify/solver/tolerances.hpp"
#include "arcverify/verify/comparison.hpp"
#include "arcverify/verify/grid.hpp"
#include "arcverify/verify/json_io.hpp"
#include "arcverify/verify/sweep.hpp"
#include "document.hpp"
#include "plots.hpp"

namespace arcverify::reports {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kListedFlags = 200;  // in the documents; all of them in CSV and JSON

std::string sci(double v) {
  return std::isfinite(v) ? fmt::format("{:.2e}", v) : "-";
}
std::string seconds(double v) {
  if (!std::isfinite(v)) return "-";
  if (v < 1e-3) return fmt::format("{:.1f} µs", v * 1e6);
  if (v < 1.0) return fmt::format("{:.2f} ms", v * 1e3);
  return fmt::format("{:.2f} s", v);
}

std::string flag_key(const Json& f) {
  return f.at("case_id").get<std::string>() + '|' + f.at("method").get<std::string>() + '|' +
         f.at("kind").get<std::string>() + '|' + f.at("detail").get<std::string>();
}

Json flag_json(const Flag& f) {
  return Json{{"case_id", f.case_id},
              {"case", case_to_json(f.problem)},
              {"method", f.method},
              {"kind", f.kind},
              {"detail", f.detail},
              {"size", std::isfinite(f.size) ? Json(f.size) : Json()},
              {"tolerance", std::isfinite(f.tolerance) ? Json(f.tolerance) : Json()},
              {"known", f.known()},
              {"finding", f.known_id}};
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char ch : s) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return out + "\"";
}

struct BaselineDiff {
  bool present = false;
  std::vector<Json> appeared, vanished;
  Json methods = Json::object();
};

BaselineDiff diff_baseline(const std::string& dir, const Json& summary) {
  BaselineDiff d;
  if (dir.empty()) return d;
  const Json base = read_json_file(dir + "/summary.json");
  d.present = true;
  std::set<std::string> before, now;
  for (const auto& f : base.at("flags")) before.insert(flag_key(f));
  for (const auto& f : summary.at("flags")) {
    now.insert(flag_key(f));
    if (!before.count(flag_key(f))) d.appeared.push_back(f);
  }
  for (const auto& f : base.at("flags")) {
    if (!now.count(flag_key(f))) d.vanished.push_back(f);
  }
  for (const auto& [method, s] : summary.at("methods").items()) {
    if (!base.at("methods").contains(method)) continue;
    const Json& b = base["methods"][method];
    auto ratio = [](const Json& x, const Json& y) {
      return x.is_number() && y.is_number() && y.get<double>() > 0
                 ? Json(x.get<double>() / y.get<double>())
                 : Json();
    };
    const Json time_ratio = ratio(s.at("median_time_s"), b.at("median_time_s"));
    const Json error_ratio = ratio(s.at("worst_error"), b.at("worst_error"));
    const double tolerance = s.value("tolerance_s_max", 0.0);
    const bool slower = time_ratio.is_number() && time_ratio.get<double>() > 2.0;
    const bool less_accurate =
        s.at("worst_error").is_number() && b.at("worst_error").is_number() &&
        s["worst_error"].get<double>() > 10.0 * b["worst_error"].get<double>() &&
        s["worst_error"].get<double>() > tolerance / 100.0;
    d.methods[method] = {{"median_time_ratio", time_ratio},
                         {"worst_error_ratio", error_ratio},
                         {"worst_error_before", b.at("worst_error")},
                         {"worst_error_now", s.at("worst_error")},
                         {"ok_before", b.at("ok")},
                         {"ok_now", s.at("ok")},
                         {"speed_regression", slower},
                         {"accuracy_regression", less_accurate}};
  }
  return d;
}

Table flag_table(const std::vector<const Flag*>& flags) {
  Table t{{"case", "method", "kind", "size", "tolerance", "detail"}, {}};
  for (std::size_t i = 0; i < flags.size() && i < kListedFlags; ++i) {
    const Flag& f = *flags[i];
    t.rows.push_back({f.case_id, f.method, f.kind, sci(f.size), sci(f.tolerance), f.detail});
  }
  return t;
}

}  // namespace

std::string default_registry_path() {
  return ARCVERIFY_REGISTRY;
}

ReportOutcome write_report(const ReportOptions& options) {
  const std::string out_dir = options.out_dir.empty() ? options.results_dir : options.out_dir;
  const Json manifest = read_json_file(options.results_dir + "/manifest.json");
  auto rows = read_results(options.results_dir + "/results.jsonl");
  std::map<std::string, ToleranceOverride> overrides;
  if (manifest.contains("grid") && manifest["grid"].contains("text")) {
    overrides = parse_grid(manifest["grid"]["text"].get<std::string>(),
                           manifest["grid"].value("source", "grid"))
                    .tolerances;
  }
  const std::string registry_path =
      options.registry_path.empty() ? default_registry_path() : options.registry_path;
  const Comparison cmp = compare(std::move(rows), overrides, load_registry(registry_path));
  fs::create_directories(out_dir);

  ReportOutcome outcome;
  outcome.new_flags = cmp.new_flags;
  outcome.known_flags = cmp.known_flags;
  for (const auto& k : cmp.registry) outcome.stale_findings += k.matched == 0;
  const bool complete = manifest.value("complete", false);
  outcome.verdict =
      cmp.new_flags == 0
          ? fmt::format("PASS: no new flags ({} known flags, all expected by the registry)",
                        cmp.known_flags)
          : fmt::format("FAIL: {} new flags ({} known)", cmp.new_flags, cmp.known_flags);
  if (!complete) outcome.verdict += "; the sweep is incomplete (resume it)";

  // summary.json first: the baseline diff and the documents read from it.
  Json summary;
  summary["verdict"] = outcome.verdict;
  summary["new_flags"] = cmp.new_flags;
  summary["known_flags"] = cmp.known_flags;
  summary["results"] = cmp.rows.size();
  Json methods = Json::object();
  for (const auto& m : cmp.method_order) {
    const auto& s = cmp.methods.at(m);
    auto num = [](double v) { return std::isfinite(v) ? Json(v) : Json(); };
    methods[m] = {{"results", s.results},
                  {"ok", s.ok},
                  {"worst_error", num(s.worst_error)},
                  {"median_error", num(s.median_error)},
                  {"worst_violation", num(s.worst_violation)},
                  {"median_time_s", num(s.median_time_s)},
                  {"total_time_s", s.total_time_s},
                  {"new_flags", s.new_flags},
                  {"known_flags", s.known_flags},
                  {"tolerance_s_max", num(s.tolerance_s_max)},
                  {"tolerance_feasibility", num(s.tolerance_feasibility)}};
  }
  summary["methods"] = methods;
  Json flags = Json::array();
  for (const auto& f : cmp.flags) flags.push_back(flag_json(f));
  summary["flags"] = flags;
  Json registry = Json::array();
  for (const auto& k : cmp.registry) {
    registry.push_back(
        {{"id", k.id}, {"reason", k.reason}, {"matched", k.matched}, {"stale", k.matched == 0}});
  }
  summary["registry"] = registry;
  Json tolerance_list = Json::object();
  for (const auto& t : tol::method_tolerances) {
    const auto eff = tolerances_for(t.method, overrides);
    tolerance_list[t.method] = {{"s_max_rel", eff.s_max_rel}, {"feasibility", eff.feasibility}};
  }
  summary["tolerances"] = {{"methods", tolerance_list},
                           {"end_velocity_rel", check_tol::end_velocity_rel},
                           {"consistency_exact", check_tol::consistency_exact},
                           {"certified_interval_width", tol::certified_interval_width}};
  summary["manifest"] = manifest;
  const BaselineDiff baseline = diff_baseline(options.baseline_dir, summary);
  if (baseline.present) {
    summary["baseline"] = {
        {"dir", options.baseline_dir},          {"appeared", baseline.appeared.size()},
        {"vanished", baseline.vanished.size()}, {"appeared_flags", baseline.appeared},
        {"vanished_flags", baseline.vanished},  {"methods", baseline.methods}};
  }

  // Plots.
  Plotter plotter;
  std::vector<Plot> plots;
  if (plotter.available()) {
    for (auto make : {+[](Plotter&p, const Comparison&) { return figure2(p); },
                      +[](Plotter&p, const Comparison&c) { return regime_map(p, c); },
                      +[](Plotter&p, const Comparison&c) { return error_maps(p, c); },
                      +[](Plotter&p, const Comparison&c) { return time_per_method(p, c); }}) {
      if (auto plot = make(plotter, cmp)) plots.push_back(std::move(*plot));
    }
  }
  outcome.plots_written = plotter.available() && plots.size() == 4;
  if (!outcome.plots_written) {
    outcome.plot_problem =
        plotter.problem().empty() ? "some plots could not be drawn" : plotter.problem();
  }
  summary["plots"] = {{"written", plots.size()}, {"problem", outcome.plot_problem}};

  // The document.
  Document doc;
  doc.title = "arcverify report";
  doc.paragraph("**" + outcome.verdict + "**");
  doc.paragraph(fmt::format(
      "Run: grid `{}` (hash `{}`), {} results over {} methods; shard {}/{}; jobs {}; host `{}`; "
      "{} to {}. arcverify {} ({}).",
      manifest["grid"].value("source", "?"), manifest["grid"].value("hash", "?"), cmp.rows.size(),
      cmp.method_order.size(), manifest["shard"].value("k", 1), manifest["shard"].value("n", 1),
      manifest.value("jobs", 0), manifest.value("host", "?"), manifest.value("start", "?"),
      manifest["end"].is_string() ? manifest["end"].get<std::string>()
                                  : std::string("(not finished)"),
      manifest["versions"].value("arcverify", "?"),
      manifest["versions"].value("git_revision", "?")));
  doc.paragraph(
      "Every result is compared with `certified`, the certified optimum of the two-term problem "
      "(an interval of relative width <= 1e-12 whose lower end is certified feasible on the whole "
      "interval). Feasibility of every method is the certified maximum of |a|/phi over the "
      "continuous interval, never an optimizer's grid.");

  doc.heading("Summary per method");
  Table summary_table{
      {"method", "results", "ok", "worst s_max error", "median s_max error", "worst violation",
       "median time", "tolerance (s_max / feas.)", "new flags", "known flags"},
      {}};
  for (const auto& m : cmp.method_order) {
    const auto& s = cmp.methods.at(m);
    const bool has_tol = std::isfinite(s.tolerance_s_max) && s.tolerance_s_max > 0;
    summary_table.rows.push_back(
        {m, std::to_string(s.results), std::to_string(s.ok),
         m == "paper_printed" ? "(errata)" : sci(s.worst_error),
         m == "paper_printed" ? "(errata)" : sci(s.median_error), sci(s.worst_violation),
         seconds(s.median_time_s),
         has_tol ? sci(s.tolerance_s_max) + " / " + sci(s.tolerance_feasibility) : "-",
         std::to_string(s.new_flags), std::to_string(s.known_flags)});
  }
  doc.table(summary_table);

  std::vector<const Flag*> new_flags, known_flags;
  for (const auto& f : cmp.flags) (f.known() ? known_flags : new_flags).push_back(&f);
  doc.heading("New flags");
  if (new_flags.empty()) {
    doc.paragraph("None.");
  } else {
    doc.paragraph(fmt::format(
        "{} new flags{}; every one is in results.csv and summary.json.", new_flags.size(),
        new_flags.size() > kListedFlags ? fmt::format(" (the first {} listed)", kListedFlags)
                                        : ""));
    doc.table(flag_table(new_flags));
  }

  doc.heading("Known findings");
  doc.paragraph(
      "Flags the registry (" + registry_path +
      ") expects, each with its reason; they do not fail a run. Every one is in results.csv and "
      "summary.json.");
  std::map<std::string, std::string> example;
  for (const Flag* f : known_flags) {
    if (!example.count(f->known_id)) example[f->known_id] = f->case_id + " (" + f->method + ")";
  }
  Table known{{"finding", "flags matched", "for example", "reason"}, {}};
  std::string stale;
  for (const auto& k : cmp.registry) {
    known.rows.push_back(
        {k.id, std::to_string(k.matched), example.count(k.id) ? example[k.id] : "-", k.reason});
    if (k.matched == 0) stale += (stale.empty() ? "" : ", ") + k.id;
  }
  doc.table(known);
  doc.paragraph(stale.empty()
                    ? "No stale registry entries."
                    : "Stale registry entries (matched nothing in this run): " + stale + ".");

  doc.heading("The paper's errata");
  std::map<std::string, std::pair<long long, double>> bites;
  long long printed_cases = 0;
  for (const auto& row : cmp.rows) printed_cases += row.result.method == "paper_printed";
  for (const auto& f : cmp.flags) {
    if (f.kind != "erratum") continue;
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

  doc.heading("Plots");
  if (!outcome.plot_problem.empty()) {
    doc.paragraph("**Plots not written: " + outcome.plot_problem +
                  ".** The rest of the report is complete.");
  }
  for (const auto& p : plots) {
    doc.heading(p.title, 3);
    doc.plot(p);
  }

  if (baseline.present) {
    doc.heading("Changes since the baseline");
    doc.paragraph(fmt::format("Baseline `{}`: {} flags appeared, {} vanished.",
                              options.baseline_dir, baseline.appeared.size(),
                              baseline.vanished.size()));
    Table changes{{"method", "ok before → now", "worst error before → now", "median time ratio",
                   "regression"},
                  {}};
    for (const auto& [m, c] : baseline.methods.items()) {
      auto text = [](const Json& j) {
        return j.is_number() ? sci(j.get<double>()) : std::string("-");
      };
      std::string regression;
      if (c["accuracy_regression"].get<bool>()) regression += "accuracy ";
      if (c["speed_regression"].get<bool>()) regression += "speed";
      changes.rows.push_back({m, c["ok_before"].dump() + " → " + c["ok_now"].dump(),
                              text(c["worst_error_before"]) + " → " + text(c["worst_error_now"]),
                              c["median_time_ratio"].is_number()
                                  ? fmt::format("{:.2f}", c["median_time_ratio"].get<double>())
                                  : "-",
                              regression.empty() ? "none" : regression});
    }
    doc.table(changes);
    for (const auto& [title, list] :
         {std::pair{"Appeared", &baseline.appeared}, std::pair{"Vanished", &baseline.vanished}}) {
      if (list->empty()) continue;
      Table t{{"case", "method", "kind", "detail", "known"}, {}};
      for (std::size_t i = 0; i < list->size() && i < kListedFlags; ++i) {
        const Json& f = (*list)[i];
        t.rows.push_back({f["case_id"], f["method"], f["kind"], f["detail"],
                          f["known"].get<bool>() ? "known" : "new"});
      }
      doc.heading(title, 3);
      doc.table(t);
    }
  }

  doc.heading("Tolerances");
  Table tolerances{{"check", "method", "tolerance", "meaning"}, {}};
  for (const auto& t : tol::method_tolerances) {
    const auto eff = tolerances_for(t.method, overrides);
    tolerances.rows.push_back({"s_max_error, lambda1_error, lambda2_error", t.method,
                               sci(eff.s_max_rel), "relative error against certified"});
    tolerances.rows.push_back(
        {"infeasible", t.method, sci(eff.feasibility), "certified max |a|/phi - 1"});
  }
  tolerances.rows.push_back(
      {"end_velocity", "all", sci(check_tol::end_velocity_rel), "|v(t_f)| t_f / s_max(certified)"});
  tolerances.rows.push_back({"consistency", "closed_form, certified",
                             sci(check_tol::consistency_exact),
                             "equal (n, kappa): spread of lambda2 t_f^(n-1)"});
  tolerances.rows.push_back({"consistency", "optimizers", "2 x s_max tolerance",
                             "equal (n, kappa): spread of lambda2 t_f^(n-1)"});
  tolerances.rows.push_back({"erratum", "paper_printed", sci(tol::closed_form_vs_certified),
                             "printed against corrected value"});
  tolerances.rows.push_back({"status", "all but paper_printed", "ok", "the method's own verdict"});
  doc.table(tolerances);

  doc.heading("Manifest");
  Json shown = manifest;
  shown.erase("options");
  std::string grid_text;
  if (shown.contains("grid") && shown["grid"].contains("text")) {
    grid_text = shown["grid"]["text"].get<std::string>();
    shown["grid"].erase("text");
  }
  doc.preformatted(shown.dump(2));
  if (!grid_text.empty()) {
    doc.heading("Grid", 3);
    doc.preformatted(grid_text);
  }
  doc.heading("Method options", 3);
  doc.preformatted(manifest.contains("options") ? manifest["options"].dump(2) : "{}");

  // Write everything.
  write_text(out_dir + "/report.md", to_markdown(doc));
  write_text(out_dir + "/report.html", to_html(doc));
  write_json_atomically(out_dir + "/summary.json", summary);

  {
    std::ofstream csv(out_dir + "/results.csv", std::ios::trunc);
    csv << "case_id,n,tf,phi,c,kappa,method,status,lambda1,lambda2,s_max,max_accel_ratio,"
           "max_accel_at,end_velocity,active_bound,iterations,evaluations,wall_time_s,"
           "s_max_rel_error,lambda1_rel_error,lambda2_rel_error,violation,flags,new_flags,"
           "message\n";
    for (std::size_t i = 0; i < cmp.rows.size(); ++i) {
      const auto& row = cmp.rows[i];
      const auto& r = row.result;
      const auto& e = cmp.errors[i];
      csv << csv_field(row.case_id) << ',' << row.problem.n << ',' << number_text(row.problem.tf)
          << ',' << number_text(row.problem.phi) << ',' << number_text(row.problem.c) << ','
          << number_text(kappa(row.problem)) << ',' << r.method << ',' << to_string(r.status) << ','
          << number_text(r.lambda1) << ',' << number_text(r.lambda2) << ',' << number_text(r.s_max)
          << ',' << number_text(r.max_accel_ratio) << ',' << number_text(r.max_accel_at) << ','
          << number_text(r.end_velocity) << ','
          << (r.active_bound == ActiveBound::unknown ? "" : std::string(to_string(r.active_bound)))
          << ',' << r.iterations << ',' << r.evaluations << ',' << number_text(r.wall_time_s) << ','
          << number_text(e.s_max_rel) << ',' << number_text(e.lambda1_rel) << ','
          << number_text(e.lambda2_rel) << ',' << number_text(e.violation) << ',' << e.flags << ','
          << e.new_flags << ',' << csv_field(r.message) << '\n';
    }
    if (!csv) throw std::runtime_error("cannot write results.csv");
  }

  {
    std::map<std::string, std::vector<const Flag*>> by_row;
    for (const auto& f : cmp.flags) by_row[f.case_id + '\x1f' + f.method].push_back(&f);
    std::ostringstream junit;
    junit << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"arcverify\" tests=\""
          << cmp.rows.size() << "\" failures=\"" << cmp.new_flags << "\">\n";
    for (const auto& m : cmp.method_order) {
      long long tests = 0, failures = 0, skipped = 0;
      std::ostringstream cases;
      for (const auto& row : cmp.rows) {
        if (row.result.method != m) continue;
        ++tests;
        cases << "    <testcase classname=\"arcverify." << escape_xml(m) << "\" name=\""
              << escape_xml(row.case_id) << "\" time=\"" << row.result.wall_time_s << "\"";
        const auto it = by_row.find(row.case_id + '\x1f' + m);
        if (it == by_row.end()) {
          cases << "/>\n";
          continue;
        }
        std::vector<const Flag*> fresh;
        for (const Flag* f : it->second) {
          if (!f->known()) fresh.push_back(f);
        }
        cases << ">\n";
        if (!fresh.empty()) {
          ++failures;
          std::string text;
          for (const Flag* f : fresh) {
            text += fmt::format("{}: {} (tolerance {}) {}\n", f->kind, sci(f->size),
                                sci(f->tolerance), f->detail);
          }
          cases << "      <failure message=\"" << escape_xml(fresh.front()->kind) << "\">"
                << escape_xml(text) << "</failure>\n";
        } else {
          ++skipped;
          const Flag* f = it->second.front();
          cases << "      <skipped message=\""
                << escape_xml("known: " + f->known_id + ": " + f->known_reason) << "\"/>\n";
        }
        cases << "    </testcase>\n";
      }
      junit << "  <testsuite name=\"arcverify." << escape_xml(m) << "\" tests=\"" << tests
            << "\" failures=\"" << failures << "\" skipped=\"" << skipped << "\">\n"
            << cases.str() << "  </testsuite>\n";
    }
    junit << "</testsuites>\n";
    write_text(out_dir + "/junit.xml", junit.str());
  }
  for (const char* f : {"report.md", "report.html", "results.csv", "summary.json", "junit.xml"}) {
    outcome.files.push_back(out_dir + "/" + f);
  }
  return outcome;
}

}  // namespace arcverify::reports
