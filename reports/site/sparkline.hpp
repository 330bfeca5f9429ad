#pragma once
// Small plots of a series' key figures for the site's index (docs/design.md §7): SVG written
// here (no gnuplot), a panel per figure and a line per method across every run, so that an index
// of many long series stays quick to make and to open.
#include <string>
#include <vector>

#include "arcverify/history/trend.hpp"

namespace arcverify::reports {

// The index's key figures: ok rate, worst error, median time.
const std::vector<history::Figure>& key_figures();

// A hunt's series (design.md §4.10): its runs have a best badness, and its key figure is that.
bool is_hunt_series(const history::Trend& trend);

// One <svg> with a panel per key figure (a hunt's series: its best badness); empty when no
// figure has a value.
std::string sparklines(const history::Trend& trend);

}  // namespace arcverify::reports
