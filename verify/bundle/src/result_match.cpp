#include "result_match.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "arcverify/compare/check_tolerances.hpp"
#include "arcverify/results/result_line.hpp"

namespace arcverify::bundle::detail {
namespace {

enum class Rule { relative, feasibility, end_velocity, not_judged, equal };

Rule rule_of(const std::string& field) {
  for (const char* f : {"lambda1", "lambda2", "s_max", "lambda2_interval", "s_bracket",
                        "example_s_max", "claimed_s_max"}) {
    if (field == f) return Rule::relative;
  }
  for (const char* f :
       {"message", "iterations", "evaluations", "exchange_rounds", "nodes", "max_accel_at"}) {
    if (field == f) return Rule::not_judged;
  }
  if (field == "max_accel_ratio") return Rule::feasibility;
  if (field == "end_velocity") return Rule::end_velocity;
  return Rule::equal;
}

double number_of(const Json& j) {
  return j.is_number() ? j.get<double>() : std::numeric_limits<double>::quiet_NaN();
}

// The largest change over a number or a pair of numbers, scaled; NaN when their shapes differ or
// one side has no number where the other has.
double largest_change(const Json& a, const Json& b, double scale_of_a(double)) {
  if (a.is_array() && b.is_array() && a.size() == b.size()) {
    double worst = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      const double c = largest_change(a[i], b[i], scale_of_a);
      if (!(c <= worst)) worst = c;
    }
    return worst;
  }
  const double x = number_of(a), y = number_of(b);
  if (std::isnan(x) && std::isnan(y) && !a.is_number() && !b.is_number()) return 0.0;
  const double change = std::abs(y - x);
  return change == 0.0 ? 0.0 : change / scale_of_a(x);  // 0 and -0 differ in bits, not in value
}

// The same value written with its object keys in another order (a file rewritten by another
// JSON writer) is the same value.
bool same_value(const Json& a, const Json& b) {
  if (a.dump() == b.dump()) return true;
  if (!a.is_structured() || !b.is_structured()) return false;
  return nlohmann::json::parse(a.dump()) == nlohmann::json::parse(b.dump());
}

std::string text_of(const Json& j) {
  return j.is_string() ? j.get<std::string>() : j.dump();
}

FieldDifference judge(const std::string& field, const Json& a, const Json& b,
                      const MethodTolerance& tol, const ResultRow& recorded) {
  FieldDifference d{field, text_of(a), text_of(b), "must be equal", true};
  switch (rule_of(field)) {
    case Rule::relative: {
      const double change = largest_change(
          a, b, +[](double x) { return std::abs(x); });
      d.tolerance = fmt::format("s_max_rel = {:g} (change {:.3g})", tol.s_max_rel, change);
      d.beyond = !(change <= tol.s_max_rel);
      break;
    }
    case Rule::feasibility: {
      const double change = largest_change(
          a, b, +[](double) { return 1.0; });
      d.tolerance = fmt::format("feasibility = {:g} (change {:.3g})", tol.feasibility, change);
      d.beyond = !(change <= tol.feasibility);
      break;
    }
    case Rule::end_velocity: {
      const double tf = recorded.problem.tf;
      const double s_max = std::abs(recorded.result.s_max);
      const double change = largest_change(
                                a, b, +[](double) { return 1.0; }) *
                            tf / s_max;
      d.tolerance = fmt::format("end_velocity_rel = {:g} (change {:.3g})",
                                check_tol::end_velocity_rel, change);
      d.beyond = !(change <= check_tol::end_velocity_rel);
      break;
    }
    case Rule::not_judged:
      d.tolerance = "not judged";
      d.beyond = false;
      break;
    case Rule::equal:
      break;
  }
  return d;
}

// The recorded line as verify/results reads it: the case and the fields a rule needs.
ResultRow typed_row(const Json& line) {
  try {
    return row_from_line(line);
  } catch (const std::exception& e) {
    throw InvalidInput(std::string("not a result line: ") + e.what());
  }
}

}  // namespace

std::string tolerance_name(const std::string& method, const MethodTolerance& tolerance) {
  return fmt::format("{}'s s_max_rel = {:g}, feasibility = {:g}; end_velocity_rel = {:g}", method,
                     tolerance.s_max_rel, tolerance.feasibility, check_tol::end_velocity_rel);
}

ResultDifference match_results(const Json& recorded, const Json& now,
                               const MethodTolerance& tolerance) {
  if (!recorded.is_object() || !now.is_object()) {
    throw InvalidInput("a result line is not a JSON object");
  }
  const ResultRow row = typed_row(recorded);
  ResultDifference out{row.case_id, row.result.method, Agreement::identical, "", {}};
  out.tolerance = tolerance_name(out.method, tolerance);
  const Json absent;  // null: a field one side lacks
  for (const auto& [field, value] : recorded.items()) {
    if (field == "wall_time_s") continue;
    const auto it = now.find(field);
    const Json& other = it == now.end() ? absent : *it;
    if (!same_value(value, other)) out.fields.push_back(judge(field, value, other, tolerance, row));
  }
  for (const auto& [field, value] : now.items()) {
    if (field != "wall_time_s" && !recorded.contains(field)) {
      out.fields.push_back(judge(field, absent, value, tolerance, row));
    }
  }
  if (!out.fields.empty()) {
    bool beyond = false;
    for (const auto& f : out.fields) beyond = beyond || f.beyond;
    out.agreement = beyond ? Agreement::differ : Agreement::within_tolerance;
  }
  return out;
}

}  // namespace arcverify::bundle::detail
