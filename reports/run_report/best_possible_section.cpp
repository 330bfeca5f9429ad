#include "best_possible_section.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "arcverify/methods/best_possible.hpp"
#include "arcverify/methods/catalogue.hpp"
#include "plot_cells.hpp"

namespace arcverify::reports {
namespace {

// s/c of each family at one (n, kappa).
struct Point {
  double two_term = NAN, general = NAN, limit = NAN, transcription = NAN;
};

bool general_of_degree_n(const ResultRow& row) {
  return bound_kind_of(row.result.method) == BoundKind::polynomial &&
         polynomial_degree(row.result, row.problem) == row.problem.n;
}

std::map<int, std::map<double, Point>> collect(const Comparison& cmp) {
  std::map<int, std::map<double, Point>> by_n;  // n -> kappa -> point
  for (const auto& row : cmp.rows) {
    const auto& r = row.result;
    if (r.status != Status::ok || !std::isfinite(r.s_max)) continue;
    Point& p = by_n[row.problem.n][kappa(row.problem)];
    const double s = r.s_max / row.problem.c;
    const auto role = role_of(r.method);
    if (role == MethodRole::reference) p.two_term = s;
    if (bound_kind_of(r.method) == BoundKind::limit) p.limit = s;
    if (bound_kind_of(r.method) == BoundKind::transcription) p.transcription = s;
    if (general_of_degree_n(row)) {
      p.general = std::isnan(p.general) ? s : std::max(p.general, s);
    }
  }
  return by_n;
}

std::string share_range(const std::map<double, Point>& points, double Point::*family) {
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& [k, p] : points) {
    const double share = p.*family / p.limit;
    if (!std::isfinite(share)) continue;
    lo = std::min(lo, share), hi = std::max(hi, share);
  }
  return std::isfinite(lo) ? fmt::format("{:.1f} % - {:.1f} %", 100 * lo, 100 * hi) : "-";
}

std::string value(double v) {
  return std::isfinite(v) ? fmt::format("{:.6g}", v) : "-";
}

}  // namespace

bool has_best_possible(const Comparison& cmp) {
  for (const auto& [method, s] : cmp.methods) {
    if (s.ok > 0 && bound_kind_of(method) == BoundKind::limit) return true;
  }
  return false;
}

std::optional<Plot> best_possible_plot(Plotter& plotter, const Comparison& cmp) {
  if (!has_best_possible(cmp)) return std::nullopt;
  const auto by_n = collect(cmp);
  const PlotCells cells(cmp.cases);
  std::ostringstream script, data;
  script << "set logscale x\nset format x '10^{%L}'\nset grid\nset xlabel 'kappa = phi t_f^2 / c'\n"
            "set ylabel 's / s_{limit}'\nset yrange [0:1.05]\nset key outside right\nplot ";
  bool first = true;
  for (const auto& [n, points] : by_n) {
    for (const auto family : {&Point::two_term, &Point::general}) {
      std::ostringstream line;
      double last_cell = NAN;  // one point per kappa cell (plot_cells.hpp): the first in it
      for (const auto& [k, p] : points) {
        const double share = p.*family / p.limit;
        const double cell = cells.cell(n, k).second;
        if (!std::isfinite(share) || cell == last_cell) continue;
        line << k << ' ' << share << '\n';
        last_cell = cell;
      }
      if (line.str().empty()) continue;
      const bool two = family == &Point::two_term;
      script << (first ? "" : ", ") << "'-' w lp pt 7 ps 0.5 " << (two ? "dt 1" : "dt 2") << " lc "
             << n << " t '" << (two ? "two-term" : "degree-n polynomial") << " n = " << n << "'";
      data << line.str() << "e\n";
      first = false;
    }
  }
  script << "\n" << data.str();
  auto svg = plotter.render(script.str(), 900, 450);
  if (!svg) return std::nullopt;
  return Plot{"best-possible", "How far from the best possible",
              "The two-term optimum (solid) and the best polynomial of the same degree (dashed) "
              "as shares of the physical limit of any trajectory, against kappa, one colour "
              "per n.",
              *svg};
}

void best_possible_section(Document& doc, const Comparison& cmp) {
  if (!has_best_possible(cmp)) return;
  const auto by_n = collect(cmp);
  doc.heading("How far from the best possible");
  doc.paragraph(
      "The two-term optimum of the paper (certified), the best polynomial of the same degree "
      "(general_poly, general_poly_slsqp: the larger certified lower end) and the physical "
      "limit of any trajectory (closed form), as shares of the limit (docs/science.md §4); the "
      "transcription's share shows how close a direct discretization comes from below. At the "
      "kappa nearest the paper's example (kappa = 25) the values are s/c.");
  Table t{{"n", "kappa values", "two-term / limit", "degree-n polynomial / limit", "kappa near 25",
           "two-term s/c", "polynomial s/c", "limit s/c", "transcription / limit"},
          {}};
  for (const auto& [n, points] : by_n) {
    const auto near = std::min_element(points.begin(), points.end(), [](auto& a, auto& b) {
      return std::abs(std::log(a.first / 25)) < std::abs(std::log(b.first / 25));
    });
    t.rows.push_back({std::to_string(n), std::to_string(points.size()),
                      share_range(points, &Point::two_term), share_range(points, &Point::general),
                      value(near->first), value(near->second.two_term), value(near->second.general),
                      value(near->second.limit), share_range(points, &Point::transcription)});
  }
  doc.table(t);
  // The best n inside the two-term family, per kappa present for several n.
  std::map<double, std::pair<int, double>> best;  // kappa -> (n, s/c)
  for (const auto& [n, points] : by_n) {
    for (const auto& [k, p] : points) {
      if (!std::isfinite(p.two_term)) continue;
      auto [it, fresh] = best.try_emplace(k, n, p.two_term);
      if (!fresh && p.two_term > it->second.second) it->second = {n, p.two_term};
    }
  }
  std::set<int> best_n;
  for (const auto& [k, b] : best) best_n.insert(b.first);
  std::string list;
  for (int n : best_n) list += (list.empty() ? "" : ", ") + std::to_string(n);
  doc.paragraph(fmt::format("Best n inside the two-term family, over the {} kappa values: {}.",
                            best.size(), list.empty() ? "-" : list));
}

}  // namespace arcverify::reports
