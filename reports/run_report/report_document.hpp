#pragma once
// The report as one document (rendered as report.md and report.html): verdict, run, summary per
// method, flags, known findings, errata, plots, baseline changes, tolerances, manifest.
#include <span>
#include <string>
#include <vector>

#include "arcverify/compare/checks.hpp"
#include "arcverify/compare/comparison.hpp"
#include "arcverify/results/manifest.hpp"
#include "baseline.hpp"
#include "document.hpp"
#include "flag_reproduce_command.hpp"
#include "profiles.hpp"
#include "triage.hpp"

namespace arcverify::reports {

struct ReportInputs {
  const Comparison& comparison;
  const Manifest& manifest;
  const std::string& verdict;
  const std::string& registry_path;
  const std::vector<Plot>& plots;
  const std::string& plot_problem;  // empty when every plot was drawn
  const BaselineDiff& baseline;
  const std::string& baseline_dir;
  const ToleranceOverrides& overrides;
  const std::vector<ProfileCurve>& profiles;
  const ReproduceContext& reproduce;  // each flag's command (flag_reproduce_command.hpp)
  const Triage& triage;
  std::span<const CheckSpec> checks = check_table();  // the tolerance table's rows
};

Document report_document(const ReportInputs& in);

}  // namespace arcverify::reports
