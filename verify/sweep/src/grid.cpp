#include "arcverify/sweep/grid.hpp"

#include <fmt/format.h>

#include <toml++/toml.h>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "arcverify/candidates/candidate_table.hpp"
#include "arcverify/methods/catalogue.hpp"
#include "arcverify/methods/named_variant.hpp"
#include "arcverify/results/result_fields.hpp"
#include "arcverify/solver/closed_form.hpp"
#include "arcverify/sweep/grid_candidates.hpp"
#include "grid_axis.hpp"
#include "grid_candidates_toml.hpp"

namespace arcverify {
namespace {

using detail::grid_error;
using Axes = std::map<std::string, std::vector<double>>;

void unique_in_order(std::vector<double>& values) {
  std::vector<double> out;
  std::set<double> seen;
  for (double v : values) {
    if (seen.insert(v).second) out.push_back(v);
  }
  values = out;
}

// Before expanding: the product of the axes' sizes, against the bound of a grid.
void check_grid_size(const Axes& axes, const std::string& source) {
  const auto size = [&](const char* axis) {
    const auto it = axes.find(axis);
    return it == axes.end() ? 0.0 : static_cast<double>(it->second.size());
  };
  const double strengths = size("kappa") + size("phi") + size("switch_offsets");
  const double cases = size("n") * strengths * size("tf") * size("c");
  if (cases > detail::grid_cases_max) {
    throw InvalidInput(
        fmt::format("{}: [grid] expands to {:.0f} cases; at most {} (split it "
                    "into several grids)",
                    source, cases, detail::grid_cases_max));
  }
}

std::string option_text(const toml::node& node) {
  if (const auto s = node.value<std::string>()) return *s;
  if (node.is_integer()) return std::to_string(*node.value<long long>());
  if (const auto d = node.value<double>()) return fmt::format("{}", *d);
  if (const auto b = node.value<bool>()) return *b ? "true" : "false";
  return "";
}

void check_top_level(const toml::table& root, const std::string& source) {
  for (const auto& [key, node] : root) {
    const std::string k(key.str());
    if (k != "grid" && k != "run" && k != "options" && k != "tolerances" && k != "candidates" &&
        k != "variants") {
      grid_error(source, node, k,
                 "unknown key; allowed: grid, run, options, tolerances, candidates, variants");
    }
    if (!node.is_table()) grid_error(source, node, k, "must be a table");
  }
}

std::vector<double> switch_offsets(const std::string& source, const toml::node& node) {
  const auto* list = node.as_array();
  if (!list || list->empty())
    grid_error(source, node, "grid.switch_offsets", "must be a non-empty list");
  std::vector<double> offsets;
  for (const auto& item : *list) {
    const auto v = item.value<double>();
    if (!v || !(*v > -1.0) || !std::isfinite(*v)) {
      grid_error(source, item, "grid.switch_offsets", "entries must be numbers > -1");
    }
    offsets.push_back(*v);
  }
  return offsets;
}

// [grid]: every axis, checked for the combinations it allows.
Axes parse_axes(const toml::table& g, const std::string& source) {
  Axes axes;
  for (const auto& [key, node] : g) {
    const std::string k(key.str());
    if (k == "switch_offsets") {
      axes[k] = switch_offsets(source, node);
    } else if (k == "n" || k == "tf" || k == "phi" || k == "c" || k == "kappa") {
      axes[k] = detail::axis_values(source, node, "grid." + k, k == "n");
    } else {
      grid_error(source, node, "grid." + k,
                 "unknown key; allowed: n, tf, phi, c, kappa, switch_offsets");
    }
  }
  for (const char* required : {"n", "tf", "c"}) {
    if (!axes.count(required)) throw InvalidInput(source + ": [grid] needs " + required);
  }
  const bool by_kappa = axes.count("kappa") > 0;
  if (by_kappa == (axes.count("phi") > 0)) {
    throw InvalidInput(source + ": [grid] needs exactly one of phi and kappa");
  }
  if (axes.count("switch_offsets") && !by_kappa) {
    throw InvalidInput(source + ": [grid] switch_offsets needs kappa");
  }
  // Duplicate values on an axis keep their first position, so every case is distinct.
  for (auto& [name, values] : axes) unique_in_order(values);
  check_grid_size(axes, source);
  return axes;
}

// Expansion: n, then kappa (or phi), then tf, then c, in the order given; switch points after
// the kappa list.
void expand_cases(Grid& grid, Axes& axes, int line) {
  const bool by_kappa = axes.count("kappa") > 0;
  for (double n_value : axes["n"]) {
    const int n = static_cast<int>(n_value);
    std::vector<double> strengths = by_kappa ? axes["kappa"] : axes["phi"];
    if (by_kappa) {
      for (double d : axes["switch_offsets"]) strengths.push_back(switch_kappa(n) * (1.0 + d));
      unique_in_order(strengths);
    }
    for (double strength : strengths) {
      for (double tf : axes["tf"]) {
        for (double c : axes["c"]) {
          Problem p{n, tf, by_kappa ? strength * c / (tf * tf) : strength, c};
          try {
            validate(p);
          } catch (const InvalidInput& e) {
            throw InvalidInput(fmt::format("{}:{}: grid: case n={} tf={} phi={} c={}: {}",
                                           grid.source, line, n, tf, p.phi, c, e.what()));
          }
          grid.cases.push_back({p});
        }
      }
    }
  }
}

std::vector<std::string> parse_methods(const std::string& source, const toml::node& node) {
  std::string list;
  if (const auto s = node.value<std::string>()) {
    list = *s;
  } else if (const auto* items = node.as_array()) {
    for (const auto& item : *items) {
      const auto name = item.value<std::string>();
      if (!name) grid_error(source, item, "run.methods", "entries must be method names");
      list += (list.empty() ? "" : ",") + *name;
    }
    if (list.empty())
      grid_error(source, node, "run.methods", "empty list: give at least one method");
  } else {
    grid_error(source, node, "run.methods", "must be \"all\" or a list of method names");
  }
  try {
    return parse_method_list(list);
  } catch (const InvalidInput& e) {
    grid_error(source, node, "run.methods", e.what());
  }
}

void parse_run(Grid& grid, const toml::table& run) {
  for (const auto& [key, node] : run) {
    const std::string k(key.str());
    if (k == "methods") {
      grid.methods = parse_methods(grid.source, node);
    } else if (k == "case_timeout_s") {
      const auto v = node.value<double>();
      if (!v || !(*v > 0) || !std::isfinite(*v)) {
        grid_error(grid.source, node, "run.case_timeout_s", "must be a number > 0");
      }
      grid.case_timeout_s = *v;
    } else {
      grid_error(grid.source, node, "run." + k, "unknown key; allowed: methods, case_timeout_s");
    }
  }
}

// The METHOD of [options.METHOD] and [tolerances.METHOD]: refused as run.methods refuses one,
// with the list of methods.
void require_method(const std::string& source, const toml::node& node, const std::string& key,
                    const std::string& m) {
  if (find_method(m)) return;
  try {
    parse_method_list(m);
  } catch (const InvalidInput& e) {
    grid_error(source, node, key, e.what());
  }
  grid_error(source, node, key,
             "'" + m + "' is not one method: options and tolerances are per method");
}

void parse_options(Grid& grid, const toml::table& options) {
  for (const auto& [method, table] : options) {
    const std::string m(method.str());
    const auto* t = table.as_table();
    if (!t) grid_error(grid.source, table, "options." + m, "must be a table");
    require_method(grid.source, table, "options." + m, m);
    for (const auto& [key, value] : *t) {
      const std::string k(key.str());
      try {
        add_override(grid.options, m + "." + k + "=" + option_text(value));
      } catch (const InvalidInput& e) {
        grid_error(grid.source, value, "options." + m + "." + k, e.what());
      }
    }
  }
}

// A declared variant or candidate runs whether or not [run] methods names it.
void join_methods(Grid& grid, const std::string& name) {
  if (std::find(grid.methods.begin(), grid.methods.end(), name) == grid.methods.end())
    grid.methods.push_back(name);
}

// [variants.NAME] method = "...", options = { key = value, ... }: added to the catalogue.
std::vector<VariantSpec> parse_variants(const std::string& source, const toml::table& variants) {
  std::vector<VariantSpec> out;
  for (const auto& [key, node] : variants) {
    VariantSpec v;
    v.name = std::string(key.str());
    const std::string prefix = "variants." + v.name;
    const auto* t = node.as_table();
    if (!t) grid_error(source, node, prefix, "must be a table");
    for (const auto& [k, value] : *t) {
      const std::string name(k.str());
      if (name == "method") {
        const auto base = value.value<std::string>();
        if (!base) grid_error(source, value, prefix + ".method", "must be a method name");
        v.base = *base;
      } else if (name == "options") {
        const auto* options = value.as_table();
        if (!options) grid_error(source, value, prefix + ".options", "must be a table");
        for (const auto& [option, v2] : *options)
          v.assignments.push_back(std::string(option.str()) + "=" + option_text(v2));
      } else {
        grid_error(source, value, prefix + "." + name, "unknown key; allowed: method, options");
      }
    }
    if (v.base.empty()) grid_error(source, node, prefix, "needs method = \"...\"");
    try {
      if (is_candidate(v.base))  // a candidate takes no options: a variant of it is a second name
        throw InvalidInput("variant '" + v.name + "': method '" + v.base +
                           "' is not a method of the catalogue");
      add_variant(v);
    } catch (const InvalidInput& e) {
      grid_error(source, node, prefix, e.what());
    }
    out.push_back(v);
  }
  return out;
}

void parse_tolerances(Grid& grid, const toml::table& tolerances) {
  for (const auto& [method, table] : tolerances) {
    const std::string m(method.str());
    const auto* t = table.as_table();
    if (!t) grid_error(grid.source, table, "tolerances." + m, "must be a table");
    require_method(grid.source, table, "tolerances." + m, m);
    ToleranceOverride o;
    for (const auto& [key, value] : *t) {
      const std::string k(key.str());
      const auto v = value.value<double>();
      const std::string name = "tolerances." + m + "." + k;
      if (!v || !(*v > 0)) grid_error(grid.source, value, name, "must be a number > 0");
      if (k == "s_max_rel") {
        o.s_max_rel = *v;
      } else if (k == "feasibility") {
        o.feasibility = *v;
      } else {
        grid_error(grid.source, value, name, "unknown key; allowed: s_max_rel, feasibility");
      }
    }
    grid.tolerances[m] = o;
  }
}

}  // namespace

std::uint64_t fnv1a(std::uint64_t h, std::string_view text) {
  for (const unsigned char ch : text) {
    h ^= ch;
    h *= 1099511628211ull;
  }
  return h;
}

// Streams the case ids into the hash: no copy of the expansion is built.
void refresh_hash(Grid& grid) {
  std::uint64_t h = 1469598103934665603ull;
  for (const auto& c : grid.cases) h = fnv1a(h, c.id() + "\n");
  Json j;
  j["methods"] = grid.methods;
  Json options = Json::object();
  for (const auto& [method, list] : grid.options) options[method] = options_to_json(list);
  j["options"] = options;
  Json tolerances = Json::object();
  for (const auto& [method, t] : grid.tolerances) {
    tolerances[method] = {t.s_max_rel, t.feasibility};
  }
  j["tolerances"] = tolerances;
  j["case_timeout_s"] = grid.case_timeout_s;
  Json candidates = Json::array();
  for (const auto& c : grid.candidates)
    candidates.push_back(candidate_json(candidate_record(c, {})));
  if (!grid.candidates.empty()) j["candidates"] = candidates;  // older grids hash as before
  Json variants = Json::array();
  for (const auto& v : grid.variants) variants.push_back({v.name, v.base, v.assignments});
  if (!grid.variants.empty()) j["variants"] = variants;
  grid.hash = fmt::format("{:016x}", fnv1a(h, j.dump()));
}

Grid load_grid_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InvalidInput("grid file " + path + ": cannot be read");
  std::stringstream text;
  text << in.rdbuf();
  return parse_grid(text.str(), path);
}

