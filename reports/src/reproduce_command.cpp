#include "reproduce_command.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <variant>

#include "arcverify/methods/catalogue.hpp"

namespace arcverify::reports {
namespace {

std::string option_text(const OptionValue& value) {
  if (const auto* i = std::get_if<long long>(&value)) return std::to_string(*i);
  if (const auto* d = std::get_if<double>(&value)) return fmt::format("{}", *d);
  return std::get<std::string>(value);
}

const VariantSpec* variant_of(const std::string& method, const ReproduceContext& context) {
  for (const auto& v : context.variants) {
    if (v.name == method) return &v;
  }
  return nullptr;
}

const CandidateSpec* candidate_of(const std::string& method, const ReproduceContext& context) {
  for (const auto& c : context.candidates) {
    if (c.name == method) return &c;
  }
  return nullptr;
}

// -o and --tolerance for `method`, spelled for `as` (its base when it is a variant).
std::string option_words(const std::string& method, const std::string& as,
                         const ReproduceContext& context) {
  std::string words;
  if (const VariantSpec* v = variant_of(method, context)) {
    for (const auto& a : v->assignments) words += " -o " + shell_word(as + "." + a);
  }
  if (const auto it = context.options.find(method); it != context.options.end()) {
    for (const auto& [key, value] : it->second) {
      words += " -o " + shell_word(as + "." + key + "=" + option_text(value));
    }
  }
  if (const auto it = context.tolerances.find(method); it != context.tolerances.end()) {
    if (it->second.s_max_rel > 0) {
      words +=
          " --tolerance " + shell_word(fmt::format("{}.s_max_rel={}", as, it->second.s_max_rel));
    }
    if (it->second.feasibility > 0) {
      words += " --tolerance " +
               shell_word(fmt::format("{}.feasibility={}", as, it->second.feasibility));
    }
  }
  return words;
}

}  // namespace

ReproduceContext reproduce_context(const Grid& grid, const std::string& registry_path) {
  ReproduceContext c{grid.options, grid.tolerances, grid.variants, grid.candidates,
                     {},           registry_path};
  for (const auto& m : grid.methods) {
    if (has_role(m, MethodRole::bound)) c.bound_methods.push_back(m);
  }
  return c;
}

std::string shell_word(const std::string& word) {
  const bool safe = !word.empty() && std::all_of(word.begin(), word.end(), [](char ch) {
    return (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') ||
           std::string_view("_-.,:/=+@%").find(ch) != std::string_view::npos;
  });
  if (safe) return word;
  std::string out = "'";
  for (char ch : word) out += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return out + "'";
}

std::vector<std::string> methods_for(const std::string& method, const ReproduceContext& context) {
  std::vector<std::string> methods{method};
  if (!has_role(method, MethodRole::bound)) return methods;
  for (const auto& m : context.bound_methods) {
    if (m != method) methods.push_back(m);
  }
  return methods;
}

std::string reproduce_command(const Problem& problem, const std::string& method,
                              const ReproduceContext& context) {
  std::string list, options, candidates;
  for (const auto& m : methods_for(method, context)) {
    const VariantSpec* v = variant_of(m, context);
    const std::string as = v ? v->base : m;
    if (!list.empty()) list += ',';
    list += as;
    options += option_words(m, as, context);
    if (const CandidateSpec* c = candidate_of(m, context)) {
      std::string command;
      for (const auto& word : c->command) {
        if (!command.empty()) command += ' ';
        command += shell_word(word);
      }
      candidates += " --candidate " + shell_word(c->name + "=" + command);
    }
  }
  std::string text =
      fmt::format("arcverify solve --n {} --tf {} --phi {} --c {} --method {}{}{}", problem.n,
                  problem.tf, problem.phi, problem.c, shell_word(list), options, candidates);
  if (!context.registry_path.empty()) text += " --registry " + shell_word(context.registry_path);
  return text + " --check";
}

std::string reproduce_command(const Flag& flag, const ReproduceContext& context) {
  if (flag.kind == CheckKind::consistency) return "";
  return reproduce_command(flag.problem, flag.method, context);
}

}  // namespace arcverify::reports
