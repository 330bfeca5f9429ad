#include "arcverify/sweep/grid_candidates.hpp"

#include <cmath>

#include "arcverify/candidates/candidate_protocol.hpp"
#include "grid_axis.hpp"
#include "grid_candidates_toml.hpp"

namespace arcverify {
namespace {

using detail::grid_error;

std::vector<std::string> command_of(const std::string& source, const toml::node& node,
                                    const std::string& key) {
  if (const auto text = node.value<std::string>()) {
    try {
      return split_command(*text);
    } catch (const InvalidInput& e) {
      grid_error(source, node, key, e.what());
    }
  }
  const auto* list = node.as_array();
  if (!list || list->empty())
    grid_error(source, node, key, "must be a non-empty list of strings (argv) or a string");
  std::vector<std::string> argv;
  for (const auto& item : *list) {
    const auto word = item.value<std::string>();
    if (!word) grid_error(source, item, key, "entries must be strings");
    argv.push_back(*word);
  }
  return argv;
}

CandidateSpec parse_one(const std::string& source, const std::string& name, const toml::table& t) {
  CandidateSpec spec;
  spec.name = name;
  const std::string prefix = "candidates." + name;
  for (const auto& [key, node] : t) {
    const std::string k(key.str());
    if (k == "command") {
      spec.command = command_of(source, node, prefix + ".command");
    } else if (k == "case_timeout_s" || k == "hello_timeout_s") {
      const auto v = node.value<double>();
      if (!v || !(*v > 0) || !std::isfinite(*v))
        grid_error(source, node, prefix + "." + k, "must be a number > 0 [s]");
      (k == "case_timeout_s" ? spec.case_timeout_s : spec.hello_timeout_s) = *v;
    } else if (k == "env") {
      const auto* env = node.as_table();
      if (!env) grid_error(source, node, prefix + ".env", "must be a table of strings");
      for (const auto& [var, value] : *env) {
        const auto text = value.value<std::string>();
        if (!text)
          grid_error(source, value, prefix + ".env." + std::string(var.str()), "must be a string");
        spec.env.emplace_back(std::string(var.str()), *text);
      }
    } else if (k == "cwd") {
      const auto dir = node.value<std::string>();
      if (!dir) grid_error(source, node, prefix + ".cwd", "must be a string (a directory)");
      spec.cwd = *dir;
    } else {
      grid_error(source, node, prefix + "." + k,
                 "unknown key; allowed: command, case_timeout_s, hello_timeout_s, env, cwd");
    }
  }
  if (spec.command.empty()) grid_error(source, t, prefix, "needs a command");
  return spec;
}

}  // namespace

std::vector<CandidateSpec> detail::parse_candidates(const std::string& source,
                                                    const toml::table& table) {
  std::vector<CandidateSpec> out;
  for (const auto& [key, node] : table) {
    const std::string name(key.str());
    try {
      check_candidate_name(name);
    } catch (const InvalidInput& e) {
      grid_error(source, node, "candidates", e.what());
    }
    const auto* t = node.as_table();
    if (!t) grid_error(source, node, "candidates." + name, "must be a table");
    out.push_back(parse_one(source, name, *t));
  }
  return out;
}

Manifest::RecordedCandidate candidate_record(const CandidateSpec& spec,
                                             const CandidateHello& hello) {
  Manifest::RecordedCandidate r;
  r.name = spec.name;
  r.command = spec.command;
  r.case_timeout_s = spec.case_timeout_s;
  r.env = spec.env;
  r.cwd = spec.cwd;
  r.protocol = candidate_protocol_version;
  r.hello = Manifest::RecordedCandidate::Hello{hello.name, hello.version};
  return r;
}

CandidateSpec candidate_from_record(const Manifest::RecordedCandidate& r,
                                    const std::string& where) {
  CandidateSpec spec;
  spec.name = r.name;
  try {
    check_candidate_name(spec.name);
  } catch (const InvalidInput& e) {
    throw InvalidInput(where + ": candidates: " + e.what());
  }
  spec.command = r.command;
  spec.case_timeout_s = r.case_timeout_s;
  spec.hello_timeout_s = r.hello_timeout_s.value_or(spec.hello_timeout_s);
  spec.env = r.env;
  spec.cwd = r.cwd;
  return spec;
}

}  // namespace arcverify
