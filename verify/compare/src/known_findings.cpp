#include "arcverify/compare/known_findings.hpp"

#include <fmt/format.h>

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "arcverify/compare/comparison.hpp"
#include "arcverify/solver/closed_form.hpp"

namespace arcverify {
namespace {

[[noreturn]] void finding_error(const std::string& path, const toml::node& at,
                                const std::string& what) {
  throw InvalidInput(fmt::format("{}:{}: {}", path, at.source().begin.line, what));
}

std::pair<double, double> parse_range(const std::string& path, const toml::node& node,
                                      const std::string& key) {
  const auto* list = node.as_array();
  if (!list || list->size() != 2 || !(*list)[0].is_number() || !(*list)[1].is_number()) {
    finding_error(path, node, "finding.where." + key + " must be [low, high] (numbers)");
  }
  const double lo = (*list)[0].value<double>().value_or(0.0);
  const double hi = (*list)[1].value<double>().value_or(0.0);
  if (!(lo <= hi)) {
    finding_error(
        path, node,
        fmt::format("finding.where.{} = [{}, {}]: low must not exceed high", key, lo, hi));
  }
  return {lo, hi};
}

FindingWhere parse_where(const std::string& path, const toml::node& node) {
  const auto* t = node.as_table();
  if (!t) finding_error(path, node, "finding.where must be a table { n = [lo, hi], ... }");
  FindingWhere w;
  for (const auto& [key, value] : *t) {
    const std::string name(key.str());
    if (name == "n") {
      w.n = parse_range(path, value, name);
    } else if (name == "kappa") {
      w.kappa = parse_range(path, value, name);
    } else if (name == "near_switch") {
      const auto rel = value.value<double>();
      if (!rel || !(*rel >= 0.0)) {
        finding_error(path, value, "finding.where.near_switch must be a number >= 0");
      }
      w.near_switch = *rel;
    } else {
      finding_error(path, value,
                    "finding.where." + name + ": unknown key; allowed: n, kappa, near_switch");
    }
  }
  return w;
}

// max_count and max_share: how often the finding may occur.
void parse_bound(const std::string& path, const std::string& name, const toml::node& value,
                 KnownFinding& k) {
  if (name == "max_count") {
    const auto count = value.value_exact<int64_t>();
    if (!count || *count < 0) {
      finding_error(path, value, "finding.max_count must be an integer >= 0");
    }
    k.max_count = *count;
    return;
  }
  const auto share = value.value<double>();
  if (!share || !(*share >= 0.0 && *share <= 1.0)) {
    finding_error(path, value, "finding.max_share must be a number in [0, 1]");
  }
  k.max_share = *share;
}

KnownFinding parse_finding(const std::string& path, const toml::table& t) {
  KnownFinding k;
  for (const auto& [key, value] : t) {
    const std::string name(key.str());
    if (name == "where") {
      k.where = parse_where(path, value);
      continue;
    }
    if (name == "max_count" || name == "max_share") {
      parse_bound(path, name, value, k);
      continue;
    }
    const auto text = value.value<std::string>();
    std::string* field = name == "id"                ? &k.id
                         : name == "reason"          ? &k.reason
                         : name == "method"          ? &k.method
                         : name == "kind"            ? &k.kind
                         : name == "detail"          ? &k.detail
                         : name == "detail_contains" ? &k.detail_contains
                                                     : nullptr;
    if (!field) {
      finding_error(path, value,
                    "finding." + name +
                        ": unknown key; allowed: id, reason, method, kind, detail, "
                        "detail_contains, where, max_count, max_share");
    }
    if (!text) finding_error(path, value, "finding." + name + " must be a string");
    *field = *text;
  }
  if (k.id.empty() || k.reason.empty() || k.kind.empty()) {
    finding_error(path, t, "a finding needs id, reason and kind");
  }
  const auto& table = check_table();
  if (std::none_of(table.begin(), table.end(),
                   [&](const CheckSpec& c) { return c.name == k.kind; })) {
    std::string allowed;
    for (const auto& c : table) allowed += (allowed.empty() ? "" : ", ") + std::string(c.name);
    finding_error(path, t, "finding.kind: unknown kind " + k.kind + "; allowed: " + allowed);
  }
  return k;
}

bool inside(const std::optional<std::pair<double, double>>& range, double v) {
  return !range || (v >= range->first && v <= range->second);
}

bool within(const FindingWhere& w, const Problem& p) {
  const double k = kappa(p);
  if (!inside(w.n, p.n) || !inside(w.kappa, k)) return false;
  return !w.near_switch || std::abs(k / switch_kappa(p.n) - 1.0) <= *w.near_switch;
}

long long allowed_for(const KnownFinding& k, long long results) {
  if (!k.max_count && !k.max_share) return -1;
  const long long by_share =
      k.max_share ? static_cast<long long>(std::floor(*k.max_share * static_cast<double>(results)))
                  : 0;
  return std::max(k.max_count.value_or(0), by_share);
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
  return (k.method.empty() || k.method == f.method) &&
         (k.kind.empty() || k.kind == check_name(f.kind)) &&
         (k.detail.empty() || k.detail == f.detail) &&
         (k.detail_contains.empty() || f.detail.find(k.detail_contains) != std::string::npos) &&
         within(k.where, f.problem);
}

void mark_stale(std::vector<KnownFinding>& registry,
                const std::map<std::string, long long>& results,
                const std::vector<Problem>& cases) {
  for (auto& k : registry) {
    const auto ran = k.method.empty() ? !results.empty() : results.count(k.method) != 0;
    const bool in_grid = std::any_of(cases.begin(), cases.end(),
                                     [&](const Problem& p) { return within(k.where, p); });
    k.stale = k.matched + k.exceeded == 0 && ran && in_grid;
  }
}

std::string bound_text(const KnownFinding& k) {
  if (!k.max_count && !k.max_share) return "unbounded";
  std::string text = k.max_share
                         ? fmt::format("at most {:g} % of the method's results", 100 * *k.max_share)
                         : fmt::format("at most {}", *k.max_count);
  if (k.max_share && k.max_count) text += fmt::format(" (at least {})", *k.max_count);
  return text;
}

long long mark_known(std::vector<Flag>& flags, std::vector<KnownFinding>& registry,
                     const std::map<std::string, long long>& results) {
  long long known = 0;
  for (auto& k : registry) k.matched = k.exceeded = 0, k.allowed = -1;
  for (auto& f : flags) {
    for (auto& k : registry) {
      if (!matches(k, f)) continue;
      const auto count = results.find(f.method);
      const long long allowed = allowed_for(k, count == results.end() ? 0 : count->second);
      k.allowed = std::max(k.allowed, allowed);
      if (allowed >= 0 && k.matched >= allowed) {
        f.over_bound = k.id;
        ++k.exceeded;
      } else {
        f.known_id = k.id;
        f.known_reason = k.reason;
        ++k.matched;
        ++known;
      }
      break;
    }
  }
  return known;
}

}  // namespace arcverify
