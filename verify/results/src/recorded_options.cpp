#include "arcverify/results/recorded_options.hpp"

#include "arcverify/solver/problem.hpp"

namespace arcverify {
namespace {

OptionValue option_value(const Json& value, const std::string& where, const std::string& key) {
  if (value.is_number_integer()) return value.get<long long>();
  if (value.is_number_float()) return value.get<double>();
  if (value.is_string()) return value.get<std::string>();
  throw InvalidInput(where + ": key '" + key + "' must be an integer, a number or a string");
}

std::map<std::string, Options> typed(const Json& methods, const std::string& where,
                                     const std::string& member) {
  std::map<std::string, Options> out;
  if (!methods.is_object()) {
    throw InvalidInput(where + ": key '" + member + "' must be an object of methods");
  }
  for (const auto& [method, options] : methods.items()) {
    const std::string prefix = member + "." + method;
    if (!options.is_object()) {
      throw InvalidInput(where + ": key '" + prefix + "' must be an object of options");
    }
    Options& into = out[method];
    for (const auto& [key, value] : options.items()) {
      into.emplace_back(key, option_value(value, where, prefix + "." + key));
    }
  }
  return out;
}

}  // namespace

std::map<std::string, Options> recorded_overrides(const Manifest& manifest,
                                                  const std::string& where) {
  return typed(manifest.overrides, where, "overrides");
}

std::map<std::string, Options> recorded_options(const Manifest& manifest,
                                                const std::string& where) {
  return typed(manifest.options, where, "options");
}

}  // namespace arcverify
