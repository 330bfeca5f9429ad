#include "profiles_section.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <sstream>

namespace arcverify::reports {
namespace {

bool is(const ProfileCurve& c, const std::string& profile) {
  return c.profile == profile;
}

// "0.93 [0.91, 0.95]": the curve at x (the last point at or below it, x's rounding in the grid
// forgiven) with its band.
std::string at(const ProfileCurve& c, double x) {
  const auto k = std::upper_bound(c.x.begin(), c.x.end(), x * (1 + 1e-9)) - c.x.begin();
  if (k == 0) return "-";
  const auto i = static_cast<std::size_t>(k - 1);
  return fmt::format("{:.3f} [{:.3f}, {:.3f}]", c.fraction[i], c.lo[i], c.hi[i]);
}

std::string data_block(const ProfileCurve& c, bool band) {
  std::ostringstream out;
  for (std::size_t k = 0; k < c.x.size(); ++k) {
    out << c.x[k] << ' ' << (band ? c.lo[k] : c.fraction[k]);
    if (band) out << ' ' << c.hi[k];
    out << '\n';
  }
  return out.str() + "e\n";
}

}  // namespace

std::optional<Plot> profile_plot(Plotter& plotter, const std::vector<ProfileCurve>& curves,
                                 const std::string& profile) {
  std::vector<const ProfileCurve*> drawn;
  for (const auto& c : curves) {
    if (is(c, profile)) drawn.push_back(&c);
  }
  if (drawn.empty()) return std::nullopt;
  const bool performance = profile == "performance";
  std::ostringstream script, data;
  script << "set key bottom right noenhanced\nset grid\nset yrange [0:1.02]\n"
         << "set style fill transparent solid 0.15 noborder\n"
         << (performance ? "set logscale x 2\nset xlabel 'tau (time / fastest time on the case)'\n"
                           "set ylabel 'share of cases solved within tau'\n"
                         : "set logscale x 10\nset format x '10^{%L}'\n"
                           "set xlabel 'eps (relative error of s_max)' noenhanced\n"
                           "set ylabel 'share of cases with error <= eps'\n")
         << "plot ";
  for (std::size_t i = 0; i < drawn.size(); ++i) {
    const int colour = static_cast<int>(i) + 1;
    script << (i ? ", " : "") << "'-' u 1:2:3 w filledcurves lc " << colour << " notitle, "
           << "'-' u 1:2 w steps lw 2 lc " << colour << " t " << gnuplot_quote(drawn[i]->method);
    data << data_block(*drawn[i], true) << data_block(*drawn[i], false);
  }
  script << "\n" << data.str();
  auto svg = plotter.render(script.str(), 900, 480);
  if (!svg) return std::nullopt;
  return performance
             ? Plot{"profile-performance", "Performance profile",
                    "Share of cases each method solves (status ok, no flag) within tau times the "
                    "fastest method's time on that case; a failure counts as never. Band: 95 % "
                    "bootstrap over cases (1,000 resamples, seed 1). Coordinates: profiles.csv.",
                    *svg}
             : Plot{"profile-accuracy", "Accuracy profile",
                    "Share of cases whose ok result has a relative s_max error <= eps against "
                    "the certified reference. Band: 95 % bootstrap over cases. Coordinates: "
                    "profiles.csv.",
                    *svg};
}

void profiles_section(Document& doc, const std::vector<ProfileCurve>& curves) {
  if (curves.empty()) return;
  doc.heading("Profiles");
  doc.paragraph(
      "Dolan-Moré performance profiles and accuracy profiles of the methods judged against the "
      "reference, each point with its 95 % bootstrap band over cases (1,000 resamples, seed 1). "
      "The plots are under Plots (`#profile-performance`, `#profile-accuracy`); every curve's "
      "coordinates are in `profiles.csv` (method, profile, x, fraction, lo, hi).");
  Table perf{{"method", "fastest (tau = 1)", "tau = 2", "tau = 10", "solved at all"}, {}};
  Table acc{{"method", "eps = 1e-12", "eps = 1e-8", "eps = 1e-4"}, {}};
  for (const auto& c : curves) {
    if (is(c, "performance")) {
      perf.rows.push_back({c.method, at(c, 1.0), at(c, 2.0), at(c, 10.0), at(c, c.x.back())});
    } else {
      acc.rows.push_back({c.method, at(c, 1e-12), at(c, 1e-8), at(c, 1e-4)});
    }
  }
  doc.paragraph("Performance: share of cases solved within tau times the fastest time.");
  doc.table(perf);
  doc.paragraph("Accuracy: share of cases with relative s_max error <= eps.");
  doc.table(acc);
}

}  // namespace arcverify::reports
