#include "grid_axis.hpp"

#include <fmt/format.h>

#include <cmath>

#include "arcverify/solver/problem.hpp"

namespace arcverify::detail {
namespace {

std::vector<double> numbers(const std::string& source, const toml::array& list,
                            const std::string& key, const char* what) {
  std::vector<double> out;
  for (const auto& item : list) {
    const auto v = item.value<double>();
    if (!v) grid_error(source, item, key, what);
    out.push_back(*v);
  }
  return out;
}

// linspace or logspace: [start, stop, count], the last value exactly stop.
std::vector<double> spaced(const std::string& source, const toml::node& spec,
                           const std::string& key, const std::string& name,
                           const std::vector<double>& a) {
  if (a.size() != 3 || !(a[2] >= 1 && a[2] <= axis_values_max) || a[2] != std::floor(a[2])) {
    grid_error(
        source, spec, key + "." + name,
        fmt::format("must be [start, stop, count] with integer count in [1, {}]{}", axis_values_max,
                    a.size() == 3 ? fmt::format(", got count {}", a[2]) : ""));
  }
  if (name == "logspace" && !(a[0] > 0 && a[1] > 0)) {
    grid_error(source, spec, key + ".logspace",
               "start and stop must be > 0 (they are values, not exponents)");
  }
  const int count = static_cast<int>(a[2]);
  std::vector<double> values;
  for (int i = 0; i < count; ++i) {
    const double f = count == 1 ? 0.0 : static_cast<double>(i) / (count - 1);
    values.push_back(
        name == "linspace"
            ? (i + 1 == count && count > 1 ? a[1] : a[0] + (a[1] - a[0]) * f)
            : (i + 1 == count && count > 1
                   ? a[1]
                   : std::exp(std::log(a[0]) + (std::log(a[1]) - std::log(a[0])) * f)));
  }
  return values;
}

std::vector<double> integer_range(const std::string& source, const toml::node& spec,
                                  const std::string& key, const std::vector<double>& a) {
  if (a.size() != 2 || a[0] != std::floor(a[0]) || a[1] != std::floor(a[1]) || a[1] < a[0]) {
    grid_error(source, spec, key + ".range", "must be [first, last], integers, first <= last");
  }
  if (a[1] - a[0] + 1 > axis_values_max) {
    grid_error(source, spec, key + ".range",
               fmt::format("{} values; at most {}", a[1] - a[0] + 1, axis_values_max));
  }
  std::vector<double> values;
  for (double v = a[0]; v <= a[1]; ++v) values.push_back(v);
  return values;
}

std::vector<double> spacing_table(const std::string& source, const toml::table& table,
                                  const toml::node& node, const std::string& key,
                                  bool integer_axis) {
  if (table.size() != 1)
    grid_error(source, node, key, "give exactly one of linspace, logspace, range");
  const auto first = table.begin();  // the iterator owns the pair it yields: keep it alive
  const toml::node& spec = first->second;
  const std::string name(first->first.str());
  const auto* args = spec.as_array();
  const std::vector<double> a =
      args ? numbers(source, *args, key + "." + name, "entries must be numbers")
           : std::vector<double>{};
  if (name == "linspace" || name == "logspace") return spaced(source, spec, key, name, a);
  if (name == "range" && integer_axis) return integer_range(source, spec, key, a);
  grid_error(source, node, key,
             "unknown spacing '" + name + "'; allowed: linspace, logspace" +
                 (integer_axis ? ", range" : ""));
}

}  // namespace

void grid_error(const std::string& source, const toml::node& node, const std::string& key,
                const std::string& what) {
  throw InvalidInput(fmt::format("{}:{}: {}: {}", source, node.source().begin.line, key, what));
}

std::vector<double> axis_values(const std::string& source, const toml::node& node,
                                const std::string& key, bool integer_axis) {
  std::vector<double> values;
  if (const auto* list = node.as_array()) {
    values = numbers(source, *list, key, "list entries must be numbers");
    if (static_cast<long long>(values.size()) > axis_values_max) {
      grid_error(source, node, key,
                 fmt::format("{} values; at most {}", values.size(), axis_values_max));
    }
  } else if (const auto* table = node.as_table()) {
    values = spacing_table(source, *table, node, key, integer_axis);
  } else {
    grid_error(source, node, key, "must be a list or an inline table (linspace, logspace, range)");
  }
  if (values.empty()) grid_error(source, node, key, "empty list: give at least one value");
  for (double v : values) {
    if (integer_axis) {
      try {
        checked_degree(v);
      } catch (const InvalidInput& e) {
        grid_error(source, node, key, e.what());
      }
    } else if (!std::isfinite(v) || !(v > 0)) {
      grid_error(source, node, key, fmt::format("values must be finite and > 0, got {}", v));
    }
  }
  return values;
}

}  // namespace arcverify::detail
