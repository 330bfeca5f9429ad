#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "arcverify/methods/catalogue.hpp"
#include "arcverify/reports/report.hpp"
#include "arcverify/results/atomic_file.hpp"
#include "arcverify/results/output_directory.hpp"
#include "arcverify/solver/certified.hpp"
#include "arcverify/solver/closed_form.hpp"
#include "arcverify/solver/errata.hpp"
#include "arcverify/solver/tolerances.hpp"
#include "document.hpp"
#include "plots.hpp"
#include "text_format.hpp"

namespace arcverify::reports {
namespace {

std::string num(double v) {
  return std::isfinite(v) ? fmt::format("{:.15g}", v) : "-";
}

// The reader's next question (docs/science.md §4) at the example: how far its best, n = 3, is from
// the best polynomial of each degree and from the physical limit of any trajectory.
std::string best_possible_line() {
  const Problem example{3, 5.0, 1.0, 1.0};
  const MethodResult limit = run_method(*find_method("physical_limit"), example, {});
  const MethodResult two_term = run_method(*find_method(reference_method()), example, {});
  std::string polynomials;
  for (int degree : {3, 4, 5}) {
    OptionOverrides o;
    add_override(o, "general_poly_slsqp.degree=" + std::to_string(degree));
    const MethodResult r = run_method(*find_method("general_poly_slsqp"), example, o);
    polynomials += fmt::format("{}{}", polynomials.empty() ? "" : ", ",
                               r.status == Status::ok ? fmt::format("{:.5g}", r.s_max) : "-");
  }
  return fmt::format(
      "BEST POSSIBLE: the example's best, {:.5g} m (n = 3), is {:.1f} % of the physical limit "
      "{:.5g} m (any trajectory); the best polynomials of degree 3, 4, 5 reach {} m",
      two_term.s_max, 100 * two_term.s_max / limit.s_max, limit.s_max, polynomials);
}

// Each erratum where it bites: the paper's own example hides two of them (phi/c = 1, c = 1);
// `shown` counts those that bite off the example.
Table errata_table(int& shown) {
  Table errata{{"erratum", "equations", "case", "quantity", "printed", "corrected", "bites"}, {}};
  for (const Problem& p : {Problem{4, 5, 1, 1}, Problem{4, 5, 4, 2}}) {
    for (const auto& e : check_errata(p)) {
      errata.rows.push_back({e.id, e.equations,
                             fmt::format("n={} tf={} phi={} c={}", p.n, p.tf, p.phi, p.c),
                             e.quantity, num(e.printed), num(e.corrected), e.bites ? "yes" : "no"});
      shown += e.bites && p.phi == 4;
    }
  }
  return errata;
}

}  // namespace

PaperOutcome write_paper(const std::string& out_dir) {
  struct Example {
    int n;
    double lambda2, s_max;  // as stated in the paper's §3 (t_f = 5 s, Phi = 1, c = 1)
    const char* lambda2_text;
    const char* s_max_text;
  };
  const Example examples[] = {{3, 0.4, 10.0 / 3, "0.4", "10/3"},
                              {4, 1.0 / 15, 25.0 / 12, "1/15", "25/12"},
                              {5, 0.01, 1.25, "0.01", "5/4"}};
  PaperOutcome outcome;
  Document doc;
  doc.title = "arcverify: the paper's example and Fig. 2, reproduced";
  doc.html_name = "paper.html";
  Table t{{"n", "paper lambda2", "closed_form lambda2", "certified lambda2", "paper s_max [m]",
           "closed_form s_max", "certified s_max", "worst rel. difference", "max |a|/phi",
           "active bound"},
          {}};
  double worst = 0.0;
  bool feasible = true;
  for (const auto& e : examples) {
    const Problem p{e.n, 5.0, 1.0, 1.0};
    const auto closed = closed_form(p);
    const auto cert = certified(p);
    const double d = std::max({std::abs(closed.lambda2 - e.lambda2) / e.lambda2,
                               std::abs(cert.lambda2 - e.lambda2) / e.lambda2,
                               std::abs(closed.s_max - e.s_max) / e.s_max,
                               std::abs(cert.s_max - e.s_max) / e.s_max});
    worst = std::max(worst, d);
    feasible = feasible && closed.derived.max_accel.ratio <= 1.0 + tol::closed_form_feasibility;
    t.rows.push_back({std::to_string(e.n), e.lambda2_text, num(closed.lambda2), num(cert.lambda2),
                      e.s_max_text, num(closed.s_max), num(cert.s_max), sci(d),
                      num(closed.derived.max_accel.ratio),
                      std::string(to_string(closed.active_bound))});
  }
  outcome.reproduced = worst <= tol::closed_form_vs_certified && feasible;

  int shown = 0;
  const Table errata = errata_table(shown);
  outcome.verdict =
      outcome.reproduced
          ? fmt::format(
                "REPRODUCED: the corrected closed form and the certified reference give the "
                "paper's example (n = 3, 4, 5) to {} relative, feasible on the whole "
                "interval; {} errata of the printed formula shown",
                sci(worst), shown)
          : fmt::format(
                "NOT REPRODUCED: worst relative difference {} from the paper's example "
                "(tolerance {}){}",
                sci(worst), sci(tol::closed_form_vs_certified),
                feasible ? "" : "; the closed form is infeasible");
  doc.paragraph("**" + outcome.verdict + "**");
  outcome.best_possible = best_possible_line();
  doc.paragraph(outcome.best_possible);
  doc.heading("The example (paper §3: t_f = 5 s, Phi = 1 m/s^2, c = 1 m)");
  doc.table(t);
  doc.heading("The errata of the printed formula");
  for (const auto& e : check_errata({4, 5, 1, 1}))
    doc.paragraph("`" + e.id + "` " + e.equations + ": " + e.description);
  doc.table(errata);
  doc.heading("Fig. 2");
  Plotter plotter;
  if (auto fig = figure2(plotter)) {
    doc.plot(*fig);
    outcome.plots_written = true;
  } else {
    outcome.plot_problem = plotter.problem();
    doc.paragraph("**Fig. 2 not drawn: " + outcome.plot_problem + ".**");
  }
  make_output_directory(out_dir);
  write_text_atomically(out_dir + "/paper.md", to_markdown(doc));
  write_text_atomically(out_dir + "/paper.html", to_html(doc));
  outcome.files = {out_dir + "/paper.md", out_dir + "/paper.html"};
  return outcome;
}

}  // namespace arcverify::reports
