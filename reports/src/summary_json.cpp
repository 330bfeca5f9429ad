#include "summary_json.hpp"

#include <cmath>

#include "arcverify/compare/checks.hpp"
#include "arcverify/methods/catalogue.hpp"

namespace arcverify::reports {
namespace {

Json num(double v) {
  return std::isfinite(v) ? Json(v) : Json();
}

Json method_figures(const MethodSummary& s) {
  return {{"results", s.results},
          {"ok", s.ok},
          {"worst_error", num(s.worst_error)},
          {"median_error", num(s.median_error)},
          {"worst_violation", num(s.worst_violation)},
          {"median_time_s", num(s.median_time_s)},
          {"total_time_s", s.total_time_s},
          {"new_flags", s.new_flags},
          {"known_flags", s.known_flags},
          {"proved", s.proved},
          {"tolerance_s_max", num(s.tolerance_s_max)},
          {"tolerance_feasibility", num(s.tolerance_feasibility)}};
}

}  // namespace

Json flag_json(const Flag& f) {
  return Json{{"case_id", f.case_id},
              {"case", case_to_json(f.problem)},
              {"method", f.method},
              {"kind", check_name(f.kind)},
              {"detail", f.detail},
              {"size", num(f.size)},
              {"tolerance", num(f.tolerance)},
              {"known", f.known()},
              {"finding", f.known_id},
              {"over_bound", f.over_bound}};
}

Json summary_json(const Comparison& cmp, const Json& manifest, const std::string& verdict,
                  const ToleranceOverrides& overrides) {
  Json summary;
  summary["verdict"] = verdict;
  summary["new_flags"] = cmp.new_flags;
  summary["known_flags"] = cmp.known_flags;
  summary["results"] = cmp.rows.size();
  Json methods = Json::object();
  for (const auto& m : cmp.method_order) methods[m] = method_figures(cmp.methods.at(m));
  summary["methods"] = methods;
  Json flags = Json::array();
  for (const auto& f : cmp.flags) flags.push_back(flag_json(f));
  summary["flags"] = flags;
  Json registry = Json::array();
  for (const auto& k : cmp.registry) {
    registry.push_back({{"id", k.id},
                        {"reason", k.reason},
                        {"matched", k.matched},
                        {"bound", bound_text(k)},
                        {"allowed", k.allowed},
                        {"exceeded", k.exceeded},
                        {"stale", k.stale}});
  }
  summary["registry"] = registry;
  summary["tolerances"] = tolerances_json(overrides);
  summary["manifest"] = manifest;
  return summary;
}

}  // namespace arcverify::reports
