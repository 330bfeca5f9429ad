#include "arcverify/methods/method_options.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <stdexcept>
#include <utility>

#include "arcverify/methods/catalogue.hpp"
#include "arcverify/methods/typed_override.hpp"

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

namespace {

// The method and its row of `key`; InvalidInput "WHERE: ..." naming the unknown method or key.
std::pair<const MethodSpec*, const OptionRow*> method_row(const std::string& method,
                                                          const std::string& key,
                                                          const std::string& where) {
  const MethodSpec* spec = find_method(method);
  if (!spec) throw InvalidInput(where + ": unknown method '" + method + "'");
  const OptionRow* row = find_row(spec->options, key);
  if (!row) {
    std::string known;
    for (const auto& r : spec->options) known += (known.empty() ? "" : ", ") + r.key;
    throw InvalidInput(where + ": method " + method + " has no option '" + key +
                       "'; it has: " + (known.empty() ? std::string("none") : known));
  }
  return {spec, row};
}

// Sets the override if the method's options with it pass check_options; else leaves
// `overrides` as it was and throws "WHERE: why".
void set_checked(OptionOverrides& overrides, const MethodSpec& spec, const std::string& key,
                 const OptionValue& value, const std::string& where) {
  OptionOverrides tried = overrides;
  auto& list = tried[spec.name];
  const auto it =
      std::find_if(list.begin(), list.end(), [&](const auto& kv) { return kv.first == key; });
  if (it != list.end()) {
    it->second = value;
  } else {
    list.emplace_back(key, value);
  }
  try {
    check_options(spec.options, merged_options(spec, tried), spec.name);
  } catch (const InvalidInput& e) {
    throw InvalidInput(where + ": " + e.what());
  }
  overrides = std::move(tried);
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
  const std::string where = "option '" + std::string(assignment) + "'";
  const auto [spec, row] = method_row(method, key, where);
  const OptionValue parsed = parse_like(row->value, assignment.substr(eq + 1), method + "." + key);
  set_checked(overrides, *spec, key, parsed, where);
}

void add_override(OptionOverrides& overrides, std::string_view method, std::string_view key,
                  const OptionValue& value) {
  const std::string name = std::string(method) + "." + std::string(key);
  const std::string where = "option '" + name + "'";
  const auto [spec, row] = method_row(std::string(method), std::string(key), where);
  OptionValue typed = value;
  if (std::holds_alternative<double>(row->value) && std::holds_alternative<long long>(value)) {
    typed = static_cast<double>(std::get<long long>(value));
  }
  const auto* d = std::get_if<double>(&typed);
  if (typed.index() != row->value.index() || (d && !std::isfinite(*d))) {
    throw InvalidInput(where + ": must be " +
                       (std::holds_alternative<long long>(row->value) ? "an integer"
                        : std::holds_alternative<double>(row->value)  ? "a finite number"
                                                                      : "a string") +
                       ", got " + value_text(value));
  }
  set_checked(overrides, *spec, std::string(key), typed, where);
}

Options merged_options(const MethodSpec& spec, const OptionOverrides& overrides) {
  Options merged = default_options(spec.options);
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

}  // namespace arcverify
