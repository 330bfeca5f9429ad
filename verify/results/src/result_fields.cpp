#include "arcverify/results/result_fields.hpp"

#include <climits>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace arcverify {
namespace {

Json number(double v) {
  return std::isfinite(v) ? Json(v) : Json(nullptr);
}

double number_or_nan(const Json& j) {
  return j.is_number() ? j.get<double>() : std::numeric_limits<double>::quiet_NaN();
}

std::pair<double, double> interval_from_json(const Json& j, const char* key) {
  if (!j.is_array() || j.size() != 2) {
    throw std::invalid_argument(std::string(key) + ": must be an array [lo, hi], got " + j.dump());
  }
  return {number_or_nan(j.at(0)), number_or_nan(j.at(1))};
}

}  // namespace

std::string number_text(double value) {
  return number(value).dump();
}

Json case_to_json(const Problem& p) {
  return Json{{"n", p.n}, {"tf", p.tf}, {"phi", p.phi}, {"c", p.c}, {"kappa", number(kappa(p))}};
}

Json options_to_json(const Options& options) {
  Json j = Json::object();
  for (const auto& option : options) {
    std::visit([&](const auto& v) { j[option.first] = v; }, option.second);
  }
  return j;
}

Json result_to_json(const MethodResult& r) {
  Json j{{"method", r.method},
         {"status", std::string(to_string(r.status))},
         {"message", r.message},
         {"lambda1", number(r.lambda1)},
         {"lambda2", number(r.lambda2)},
         {"s_max", number(r.s_max)},
         {"active_bound", r.active_bound == ActiveBound::unknown
                              ? Json(nullptr)
                              : Json(std::string(to_string(r.active_bound)))},
         {"max_accel_ratio", number(r.max_accel_ratio)},
         {"max_accel_at", number(r.max_accel_at)},
         {"end_velocity", number(r.end_velocity)},
         {"iterations", r.iterations},
         {"evaluations", r.evaluations},
         {"wall_time_s", r.wall_time_s},
         {"options", options_to_json(r.options)}};
  if (r.lambda2_interval) {
    j["lambda2_interval"] = {number(r.lambda2_interval->first), number(r.lambda2_interval->second)};
  }
  if (r.s_bracket) j["s_bracket"] = {number(r.s_bracket->first), number(r.s_bracket->second)};
  if (r.proved) j["proved"] = *r.proved;
  if (r.example_s_max) j["example_s_max"] = number(*r.example_s_max);
  if (r.claimed_s_max) j["claimed_s_max"] = number(*r.claimed_s_max);
  if (r.exchange_rounds) j["exchange_rounds"] = *r.exchange_rounds;
  if (r.node_count) j["nodes"] = *r.node_count;
  return j;
}

Json solve_to_json(const Problem& problem, const std::vector<MethodResult>& results) {
  Json list = Json::array();
  for (const auto& r : results) list.push_back(result_to_json(r));
  return Json{{"case", case_to_json(problem)}, {"results", list}};
}

namespace {

// An integer field: a JSON integer within [lo, hi]. A float there (6.7e33 iterations) would be
// converted out of range, which is undefined behaviour, not an error (fuzz_results' finding).
long long integer_of(const Json& v, const char* key, long long lo = LLONG_MIN,
                     long long hi = LLONG_MAX) {
  const bool fits =
      v.is_number_integer() &&
      (v.is_number_unsigned() ? v.get<unsigned long long>() <= static_cast<unsigned long long>(hi)
                              : v.get<long long>() >= lo && v.get<long long>() <= hi);
  if (!fits) {
    throw std::invalid_argument(std::string(key) + " must be an integer in [" + std::to_string(lo) +
                                ", " + std::to_string(hi) + "], got " + v.dump());
  }
  return v.get<long long>();
}

}  // namespace

Problem case_from_json(const Json& j) {
  return {static_cast<int>(integer_of(j.at("n"), "n", INT_MIN, INT_MAX)), j.at("tf").get<double>(),
          j.at("phi").get<double>(), j.at("c").get<double>()};
}

MethodResult result_from_json(const Json& j) {
  MethodResult r;
  r.method = j.at("method").get<std::string>();
  r.status = status_from_string(j.at("status").get<std::string>()).value_or(Status::failed);
  r.message = j.value("message", "");
  r.lambda1 = number_or_nan(j.at("lambda1"));
  r.lambda2 = number_or_nan(j.at("lambda2"));
  r.s_max = number_or_nan(j.at("s_max"));
  const auto& bound = j.at("active_bound");
  r.active_bound =
      bound.is_string()
          ? active_bound_from_string(bound.get<std::string>()).value_or(ActiveBound::unknown)
          : ActiveBound::unknown;
  r.max_accel_ratio = number_or_nan(j.at("max_accel_ratio"));
  r.max_accel_at = number_or_nan(j.at("max_accel_at"));
  r.end_velocity = number_or_nan(j.at("end_velocity"));
  r.iterations = j.contains("iterations") ? integer_of(j.at("iterations"), "iterations") : 0;
  r.evaluations = j.contains("evaluations") ? integer_of(j.at("evaluations"), "evaluations") : 0;
  r.wall_time_s = number_or_nan(j.at("wall_time_s"));
  for (const auto& [key, value] : j.at("options").items()) {
    if (value.is_number_integer()) {
      r.options.emplace_back(key, integer_of(value, key.c_str()));
    } else if (value.is_number()) {
      r.options.emplace_back(key, value.get<double>());
    } else {
      r.options.emplace_back(key, value.is_string() ? value.get<std::string>() : value.dump());
    }
  }
  if (j.contains("lambda2_interval")) {
    r.lambda2_interval = interval_from_json(j.at("lambda2_interval"), "lambda2_interval");
  }
  if (j.contains("s_bracket")) {
    r.s_bracket = interval_from_json(j.at("s_bracket"), "s_bracket");
  }
  if (j.contains("proved")) r.proved = j.at("proved").get<bool>();
  if (j.contains("example_s_max")) r.example_s_max = number_or_nan(j.at("example_s_max"));
  if (j.contains("claimed_s_max")) r.claimed_s_max = number_or_nan(j.at("claimed_s_max"));
  if (j.contains("exchange_rounds")) {
    r.exchange_rounds = integer_of(j.at("exchange_rounds"), "exchange_rounds");
  }
  if (j.contains("nodes")) r.node_count = integer_of(j.at("nodes"), "nodes");
  return r;
}

}  // namespace arcverify