Grid parse_grid(const std::string& text, const std::string& source) {
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw InvalidInput(
        fmt::format("{}:{}: syntax error: {}", source, e.source().begin.line, e.description()));
  }
  Grid grid;
  grid.source = source;
  grid.text = text;
  check_top_level(root, source);
  const auto* g = root["grid"].as_table();
  if (!g) throw InvalidInput(source + ": missing [grid] table");
  Axes axes = parse_axes(*g, source);
  expand_cases(grid, axes, g->source().begin.line);
  grid.methods = method_names();
  std::vector<CandidateSpec> candidates;
  if (const auto* c = root["candidates"].as_table()) {
    candidates = detail::parse_candidates(source, *c);
    for (const auto& spec : candidates) {
      try {
        add_candidate(spec);  // before [run]: its methods may name them
      } catch (const InvalidInput& e) {
        grid_error(source, *c, "candidates." + spec.name, e.what());
      }
    }
  }
  if (const auto* v = root["variants"].as_table()) grid.variants = parse_variants(source, *v);
  if (const auto* run = root["run"].as_table()) parse_run(grid, *run);
  for (const auto& v : grid.variants) join_methods(grid, v.name);
  for (const auto& spec : candidates) {
    grid.candidates.push_back(spec);
    join_methods(grid, spec.name);
  }
  if (const auto* options = root["options"].as_table()) parse_options(grid, *options);
  if (const auto* tolerances = root["tolerances"].as_table()) parse_tolerances(grid, *tolerances);
  refresh_hash(grid);
  return grid;
}

void add_grid_candidate(Grid& grid, const CandidateSpec& spec) {
  add_candidate(spec);
  grid.candidates.push_back(spec);
  join_methods(grid, spec.name);
  refresh_hash(grid);
}

void set_methods(Grid& grid, const std::vector<std::string>& methods) {
  grid.methods = methods;
  refresh_hash(grid);
}

}  // namespace arcverify
