#include "arcverify/methods/option_table.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace arcverify {
namespace {

// An end of a range: an integer row's exactly, a number's as %g.
std::string end_text(double x, bool integer) {
  if (std::isinf(x)) return x < 0 ? "-inf" : "inf";
  if (integer && std::abs(x) < 9.2e18) return std::to_string(static_cast<long long>(x));
  return fmt::format("{:g}", x);
}

bool inside(const OptionRow& row, double x) {
  if (row.or_value && x == *row.or_value) return true;
  return (row.min_open ? x > row.min : x >= row.min) && x <= row.max;
}

}  // namespace

const OptionRow* find_row(const OptionTable& table, std::string_view key) {
  for (const auto& row : table) {
    if (row.key == key) return &row;
  }
  return nullptr;
}

Options default_options(const OptionTable& table) {
  Options out;
  for (const auto& row : table) out.emplace_back(row.key, row.value);
  return out;
}

OptionTable with_defaults(OptionTable table, const Options& values) {
  for (auto& row : table) {
    for (const auto& [key, value] : values) {
      if (key == row.key) row.value = value;
    }
  }
  return table;
}

std::string_view type_name(const OptionValue& value) {
  if (std::holds_alternative<long long>(value)) return "integer";
  return std::holds_alternative<double>(value) ? "number" : "string";
}

std::string value_text(const OptionValue& value) {
  if (const auto* i = std::get_if<long long>(&value)) return std::to_string(*i);
  if (const auto* d = std::get_if<double>(&value)) return fmt::format("{:g}", *d);
  return std::get<std::string>(value);
}

std::string allowed_text(const OptionRow& row) {
  if (std::holds_alternative<std::string>(row.value)) {
    return row.allowed.empty() ? "any" : fmt::format("{}", fmt::join(row.allowed, ", "));
  }
  const bool integer = std::holds_alternative<long long>(row.value);
  if (std::isinf(row.min) && std::isinf(row.max)) return "any";
  std::string range = fmt::format("{}{}, {}]", row.min_open ? "(" : "[", end_text(row.min, integer),
                                  end_text(row.max, integer));
  if (row.or_value) range = end_text(*row.or_value, integer) + " or " + range;
  return range;
}

void check_options(const OptionTable& table, const Options& options, std::string_view method) {
  for (const auto& row : table) {
    const OptionValue* v = nullptr;
    for (const auto& [key, value] : options) {
      if (key == row.key) v = &value;
    }
    if (!v || v->index() != row.value.index()) {
      throw std::logic_error("method option '" + row.key + "' missing or of another type");
    }
    bool ok = true;
    if (const auto* s = std::get_if<std::string>(v)) {
      ok = row.allowed.empty() ||
           std::find(row.allowed.begin(), row.allowed.end(), *s) != row.allowed.end();
    } else {
      const auto* i = std::get_if<long long>(v);
      ok = inside(row, i ? static_cast<double>(*i) : std::get<double>(*v));
    }
    if (ok) continue;
    const bool text = std::holds_alternative<std::string>(*v);
    throw InvalidInput(fmt::format("{}.{} must be {}{}, got {}", method, row.key,
                                   text ? "one of " : "in ", allowed_text(row),
                                   text ? "'" + value_text(*v) + "'" : value_text(*v)));
  }
}

}  // namespace arcverify
