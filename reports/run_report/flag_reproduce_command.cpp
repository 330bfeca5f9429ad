#include "flag_reproduce_command.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <system_error>
#include <variant>

#include "arcverify/methods/catalogue.hpp"
#include "arcverify/results/shell_command.hpp"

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

std::string absolute_path(const std::string& path) {
  return path.empty() ? path : std::filesystem::absolute(path).lexically_normal().string();
}

// A relative word that names a file (a script's path) in the candidate's directory (its `cwd`,
// or the current one) becomes absolute, so that the command runs from anywhere; any other word
// (an interpreter found on PATH, an option) stays as it is.
std::string absolute_if_file(const std::string& word, const std::string& cwd) {
  namespace fs = std::filesystem;
  if (word.empty() || fs::path(word).is_absolute()) {
    return word;
  }
  const fs::path file = cwd.empty() ? fs::path(word) : fs::path(cwd) / word;
  std::error_code ec;
  return fs::is_regular_file(file, ec) ? absolute_path(file.string()) : word;
}

}  // namespace

ReproduceContext reproduce_context(const Grid& grid, const std::string& registry_path,
                                   const std::string& program) {
  ReproduceContext c{grid.options,
                     grid.tolerances,
                     grid.variants,
                     grid.candidates,
                     {},
                     absolute_path(registry_path),
                     program};
  for (auto& candidate : c.candidates) {
    for (auto& word : candidate.command) word = absolute_if_file(word, candidate.cwd);
  }
  for (const auto& m : grid.methods) {
    if (has_role(m, MethodRole::bound)) c.bound_methods.push_back(m);
  }
  return c;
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
  std::string text = fmt::format("{} solve --n {} --tf {} --phi {} --c {} --method {}{}{}",
                                 context.program, problem.n, problem.tf, problem.phi, problem.c,
                                 shell_word(list), options, candidates);
  if (!context.registry_path.empty()) text += " --registry " + shell_word(context.registry_path);
  return text + " --check";
}

std::string reproduce_command(const Flag& flag, const ReproduceContext& context) {
  if (flag.kind == CheckKind::consistency) return "";
  return reproduce_command(flag.problem, flag.method, context);
}

}  // namespace arcverify::reports
