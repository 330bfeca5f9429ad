#include "plots.hpp"

#include <fmt/format.h>
#include <stdlib.h>
#include <unistd.h>

#include <gnuplot-iostream.h>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "arcverify/methods/catalogue.hpp"
#include "arcverify/solver/closed_form.hpp"
#include "arcverify/solver/trajectory.hpp"
#include "plot_cells.hpp"

namespace arcverify::reports {
namespace {

namespace fs = std::filesystem;

bool on_path(const std::string& name) {
  if (name.find('/') != std::string::npos) return access(name.c_str(), X_OK) == 0;
  const char* path = std::getenv("PATH");
  if (!path) return false;
  std::stringstream dirs(path);
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (!dir.empty() && access((dir + "/" + name).c_str(), X_OK) == 0) return true;
  }
  return false;
}

// Removes the directory when it goes out of scope, exception or not.
struct TempDir {
  std::string path;
  TempDir() {
    std::string tmpl = (fs::temp_directory_path() / "arcverify-plot-XXXXXX").string();
    if (mkdtemp(tmpl.data())) path = tmpl;
  }
  ~TempDir() {
    std::error_code ignored;
    if (!path.empty()) fs::remove_all(path, ignored);
  }
};

}  // namespace

std::string gnuplot_quote(const std::string& s) {
  std::string out = "'";
  for (char ch : s) {
    if (ch == '\'') {
      out += "''";
    } else {
      // A newline would end the command inside the string; control characters go with it.
      out += static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f ? ' ' : ch;
    }
  }
  return out + "'";
}

Plotter::Plotter() {
  const char* env = std::getenv("ARCVERIFY_GNUPLOT");
  command_ = env && *env ? env : "gnuplot";
  available_ = on_path(command_);
  if (!available_)
    problem_ = "gnuplot not found (looked for '" + command_ + "'" +
               (command_.find('/') == std::string::npos ? " on PATH" : "") +
               "; Debian: apt-get install gnuplot-nox)";
}

std::optional<std::string> Plotter::render(const std::string& script, int width, int height) {
  if (!available_) return std::nullopt;
  TempDir tmp;
  if (tmp.path.empty()) {
    problem_ = "cannot create a temporary directory for plots";
    return std::nullopt;
  }
  const std::string svg_path = tmp.path + "/plot.svg";
  const std::string err_path = tmp.path + "/gnuplot.err";
  {
    Gnuplot gp(command_ + " 2>" + err_path);
    gp << "set terminal svg size " << width << "," << height
       << " dynamic enhanced font 'Helvetica,12' background rgb 'white'\n";
    gp << "set output " << gnuplot_quote(svg_path) << "\n";
    gp << script << "\n";
    gp << "set output\n";
  }  // pclose: waits for gnuplot to finish
  std::ifstream in(svg_path);
  std::stringstream svg;
  svg << in.rdbuf();
  std::string text = svg.str();
  const std::size_t start = text.find("<svg");
  if (start == std::string::npos || text.find("</svg>") == std::string::npos) {
    std::ifstream err(err_path);
    std::stringstream e;
    e << err.rdbuf();
    problem_ = "gnuplot produced no SVG: " + e.str().substr(0, 300);
    return std::nullopt;
  }
  return text.substr(start);
}

std::optional<Plot> figure2(Plotter& plotter) {
  std::ostringstream data[3];
  for (int n : {3, 4, 5}) {
    const Problem p{n, 5.0, 1.0, 1.0};
    const auto r = closed_form(p);
    for (const auto& s : sample_profile(p, {r.lambda1, r.lambda2}, 201)) {
      data[0] << s.t << ' ' << s.s << '\n';
      data[1] << s.t << ' ' << s.v << '\n';
      data[2] << s.t << ' ' << s.a << '\n';
    }
    for (auto& d : data) d << "e\n";
  }
  std::ostringstream script;
  script << "set multiplot layout 1,3\nset grid\nset key top left\nset xlabel 't [s]'\n"
            "set title '(a) traveled distance'\nset ylabel 's [m]'\n"
            "plot '-' w l lw 2 t 'n = 3', '-' w l lw 2 t 'n = 4', '-' w l lw 2 t 'n = 5'\n"
         << data[0].str()
         << "set title '(b) velocity'\nset ylabel 'v [m/s]'\nset key top right\n"
            "plot '-' w l lw 2 t 'n = 3', '-' w l lw 2 t 'n = 4', '-' w l lw 2 t 'n = 5'\n"
         << data[1].str()
         << "set title '(c) acceleration |a|'\nset ylabel '|a| [m/s^2]'\n"
            "set yrange [0:1.45]\nset key top left maxrows 2\n"
            "plot '-' u 1:2 w l lw 2 lc 1 t '|a|, n = 3', '-' u 1:2 w l lw 2 lc 2 t '|a|, n = 4',"
            " '-' u 1:2 w l lw 2 lc 3 t '|a|, n = 5', 1 w l dt 2 lc 'black' t 'Phi'\n";
  script << data[2].str() << "unset multiplot\n";
  auto svg = plotter.render(script.str(), 1200, 400);
  if (!svg) return std::nullopt;
  return Plot{"fig2", "The paper's Fig. 2, reproduced",
              "Corrected closed form, t_f = 5 s, Phi = 1 m/s^2, c = 1 m; |a| reaches Phi and "
              "never exceeds it.",
              *svg};
}

