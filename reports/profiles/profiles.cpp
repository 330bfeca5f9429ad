#include "profiles.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <unordered_map>

#include "arcverify/candidates/candidate_table.hpp"
#include "arcverify/methods/catalogue.hpp"

namespace arcverify::reports {
namespace {

constexpr double never = std::numeric_limits<double>::infinity();
// A wall time of 0 (a clock coarser than the solve) still has a ratio.
constexpr double shortest_time_s = 1e-9;

bool profiled(const std::string& method) {
  return role_of(method) == MethodRole::optimizer || is_candidate(method);
}

// One value per case, sorted, with the case it belongs to: the curve under any weights of the
// cases is then one pass.
struct SortedValues {
  std::vector<std::pair<double, std::uint32_t>> values;  // (value, case)
};

SortedValues sorted(const std::vector<double>& per_case) {
  SortedValues s;
  for (std::size_t i = 0; i < per_case.size(); ++i) {
    if (per_case[i] < never) s.values.emplace_back(per_case[i], static_cast<std::uint32_t>(i));
  }
  std::sort(s.values.begin(), s.values.end());
  return s;
}

// Share of the weighted cases whose value is <= x, at every x (increasing).
void fractions(const SortedValues& s, const std::vector<std::uint32_t>& weight, double total,
               const std::vector<double>& x, double* out) {
  std::size_t j = 0;
  double below = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    while (j < s.values.size() && s.values[j].first <= x[k]) below += weight[s.values[j++].second];
    out[k] = below / total;
  }
}

std::vector<double> log_spaced(double from, double to, int points) {
  std::vector<double> x(static_cast<std::size_t>(points));
  for (int i = 0; i < points; ++i) {
    x[i] = from * std::pow(to / from, static_cast<double>(i) / (points - 1));
  }
  x.front() = from;
  x.back() = to;
  return x;
}

// Per method, per case: its time over the fastest method's time on that case.
std::vector<std::vector<double>> time_ratios(const ProfileInput& in) {
  std::vector<double> best(in.cases(), never);
  for (const auto& times : in.solved_time) {
    for (std::size_t p = 0; p < times.size(); ++p) best[p] = std::min(best[p], times[p]);
  }
  std::vector<std::vector<double>> ratios = in.solved_time;
  for (auto& r : ratios) {
    for (std::size_t p = 0; p < r.size(); ++p) r[p] = r[p] < never ? r[p] / best[p] : never;
  }
  return ratios;
}

double largest_finite(const std::vector<std::vector<double>>& values) {
  double largest = 1.0;
  for (const auto& v : values) {
    for (double x : v) {
      if (x < never) largest = std::max(largest, x);
    }
  }
  return largest;
}

// The band at one x from the resampled fractions there (reordered).
std::pair<double, double> band(std::vector<double>& resampled, double confidence) {
  const auto n = resampled.size();
  const auto lo = static_cast<std::size_t>(std::floor((1.0 - confidence) / 2.0 * n));
  const auto hi =
      std::min(n - 1, static_cast<std::size_t>(std::ceil((1.0 + confidence) / 2.0 * n)) - 1);
  std::nth_element(resampled.begin(), resampled.begin() + lo, resampled.end());
  const double low = resampled[lo];
  std::nth_element(resampled.begin(), resampled.begin() + hi, resampled.end());
  return {low, resampled[hi]};
}

// An index in [0, n) from 53 random bits scaled exactly, without a library's distribution
// (whose algorithm the standard leaves open): the same draws everywhere.
std::uint32_t draw(std::mt19937_64& rng, std::size_t n) {
  const double unit = static_cast<double>(rng() >> 11) * 0x1.0p-53;  // in [0, 1)
  return static_cast<std::uint32_t>(unit * static_cast<double>(n));
}

void add_bands(std::vector<ProfileCurve>& curves, const std::vector<SortedValues>& values,
               std::size_t cases, const ProfileOptions& options) {
  std::vector<std::vector<double>> resampled(curves.size());  // [curve][x * resamples + b]
  for (std::size_t c = 0; c < curves.size(); ++c) {
    resampled[c].resize(curves[c].x.size() * options.resamples);
  }
  std::mt19937_64 rng(options.seed);
  std::vector<std::uint32_t> weight(cases);
  std::vector<double> at;
  for (int b = 0; b < options.resamples; ++b) {
    std::fill(weight.begin(), weight.end(), 0U);
    for (std::size_t i = 0; i < cases; ++i) ++weight[draw(rng, cases)];
    for (std::size_t c = 0; c < curves.size(); ++c) {
      at.resize(curves[c].x.size());
      fractions(values[c], weight, static_cast<double>(cases), curves[c].x, at.data());
      for (std::size_t k = 0; k < at.size(); ++k) resampled[c][k * options.resamples + b] = at[k];
    }
  }
  for (std::size_t c = 0; c < curves.size(); ++c) {
    for (std::size_t k = 0; k < curves[c].x.size(); ++k) {
      std::vector<double> here(resampled[c].begin() + k * options.resamples,
                               resampled[c].begin() + (k + 1) * options.resamples);
      const auto [lo, hi] = band(here, options.confidence);
      curves[c].lo.push_back(lo);
      curves[c].hi.push_back(hi);
    }
  }
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char ch : text) quoted += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return quoted + "\"";
}

}  // namespace

