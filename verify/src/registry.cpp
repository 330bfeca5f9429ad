#include "arcverify/verify/registry.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>

#include "adapters.hpp"
#include "arcverify/solver/methods.hpp"
#include "arcverify/verify/optimizers.hpp"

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

std::vector<MethodSpec> build_methods() {
  std::vector<MethodSpec> methods;
  methods.push_back({"closed_form",
                     "the paper's closed form, errata corrected (eqs. 8a, 8b, 10)",
                     // Fault injection for selftest only; 0 in every real run.
                     {{"constant_perturbation", 0.0}},
                     [](const Problem& p, const Options& o) {
                       return closed_form(p, option_double(o, "constant_perturbation"));
                     }});
  methods.push_back({"paper_printed",
                     "eqs. (8a)-(10) exactly as printed",
                     {},
                     [](const Problem& p, const Options&) { return paper_printed(p); }});
  const auto certified_defaults = default_certified_options();
  methods.push_back({"certified",
                     "certified optimum of the two-term problem, as an interval",
                     {{"lower_step", certified_defaults.lower_step},
                      {"max_rounds", static_cast<long long>(certified_defaults.max_rounds)},
                      {"samples", static_cast<long long>(certified_defaults.samples)}},
                     [](const Problem& p, const Options& o) {
                       return certified(p, {option_double(o, "lower_step"),
                                            static_cast<int>(option_int(o, "max_rounds")),
                                            static_cast<int>(option_int(o, "samples"))});
                     }});
  for (auto& spec : optimizer_methods()) methods.push_back(std::move(spec));
  for (auto& spec : detail::fault_methods()) methods.push_back(std::move(spec));
  return methods;
}

}  // namespace

const std::vector<MethodSpec>& all_methods() {
  static const std::vector<MethodSpec> methods = build_methods();
  return methods;
}

const MethodSpec* find_method(std::string_view name) {
  for (const auto& m : all_methods()) {
    if (m.name == name) return &m;
  }
  return nullptr;
}

std::vector<std::string> method_names() {
  std::vector<std::string> names;
  for (const auto& m : all_methods()) names.push_back(m.name);
  return names;
}

std::vector<std::string> parse_method_list(std::string_view list) {
  if (list == "all") return method_names();
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t end = std::min(list.find(',', start), list.size());
    const std::string name(list.substr(start, end - start));
    if (!find_method(name)) {
      std::string known;
      for (const auto& n : method_names()) known += (known.empty() ? "" : ", ") + n;
      throw InvalidInput("unknown method '" + name + "'; known: all, " + known);
    }
    if (std::find(out.begin(), out.end(), name) == out.end()) out.push_back(name);
    start = end + 1;
  }
  return out;
}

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
  for (auto& [k, v] : list) {
    if (k == key) {
      v = parsed;
      return;
    }
  }
  list.emplace_back(key, parsed);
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
  const OptionValue* v = find_option(options, key);
  if (!v || !std::holds_alternative<double>(*v)) {
    throw InvalidInput("internal: option '" + std::string(key) + "' missing or not a number");
  }
  return std::get<double>(*v);
}

long long option_int(const Options& options, std::string_view key) {
  const OptionValue* v = find_option(options, key);
  if (!v || !std::holds_alternative<long long>(*v)) {
    throw InvalidInput("internal: option '" + std::string(key) + "' missing or not an integer");
  }
  return std::get<long long>(*v);
}

std::string option_string(const Options& options, std::string_view key) {
  const OptionValue* v = find_option(options, key);
  if (!v || !std::holds_alternative<std::string>(*v)) {
    throw InvalidInput("internal: option '" + std::string(key) + "' missing or not a string");
  }
  return std::get<std::string>(*v);
}

MethodResult run_method(const MethodSpec& spec, const Problem& problem,
                        const OptionOverrides& overrides) {
  const Options options = merged_options(spec, overrides);
  const auto start = std::chrono::steady_clock::now();
  MethodResult r;
  try {
    r = spec.run(problem, options);
  } catch (const std::exception& e) {
    r = MethodResult{};
    r.status = Status::failed;
    r.message = std::string("exception: ") + e.what();
  }
  r.method = spec.name;
  r.options = options;
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace arcverify