// Which bound binds, per (n, kappa) cell: the one bound of its cases, or "mixed".
namespace {

// How the cells of a plot are made, for its caption.
std::string cell_words(const PlotCells& cells) {
  return cells.exact() ? "(n, kappa)"
                       : fmt::format(
                             "cell of {} logarithmic kappa bins (and n bins where n spans "
                             "more than {} values)",
                             PlotCells::bins, PlotCells::bins);
}

}  // namespace

std::optional<Plot> regime_map(Plotter& plotter, const Comparison& comparison) {
  const PlotCells cells(comparison.cases);
  std::map<std::pair<double, double>, std::set<std::string>> bounds;
  int n_min = 1000, n_max = 0;
  for (const auto& row : comparison.rows) {
    if (!has_role(row.result.method, MethodRole::reference) || row.result.status != Status::ok) {
      continue;
    }
    bounds[cells.cell(row.problem.n, kappa(row.problem))].insert(
        std::string(to_string(row.result.active_bound)));
    n_min = std::min(n_min, row.problem.n);
    n_max = std::max(n_max, row.problem.n);
  }
  if (bounds.empty()) return std::nullopt;
  std::map<std::string, std::ostringstream> by_bound;
  for (const auto& [cell, names] : bounds) {
    by_bound[names.size() == 1 ? *names.begin() : "mixed (cell of several)"] << cell.first << ' '
                                                                             << cell.second << '\n';
  }
  std::ostringstream script, curve;
  for (int n = std::max(3, n_min); n <= n_max; ++n) curve << n << ' ' << switch_kappa(n) << '\n';
  script << "set logscale y\nset format y '10^{%L}'\nset grid\nset xlabel 'n'\n"
            "set ylabel 'kappa = phi t_f^2 / c'\nset key outside right\n"
         << "set xrange [" << n_min - 0.5 << ":" << n_max + 0.5 << "]\nplot ";
  bool first = true;
  for (const auto& [bound, data] : by_bound) {
    script << (first ? "" : ", ") << "'-' w p pt 7 ps 0.7 t " << gnuplot_quote(bound)
           << " noenhanced";
    first = false;
  }
  script << ", '-' w l lw 2 lc 'black' t 'switch (closed form)'\n";
  for (const auto& [bound, data] : by_bound) script << data.str() << "e\n";
  script << curve.str() << "e\n";
  auto svg = plotter.render(script.str(), 900, 450);
  if (!svg) return std::nullopt;
  return Plot{"regime", "Regime map over (n, kappa)",
              "Which constraint binds at the certified optimum, found by the certified maximum "
              "(not assumed), per " +
                  cell_words(cells) +
                  "; the line is the closed form's switch sqrt(kappa) = (n-1) "
                  "((n-1)/(n-2))^(n-2).",
              *svg};
}