ProfileInput profile_input(const Comparison& comparison) {
  ProfileInput in;
  std::unordered_map<std::string, std::size_t> method_index;
  for (const auto& m : comparison.method_order) {
    if (!profiled(m)) continue;
    method_index.emplace(m, in.methods.size());
    in.methods.push_back(m);
  }
  std::unordered_map<std::string, std::uint32_t> case_index;
  for (const auto& row : comparison.rows) {
    case_index.emplace(row.case_id, static_cast<std::uint32_t>(case_index.size()));
  }
  in.solved_time.assign(in.methods.size(), std::vector<double>(case_index.size(), never));
  in.error = in.solved_time;
  for (const auto& row : comparison.rows) {
    const auto m = method_index.find(row.result.method);
    if (m == method_index.end() || row.result.status != Status::ok) continue;
    const std::uint32_t p = case_index.at(row.case_id);
    if (std::isfinite(row.errors.s_max_rel))
      in.error[m->second][p] = std::abs(row.errors.s_max_rel);
    if (row.errors.flags == 0 && std::isfinite(row.result.wall_time_s)) {
      in.solved_time[m->second][p] = std::max(row.result.wall_time_s, shortest_time_s);
    }
  }
  return in;
}

std::vector<ProfileCurve> profiles(const ProfileInput& input, const ProfileOptions& options) {
  std::vector<ProfileCurve> curves;
  const std::size_t cases = input.cases();
  if (cases == 0) return curves;
  const auto ratios = time_ratios(input);
  const auto tau =
      log_spaced(1.0, std::max(2.0, largest_finite(ratios)), options.performance_points);
  const auto eps = log_spaced(1e-16, 1.0, options.accuracy_points);
  std::vector<SortedValues> values;
  const std::vector<std::uint32_t> once(cases, 1U);
  for (const char* profile : {"performance", "accuracy"}) {
    const bool performance = std::string(profile) == "performance";
    for (std::size_t m = 0; m < input.methods.size(); ++m) {
      ProfileCurve c{input.methods[m], profile, performance ? tau : eps, {}, {}, {}};
      values.push_back(sorted(performance ? ratios[m] : input.error[m]));
      c.fraction.resize(c.x.size());
      fractions(values.back(), once, static_cast<double>(cases), c.x, c.fraction.data());
      curves.push_back(std::move(c));
    }
  }
  add_bands(curves, values, cases, options);
  return curves;
}

std::string profiles_csv(const std::vector<ProfileCurve>& curves) {
  std::string out = "method,profile,x,fraction,lo,hi\n";
  for (const auto& c : curves) {
    for (std::size_t k = 0; k < c.x.size(); ++k) {
      out += fmt::format("{},{},{},{},{},{}\n", csv_field(c.method), c.profile, c.x[k],
                         c.fraction[k], c.lo[k], c.hi[k]);
    }
  }
  return out;
}

}  // namespace arcverify::reports
