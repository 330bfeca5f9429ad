#pragma once
// Plots through gnuplot-iostream (gnuplot's svg terminal, no window). Each plot is rendered
// into a private temporary directory that is removed whatever happens, and returned as SVG
// text for inline embedding.
#include <optional>
#include <string>
#include <vector>

#include "arcverify/compare/comparison.hpp"

namespace arcverify::reports {

struct Plot {
  std::string id;  // stable anchor
  std::string title;
  std::string caption;
  std::string svg;  // <svg ...>...</svg>
};

// A gnuplot string literal for any text: single quotes (no escapes are interpreted inside, so
// no backquote or system() can run), a quote doubled, control characters made spaces. Use it
// for every title or label that comes from data; add `noenhanced` where markup must not apply.
std::string gnuplot_quote(const std::string& text);

class Plotter {
 public:
  // The gnuplot command: ARCVERIFY_GNUPLOT if set, else "gnuplot" found on PATH.
  Plotter();
  bool available() const { return available_; }
  const std::string& problem() const { return problem_; }
  // Runs a gnuplot script (terminal and output are set here); nullopt on failure, with
  // problem() saying why.
  std::optional<std::string> render(const std::string& script, int width, int height);

 private:
  std::string command_;
  bool available_ = false;
  std::string problem_;
};

// The paper's Fig. 2: distance, velocity and acceleration for n = 3, 4, 5 at t_f = 5 s,
// Phi = 1 m/s^2, c = 1 m, from the corrected closed form.
std::optional<Plot> figure2(Plotter& plotter);
std::optional<Plot> regime_map(Plotter& plotter, const Comparison& comparison);
std::optional<Plot> error_maps(Plotter& plotter, const Comparison& comparison);
std::optional<Plot> time_per_method(Plotter& plotter, const Comparison& comparison);

}  // namespace arcverify::reports