// The worst relative error of s_max per (method, cell), ok results only.
std::optional<Plot> error_maps(Plotter& plotter, const Comparison& comparison) {
  const PlotCells cells(comparison.cases);
  std::vector<std::string> methods;
  std::map<std::string, std::map<std::pair<double, double>, double>> worst;
  int n_min = 1000, n_max = 0;
  for (const auto& row : comparison.rows) {
    const auto& r = row.result;
    if (has_role(r.method, MethodRole::reference) || has_role(r.method, MethodRole::printed) ||
        has_role(r.method, MethodRole::bound)) {
      continue;
    }
    if (!worst.count(r.method)) methods.push_back(r.method);
    auto& by_cell = worst[r.method];
    n_min = std::min(n_min, row.problem.n);
    n_max = std::max(n_max, row.problem.n);
    const double e = row.errors.s_max_rel;
    if (r.status != Status::ok || !std::isfinite(e)) continue;
    const auto [it, fresh] = by_cell.emplace(cells.cell(row.problem.n, kappa(row.problem)), e);
    if (!fresh) it->second = std::max(it->second, e);
  }
  std::map<std::string, std::ostringstream> data;
  for (const auto& [m, by_cell] : worst) {
    auto& d = data[m];
    for (const auto& [cell, e] : by_cell) {
      d << cell.first << ' ' << cell.second << ' ' << std::log10(std::max(e, 1e-17)) << '\n';
    }
  }
  if (methods.empty()) return std::nullopt;
  // The report's method order, not the order the results arrived in.
  std::vector<std::string> ordered;
  for (const auto& m : comparison.method_order) {
    if (std::find(methods.begin(), methods.end(), m) != methods.end()) ordered.push_back(m);
  }
  methods = ordered;
  const int columns = std::min<int>(3, static_cast<int>(methods.size()));
  const int rows = (static_cast<int>(methods.size()) + columns - 1) / columns;
  std::ostringstream script;
  script << "set multiplot layout " << rows << "," << columns << "\n"
         << "set xrange [" << n_min - 0.5 << ":" << n_max + 0.5 << "]\n"
         << "set logscale y\nset format y '10^{%L}'\nset xlabel 'n'\nset ylabel 'kappa'\n"
            "set cbrange [-17:0]\nset cblabel 'log10 rel. error of s_max' noenhanced\n"
            "set palette defined (-17 '#2c7bb6', -12 '#abd9e9', -8 '#ffffbf', -4 '#fdae61', 0 "
            "'#d7191c')\n";
  for (const auto& m : methods) {
    script << "set title " << gnuplot_quote(m) << " noenhanced\n";
    const std::string d = data[m].str();
    if (d.empty()) {
      // An empty panel that gnuplot does not call an error (1/0 is "all points undefined").
      script << "set label 99 'no result judged' at graph 0.5, graph 0.5 center\n"
                "plot [][1:10] 5 lc rgb 'white' notitle\nunset label 99\n";
    } else {
      script << "plot '-' u 1:2:3 w p pt 5 ps 0.6 palette notitle\n" << d << "e\n";
    }
  }
  script << "unset multiplot\n";
  auto svg = plotter.render(script.str(), 1200, 360 * rows);
  if (!svg) return std::nullopt;
  return Plot{"errors", "Error per method over (n, kappa)",
              "The worst relative error of s_max against certified per " + cell_words(cells) +
                  ", ok results only (colour: log10; 1e-17 stands for 0).",
              *svg};
}

std::optional<Plot> time_per_method(Plotter& plotter, const Comparison& comparison) {
  std::ostringstream data;
  int i = 0;
  for (const auto& m : comparison.method_order) {
    const auto s = comparison.methods.find(m);
    if (s == comparison.methods.end() || s->second.time_quantiles.size() != 5) continue;
    const auto& q = s->second.time_quantiles;
    ++i;
    data << i << ' ' << q[0] << ' ' << q[1] << ' ' << q[2] << ' ' << q[3] << ' ' << q[4] << " \""
         << m << "\"\n";
  }
  if (i == 0) return std::nullopt;
  std::ostringstream script;
  script
      << "set logscale y\nset format y '10^{%L}'\nset grid y\nset ylabel 'wall time per case [s]'\n"
         "set xrange [0.3:"
      << i + 0.7
      << "]\nset boxwidth 0.5\nset xtics rotate by -30\n"
         "set style fill solid 0.3\nset xtics noenhanced\n"
         "plot '-' u 1:3:2:6:5:xticlabels(7) w candlesticks whiskerbars lc 1 t '10-90 % (min, "
         "max)',"
         " '-' u 1:4:4:4:4 w candlesticks lw 2 lc 'black' t 'median'\n"
      << data.str() << "e\n"
      << data.str() << "e\n";
  auto svg = plotter.render(script.str(), 900, 450);
  if (!svg) return std::nullopt;
  return Plot{"time", "Time per method", "Wall time per (case, method), this run's machine.", *svg};
}

}  // namespace arcverify::reports
