#include "phases.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>
#include <string>

#include "arcverify/solver/closed_form.hpp"

namespace arcverify::detail {

std::uint64_t HuntRandom::next() {
  std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30U)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27U)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31U);
}

double HuntRandom::uniform() {
  return static_cast<double>(next() >> 11U) * 0x1.0p-53;
}

std::size_t HuntRandom::below(std::size_t n) {
  return n == 0 ? 0 : static_cast<std::size_t>(next() % n);
}

namespace {

// The n of the corners: the ends first, then the rest (or 64 log-spaced) from the middle out.
std::vector<int> corner_ns(const HuntBox& box) {
  std::vector<int> ns;
  const int count = box.n_hi - box.n_lo + 1;
  if (count <= 64) {
    for (int n = box.n_lo; n <= box.n_hi; ++n) ns.push_back(n);
  } else {
    for (int i = 0; i < 64; ++i) ns.push_back(n_at(box, i / 63.0 * (1.0 - 1e-12)));
    ns.back() = box.n_hi;
    ns.erase(std::unique(ns.begin(), ns.end()), ns.end());
  }
  std::vector<int> ordered{ns.front()};
  if (ns.size() > 1) ordered.push_back(ns.back());
  for (std::size_t i = 1; i + 1 < ns.size(); ++i) ordered.push_back(ns[i]);
  return ordered;
}

}  // namespace

std::vector<HuntCase> corner_cases(const HuntBox& box, std::size_t cap) {
  std::vector<HuntCase> cases;
  // The box's own corners: both ends of n, kappa, t_f and c.
  for (const int n : {box.n_lo, box.n_hi}) {
    for (const double kappa : {box.kappa_lo, box.kappa_hi}) {
      for (const double tf : {box.tf_lo, box.tf_hi}) {
        for (const double c : {box.c_lo, box.c_hi}) cases.push_back({n, kappa, tf, c});
      }
    }
  }
  // The edges: every n at kappa's ends, its switch and beside it, t_f and c at corners in turn.
  const double tfs[4] = {box.tf_lo, box.tf_hi, box.tf_lo, box.tf_hi};
  const double cs[4] = {box.c_lo, box.c_hi, box.c_hi, box.c_lo};
  std::size_t turn = 0;
  auto add = [&](int n, double kappa) {
    if (!(kappa >= box.kappa_lo && kappa <= box.kappa_hi)) return;
    cases.push_back({n, kappa, tfs[turn % 4], cs[turn % 4]});
    ++turn;
  };
  for (const int n : corner_ns(box)) {
    add(n, box.kappa_lo);
    add(n, box.kappa_hi);
    const double s = switch_kappa(n);
    add(n, s);
    add(n, s * (1.0 - 1e-6));
    add(n, s * (1.0 + 1e-6));
  }
  // A flat axis makes corners repeat: each case once.
  std::vector<HuntCase> unique;
  std::set<std::string> seen;
  for (const auto& c : cases) {
    if (seen.insert(c.id()).second) unique.push_back(c);
  }
  if (unique.size() > cap) unique.resize(cap);
  return unique;
}

std::vector<HuntCase> fill_cases(const HuntBox& box, std::size_t count, HuntRandom& random) {
  std::vector<std::vector<std::size_t>> strata(4, std::vector<std::size_t>(count));
  for (auto& axis : strata) {
    std::iota(axis.begin(), axis.end(), std::size_t{0});
    for (std::size_t i = count; i > 1; --i) std::swap(axis[i - 1], axis[random.below(i)]);
  }
  std::vector<HuntCase> cases;
  const double m = static_cast<double>(count);
  for (std::size_t i = 0; i < count; ++i) {
    double u[4];
    for (int a = 0; a < 4; ++a) u[a] = (static_cast<double>(strata[a][i]) + random.uniform()) / m;
    cases.push_back(case_at(box, n_at(box, u[0]), u[1], u[2], u[3]));
  }
  return cases;
}

HuntCase random_case(const HuntBox& box, HuntRandom& random) {
  const double un = random.uniform(), uk = random.uniform(), ut = random.uniform();
  return case_at(box, n_at(box, un), uk, ut, random.uniform());
}

int significant_digits(double v) {
  for (int d = 1; d < 17; ++d) {
    if (std::stod(fmt::format("{:.{}g}", v, d)) == v) return d;
  }
  return 17;
}

std::vector<std::vector<double>> simpler_values(double v, double lo, double hi) {
  std::vector<std::vector<double>> levels;
  const int have = significant_digits(v);
  const int decade = static_cast<int>(std::floor(std::log10(v)));
  for (int level = 0; level < 4 && std::max(level, 1) < have; ++level) {
    const int digits = std::max(level, 1);
    std::vector<double> values;
    for (int k = decade - digits; k <= decade + 2 - digits; ++k) {
      const double unit = std::stod(fmt::format("1e{}", k));
      for (int m = 1; m < 1000; ++m) {
        if (level == 0 && m != 1 && m != 2 && m != 5) continue;
        const double x = std::stod(fmt::format("{}e{}", m, k));
        if (significant_digits(x) == digits && x >= lo && x <= hi && x != v) values.push_back(x);
        if (m * unit > 10.0 * v) break;
      }
    }
    std::sort(values.begin(), values.end(), [v](double a, double b) {
      return std::abs(std::log(a / v)) < std::abs(std::log(b / v));
    });
    values.erase(std::unique(values.begin(), values.end()), values.end());
    if (values.size() > 4) values.resize(4);
    levels.push_back(values);
  }
  return levels;
}

}  // namespace arcverify::detail
