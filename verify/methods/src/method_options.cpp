#include "arcverify/methods/method_options.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <exception>
#include <stdexcept>

#include "arcverify/methods/catalogue.hpp"

namespace arcverify {
namespace {

const OptionValue* find_option(const Options& options, std::string_view key) {
  for (const auto& [k, v] : options) {
    if (k == key) return &v;
  }
  return nullptr;
}

OptionValue parse_like(const OptionValue& like, std::string_view text, const std::string& name) {
  if (std::holds_alternative<std::string>(like)) return std::string(text);
  const std::string s(text);
  try {
    std::size_t used = 0;
    if (std::holds_alternative<long long>(like)) {
      const long long v = std::stoll(s, &used);
      if (used == s.size()) return v;
    } else {
      const double v = std::stod(s, &used);
      if (used == s.size() && std::isfinite(v)) return v;
    }
  } catch (const std::exception&) {
  }
  throw InvalidInput("option " + name + " must be " +
                     (std::holds_alternative<long long>(like) ? "an integer" : "a finite number") +
                     ", got '" + s + "'");
}

const OptionValue& typed_option(const Options& options, std::string_view key, std::size_t index,
                                const char* type) {
  const OptionValue* v = find_option(options, key);
  if (!v || v->index() != index) {
    throw std::logic_error("method option '" + std::string(key) + "' missing or not " + type);
  }
  return *v;
}

}  // namespace

void add_override(OptionOverrides& overrides, std::string_view assignment) {
  const std::size_t eq = assignment.find('=');
  const std::size_t dot = assignment.find('.');
  if (eq == std::string_view::npos || dot == std::string_view::npos || dot > eq) {
    throw InvalidInput("option must be method.key=value, got '" + std::string(assignment) + "'");
  }
  const std::string method(assignment.substr(0, dot));
  const std::string key(assignment.substr(dot + 1, eq - dot - 1));
  const std::string_view value = assignment.substr(eq + 1);
  const MethodSpec* spec = find_method(method);
  if (!spec)
    throw InvalidInput("option '" + std::string(assignment) + "': unknown method '" + method + "'");
  const OptionValue* like = find_option(spec->defaults, key);
  if (!like) {
    std::string known;
    for (const auto& [k, v] : spec->defaults) known += (known.empty() ? "" : ", ") + k;
    throw InvalidInput("option '" + std::string(assignment) + "': method " + method +
                       " has no option '" + key +
                       "'; it has: " + (known.empty() ? std::string("none") : known));
  }
  auto& list = overrides[method];
  const OptionValue parsed = parse_like(*like, value, method + "." + key);
  const auto it =
      std::find_if(list.begin(), list.end(), [&](const auto& kv) { return kv.first == key; });
  if (it != list.end()) {
    it->second = parsed;
  } else {
    list.emplace_back(key, parsed);
  }
  if (!spec->check) return;
  try {
    spec->check(merged_options(*spec, overrides));
  } catch (const InvalidInput& e) {
    throw InvalidInput("option '" + std::string(assignment) + "': " + e.what());
  }
}

Options merged_options(const MethodSpec& spec, const OptionOverrides& overrides) {
  Options merged = spec.defaults;
  const auto it = overrides.find(spec.name);
  if (it == overrides.end()) return merged;
  for (const auto& [key, value] : it->second) {
    for (auto& [k, v] : merged) {
      if (k == key) v = value;
    }
  }
  return merged;
}

double option_double(const Options& options, std::string_view key) {
  return std::get<double>(typed_option(options, key, 1, "a number"));
}

long long option_int(const Options& options, std::string_view key) {
  return std::get<long long>(typed_option(options, key, 0, "an integer"));
}

std::string option_string(const Options& options, std::string_view key) {
  return std::get<std::string>(typed_option(options, key, 2, "a string"));
}

void require_between(const Options& options, std::string_view key, double lo, double hi) {
  const OptionValue* v = find_option(options, key);
  if (!v || std::holds_alternative<std::string>(*v)) {
    throw std::logic_error("method option '" + std::string(key) + "' missing or not a number");
  }
  const double x = std::holds_alternative<long long>(*v)
                       ? static_cast<double>(std::get<long long>(*v))
                       : std::get<double>(*v);
  if (!(x >= lo && x <= hi)) {
    throw InvalidInput(fmt::format("{} must be in [{:g}, {:g}], got {:g}", key, lo, hi, x));
  }
}

void require_int_at_least(const Options& options, std::string_view key, long long lo) {
  require_between(options, key, static_cast<double>(lo), INT_MAX);
}

void require_one_of(const Options& options, std::string_view key,
                    const std::vector<std::string>& allowed) {
  const std::string value = option_string(options, key);
  if (std::find(allowed.begin(), allowed.end(), value) != allowed.end()) return;
  throw InvalidInput(
      fmt::format("{} must be one of {}, got '{}'", key, fmt::join(allowed, ", "), value));
}

}  // namespace arcverify
