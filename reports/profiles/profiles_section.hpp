#pragma once
// The report's "Profiles": the performance and accuracy profiles of profiles.hpp as two plots
// (each method a curve with its bootstrap band) and a table of points read off them; every
// curve's coordinates are in profiles.csv.
#include <optional>
#include <string>
#include <vector>

#include "document.hpp"
#include "plots.hpp"
#include "profiles.hpp"

namespace arcverify::reports {

// nullopt when no method is profiled or the render failed (plotter.problem() says why).
std::optional<Plot> profile_plot(Plotter& plotter, const std::vector<ProfileCurve>& curves,
                                 const std::string& profile);

// Adds nothing when no method is profiled.
void profiles_section(Document& doc, const std::vector<ProfileCurve>& curves);

}  // namespace arcverify::reports
