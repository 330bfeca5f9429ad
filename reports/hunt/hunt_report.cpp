#include "arcverify/reports/hunt_report.hpp"

#include <fmt/format.h>

#include <optional>
#include <sstream>

#include "arcverify/results/atomic_file.hpp"
#include "arcverify/results/shell_command.hpp"
#include "document.hpp"
#include "flag_reproduce_command.hpp"
#include "plots.hpp"

namespace arcverify::reports {
namespace {

Json case_json(const HuntCase& c) {
  const Problem p = c.problem();
  return {{"n", c.n}, {"tf", c.tf}, {"phi", p.phi}, {"c", c.c}, {"kappa", c.kappa}};
}

Json box_json(const HuntBox& b) {
  return {{"n", {b.n_lo, b.n_hi}},
          {"kappa", {b.kappa_lo, b.kappa_hi}},
          {"tf", {b.tf_lo, b.tf_hi}},
          {"c", {b.c_lo, b.c_hi}}};
}

Json finding_json(const Finding& f, const ReproduceContext& context) {
  return {
      {"kind", f.kind},
      {"known", f.known},
      {"case", case_json(f.original)},
      {"badness", f.badness},
      {"shrunk", {{"case", case_json(f.shrunk)}, {"kind", f.kind}, {"badness", f.shrunk_badness}}},
      {"reproduce", reproduce_command(f.shrunk.problem(), f.method, context)},
      {"reproduce_original", reproduce_command(f.original.problem(), f.method, context)}};
}

// Badness over (n, kappa) of every point judged for `method`, the findings marked: where the
// search looked, and what it found.
std::optional<Plot> badness_plot(Plotter& plotter, const HuntResult& hunt, const MethodHunt& m) {
  std::ostringstream points, found;
  for (const auto& e : hunt.evaluated) {
    for (const auto& v : e.verdicts) {
      if (v.method == m.method) {
        points << e.hunt_case.n << ' ' << e.hunt_case.kappa << ' ' << v.badness << '\n';
      }
    }
  }
  for (const auto& f : m.findings) found << f.original.n << ' ' << f.original.kappa << '\n';
  std::ostringstream script;
  script << "set logscale y\nset format y '10^{%L}'\nset grid\nset xlabel 'n'\n"
            "set ylabel 'kappa = phi t_f^2 / c'\nset cblabel 'badness'\nset palette rgb 33,13,10\n"
            "set key outside right\nplot '-' u 1:2:3 w p pt 7 ps 0.6 lc palette t 'evaluated'";
  if (!m.findings.empty()) script << ", '-' w p pt 6 ps 3 lw 2 lc 'black' t 'finding'";
  script << "\n" << points.str() << "e\n";
  if (!m.findings.empty()) script << found.str() << "e\n";
  auto svg = plotter.render(script.str(), 900, 450);
  if (!svg) return std::nullopt;
  return Plot{anchor_id("hunt-", m.method), "Badness of " + m.method + " over (n, kappa)",
              "Every case the hunt judged for " + m.method +
                  " (colour: badness, > 0 earns a flag; design.md §4.10); circled: its findings.",
              *svg};
}

Document hunt_document(const HuntResult& hunt, const Json& doc) {
  Document d;
  d.title = "arcverify hunt";
  d.html_name = "hunt.html";
  d.paragraph(fmt::format(
      "Seed {}, {} evaluations of at most {}{}, {:.1f} s. Box: n {}..{}, kappa {:g}..{:g}, t_f "
      "{:g}..{:g} s, c {:g}..{:g} m. **{} new findings.**",
      hunt.seed, hunt.evaluations, hunt.evaluations_limit,
      hunt.budget_cut ? " (cut by --budget-s)" : "", hunt.wall_time_s, hunt.box.n_lo, hunt.box.n_hi,
      hunt.box.kappa_lo, hunt.box.kappa_hi, hunt.box.tf_lo, hunt.box.tf_hi, hunt.box.c_lo,
      hunt.box.c_hi, hunt.new_findings()));
  Table methods{{"method", "evaluations", "best badness", "findings"}, {}};
  Table findings{{"method", "kind", "found at", "badness", "shrunk to", "reproduce"}, {}};
  for (const auto& m : hunt.methods) {
    methods.rows.push_back({m.method, std::to_string(m.evaluations),
                            fmt::format("{:.3g}", m.best_badness),
                            std::to_string(m.findings.size())});
  }
  for (const auto& m : doc.at("methods")) {
    for (const auto& f : m.at("findings")) {
      findings.rows.push_back(
          {m.at("method").get<std::string>(),
           f.at("kind").get<std::string>() + (f.at("known").get<bool>() ? " (known)" : ""),
           f.at("case").dump(), fmt::format("{:.3g}", f.at("badness").get<double>()),
           f.at("shrunk").at("case").dump(), f.at("reproduce").get<std::string>()});
    }
  }
  d.heading("Methods");
  d.table(methods);
  d.heading("Findings");
  if (findings.rows.empty()) {
    d.paragraph("None: no case judged earned a flag.");
  } else {
    d.table(findings);
  }
  d.heading("Where it looked");
  Plotter plotter;
  for (const auto& m : hunt.methods) {
    const auto plot = plotter.available() ? badness_plot(plotter, hunt, m) : std::nullopt;
    if (plot) {
      d.plot(*plot);
    } else {
      d.paragraph("No plot of " + m.method + ": " +
                  (plotter.problem().empty() ? "gnuplot failed" : plotter.problem()) + ".");
    }
  }
  return d;
}

HuntDocument::Case case_from(const Json& c) {
  return {c.at("n").get<int>(), c.at("tf").get<double>(), c.at("phi").get<double>(),
          c.at("c").get<double>(), c.at("kappa").get<double>()};
}

HuntDocument::Finding finding_from(const Json& f) {
  return {f.at("kind").get<std::string>(),
          f.at("known").get<bool>(),
          case_from(f.at("case")),
          f.at("badness").get<double>(),
          case_from(f.at("shrunk").at("case")),
          f.at("shrunk").at("badness").get<double>(),
          f.at("reproduce").get<std::string>()};
}

HuntBox box_from(const Json& b) {
  return {b.at("n").at(0).get<int>(),        b.at("n").at(1).get<int>(),
          b.at("kappa").at(0).get<double>(), b.at("kappa").at(1).get<double>(),
          b.at("tf").at(0).get<double>(),    b.at("tf").at(1).get<double>(),
          b.at("c").at(0).get<double>(),     b.at("c").at(1).get<double>()};
}

}  // namespace

HuntDocument hunt_document_from_json(const Json& j, const std::string& where) {
  try {
    HuntDocument d;
    d.seed = j.at("seed").get<std::uint64_t>();
    d.evaluations = j.at("evaluations").get<long long>();
    d.evaluations_limit = j.at("evaluations_limit").get<long long>();
    d.budget_cut = j.at("budget_cut").get<bool>();
    d.wall_time_s = j.at("wall_time_s").get<double>();
    d.box = box_from(j.at("box"));
    for (const auto& m : j.at("methods")) {
      HuntDocument::Method method{m.at("method").get<std::string>(),
                                  m.at("evaluations").get<long long>(),
                                  m.at("best_badness").get<double>(),
                                  case_from(m.at("best_case")),
                                  {}};
      for (const auto& f : m.at("findings")) method.findings.push_back(finding_from(f));
      d.methods.push_back(std::move(method));
    }
    return d;
  } catch (const Json::exception& e) {
    throw InvalidInput(where + ": not a hunt.json (" + e.what() + ")");
  }
}

Json write_hunt_report(const HuntResult& hunt, const Grid& grid, const std::string& registry_path,
                       const std::string& out_dir) {
  const ReproduceContext context = reproduce_context(grid, registry_path, this_program_word());
  Json methods = Json::array();
  for (const auto& m : hunt.methods) {
    Json findings = Json::array();
    for (const auto& f : m.findings) findings.push_back(finding_json(f, context));
    methods.push_back({{"method", m.method},
                       {"evaluations", m.evaluations},
                       {"best_badness", m.best_badness},
                       {"best_case", case_json(m.best_case)},
                       {"findings", findings}});
  }
  const Json doc = {{"seed", hunt.seed},
                    {"evaluations", hunt.evaluations},
                    {"evaluations_limit", hunt.evaluations_limit},
                    {"budget_cut", hunt.budget_cut},
                    {"wall_time_s", hunt.wall_time_s},
                    {"box", box_json(hunt.box)},
                    {"new_findings", hunt.new_findings()},
                    {"methods", methods}};
  write_json_atomically(out_dir + "/hunt.json", doc);
  const Document page = hunt_document(hunt, doc);
  write_text_atomically(out_dir + "/hunt.md", to_markdown(page));
  write_text_atomically(out_dir + "/hunt.html", to_html(page));
  return doc;
}

}  // namespace arcverify::reports
