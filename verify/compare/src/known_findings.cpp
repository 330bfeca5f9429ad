#include "arcverify/compare/known_findings.hpp"

#include <fmt/format.h>

#include <toml++/toml.h>

#include "arcverify/compare/comparison.hpp"

namespace arcverify {
namespace {

KnownFinding parse_finding(const std::string& path, const toml::table& t) {
  KnownFinding k;
  for (const auto& [key, value] : t) {
    const std::string name(key.str());
    const auto text = value.value<std::string>();
    if (!text) {
      throw InvalidInput(
          fmt::format("{}:{}: finding.{} must be a string", path, value.source().begin.line, name));
    }
    if (name == "id") {
      k.id = *text;
    } else if (name == "reason") {
      k.reason = *text;
    } else if (name == "method") {
      k.method = *text;
    } else if (name == "kind") {
      k.kind = *text;
    } else if (name == "detail") {
      k.detail = *text;
    } else if (name == "detail_contains") {
      k.detail_contains = *text;
    } else {
      throw InvalidInput(
          fmt::format("{}:{}: finding.{}: unknown key; allowed: id, reason, method, kind, detail, "
                      "detail_contains",
                      path, value.source().begin.line, name));
    }
  }
  if (k.id.empty() || k.reason.empty() || k.kind.empty()) {
    throw InvalidInput(
        fmt::format("{}:{}: a finding needs id, reason and kind", path, t.source().begin.line));
  }
  return k;
}

}  // namespace

std::vector<KnownFinding> load_registry(const std::string& path) {
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw InvalidInput(
        fmt::format("{}:{}: syntax error: {}", path, e.source().begin.line, e.description()));
  }
  for (const auto& [key, node] : root) {
    if (key.str() != "finding") {
      throw InvalidInput(fmt::format("{}:{}: {}: unknown key; allowed: finding", path,
                                     node.source().begin.line, key.str()));
    }
  }
  std::vector<KnownFinding> out;
  const auto* list = root["finding"].as_array();
  if (!list) return out;
  for (const auto& item : *list) {
    const auto* t = item.as_table();
    if (!t) {
      throw InvalidInput(
          fmt::format("{}:{}: finding must be a table", path, item.source().begin.line));
    }
    out.push_back(parse_finding(path, *t));
  }
  return out;
}

bool matches(const KnownFinding& k, const Flag& f) {
  return (k.method.empty() || k.method == f.method) && (k.kind.empty() || k.kind == f.kind) &&
         (k.detail.empty() || k.detail == f.detail) &&
         (k.detail_contains.empty() || f.detail.find(k.detail_contains) != std::string::npos);
}

long long mark_known(std::vector<Flag>& flags, std::vector<KnownFinding>& registry) {
  long long known = 0;
  for (auto& f : flags) {
    for (auto& k : registry) {
      if (matches(k, f)) {
        f.known_id = k.id;
        f.known_reason = k.reason;
        ++k.matched;
        ++known;
        break;
      }
    }
  }
  return known;
}

}  // namespace arcverify
