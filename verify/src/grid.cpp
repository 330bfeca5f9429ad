#include "arcverify/verify/grid.hpp"

#include <fmt/format.h>

#include <toml++/toml.h>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace arcverify {
namespace {

// The built-in default: n 3..12; kappa over both regimes (1e-2..1e6) and closely around each
// n's switch; three t_f and three c, so every (n, kappa) appears 9 times (the equal-kappa
// consistency check). 10 x (15 + 9) x 3 x 3 = 2160 cases.
const char* const kDefaultGrid = R"(# arcverify built-in default grid
[grid]
n = { range = [3, 12] }
kappa = { logspace = [1e-2, 1e6, 15] }
switch_offsets = [-1e-2, -1e-4, -1e-6, -1e-9, 0.0, 1e-9, 1e-6, 1e-4, 1e-2]
tf = [0.5, 2.0, 8.0]
c = [0.5, 1.0, 4.0]

[run]
methods = "all"
case_timeout_s = 60.0
)";

[[noreturn]] void fail(const std::string& source, const toml::node& node, const std::string& key,
                       const std::string& what) {
  throw InvalidInput(fmt::format("{}:{}: {}: {}", source, node.source().begin.line, key, what));
}

std::string show(double v) {
  return fmt::format("{}", v);
}

// An axis: a list of numbers, or one of the spacing tables.
std::vector<double> axis_values(const std::string& source, const toml::node& node,
                                const std::string& key, bool integer_axis) {
  std::vector<double> values;
  if (const auto* list = node.as_array()) {
    for (const auto& item : *list) {
      const auto v = item.value<double>();
      if (!v) fail(source, item, key, "list entries must be numbers");
      values.push_back(*v);
    }
  } else if (const auto* table = node.as_table()) {
    if (table->size() != 1)
      fail(source, node, key, "give exactly one of linspace, logspace, range");
    const auto first = table->begin();
    const auto& kind = first->first;
    const auto& spec = first->second;
    const auto* args = spec.as_array();
    const std::string name(kind.str());
    std::vector<double> a;
    if (args) {
      for (const auto& item : *args) {
        const auto v = item.value<double>();
        if (!v) fail(source, item, key + "." + name, "entries must be numbers");
        a.push_back(*v);
      }
    }
    if (name == "linspace" || name == "logspace") {
      if (a.size() != 3 || a[2] < 1 || a[2] != std::floor(a[2])) {
        fail(source, spec, key + "." + name,
             "must be [start, stop, count] with integer count >= 1");
      }
      const int count = static_cast<int>(a[2]);
      if (name == "logspace" && !(a[0] > 0 && a[1] > 0)) {
        fail(source, spec, key + ".logspace",
             "start and stop must be > 0 (they are values, not exponents)");
      }
      for (int i = 0; i < count; ++i) {
        const double f = count == 1 ? 0.0 : static_cast<double>(i) / (count - 1);
        values.push_back(
            name == "linspace"
                ? (i + 1 == count && count > 1 ? a[1] : a[0] + (a[1] - a[0]) * f)
                : (i + 1 == count && count > 1
                       ? a[1]
                       : std::exp(std::log(a[0]) + (std::log(a[1]) - std::log(a[0])) * f)));
      }
    } else if (name == "range" && integer_axis) {
      if (a.size() != 2 || a[0] != std::floor(a[0]) || a[1] != std::floor(a[1]) || a[1] < a[0]) {
        fail(source, spec, key + ".range", "must be [first, last], integers, first <= last");
      }
      if (a[1] - a[0] > 1e6) fail(source, spec, key + ".range", "more than 1e6 values");
      for (double v = a[0]; v <= a[1]; ++v) values.push_back(v);
    } else {
      fail(source, node, key,
           "unknown spacing '" + name + "'; allowed: linspace, logspace" +
               (integer_axis ? ", range" : ""));
    }
  } else {
    fail(source, node, key, "must be a list or an inline table (linspace, logspace, range)");
  }
  if (values.empty()) fail(source, node, key, "empty list: give at least one value");
  for (double v : values) {
    if (integer_axis) {
      try {
        checked_degree(v);
      } catch (const InvalidInput& e) {
        fail(source, node, key, e.what());
      }
    } else if (!std::isfinite(v) || !(v > 0)) {
      fail(source, node, key, "values must be finite and > 0, got " + show(v));
    }
  }
  return values;
}

void unique_in_order(std::vector<double>& values) {
  std::vector<double> out;
  for (double v : values) {
    if (std::find(out.begin(), out.end(), v) == out.end()) out.push_back(v);
  }
  values = out;
}

std::string option_text(const toml::node& node) {
  if (const auto s = node.value<std::string>()) return *s;
  if (node.is_integer()) return std::to_string(*node.value<long long>());
  if (const auto d = node.value<double>()) return show(*d);
  if (const auto b = node.value<bool>()) return *b ? "true" : "false";
  return "";
}

std::uint64_t fnv1a(std::uint64_t h, const std::string& text) {
  for (unsigned char ch : text) {
    h ^= ch;
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace

// Streams the case ids into the hash: no copy of the expansion is built.
void refresh_hash(Grid& grid) {
  std::uint64_t h = 1469598103934665603ull;
  for (const auto& c : grid.cases) h = fnv1a(h, c.id() + "\n");
  Json j;
  j["methods"] = grid.methods;
  Json options = Json::object();
  for (const auto& [method, list] : grid.options) {
    for (const auto& [key, value] : list) {
      std::visit([&](const auto& v) { options[method][key] = v; }, value);
    }
  }
  j["options"] = options;
  Json tolerances = Json::object();
  for (const auto& [method, t] : grid.tolerances) {
    tolerances[method] = {t.s_max_rel, t.feasibility};
  }
  j["tolerances"] = tolerances;
  j["case_timeout_s"] = grid.case_timeout_s;
  grid.hash = fmt::format("{:016x}", fnv1a(h, j.dump()));
}

double switch_kappa(int n) {
  const double root = (n - 1.0) * std::pow((n - 1.0) / (n - 2.0), n - 2);
  return root * root;
}

std::string case_id(const Problem& p) {
  return fmt::format("n{}_tf{}_phi{}_c{}", p.n, p.tf, p.phi, p.c);
}

const std::string& default_grid_text() {
  static const std::string text = kDefaultGrid;
  return text;
}

Grid default_grid() {
  return parse_grid(default_grid_text(), "built-in default");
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
  for (const auto& [key, node] : root) {
    const std::string k(key.str());
    if (k != "grid" && k != "run" && k != "options" && k != "tolerances") {
      fail(source, node, k, "unknown key; allowed: grid, run, options, tolerances");
    }
    if (!node.is_table()) fail(source, node, k, "must be a table");
  }
  const auto* g = root["grid"].as_table();
  if (!g) throw InvalidInput(source + ": missing [grid] table");
  std::map<std::string, std::vector<double>> axes;
  for (const auto& [key, node] : *g) {
    const std::string k(key.str());
    if (k == "switch_offsets") {
      const auto* list = node.as_array();
      if (!list || list->empty())
        fail(source, node, "grid.switch_offsets", "must be a non-empty list");
      std::vector<double> offsets;
      for (const auto& item : *list) {
        const auto v = item.value<double>();
        if (!v || !(*v > -1.0) || !std::isfinite(*v)) {
          fail(source, item, "grid.switch_offsets", "entries must be numbers > -1");
        }
        offsets.push_back(*v);
      }
      axes[k] = offsets;
    } else if (k == "n" || k == "tf" || k == "phi" || k == "c" || k == "kappa") {
      axes[k] = axis_values(source, node, "grid." + k, k == "n");
    } else {
      fail(source, node, "grid." + k, "unknown key; allowed: n, tf, phi, c, kappa, switch_offsets");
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

  // Expansion: n, then kappa (or phi), then tf, then c, in the order given; switch points after
  // the kappa list. Duplicate values on an axis keep their first position, so every case of
  // the product is distinct.
  for (auto& [name, values] : axes) unique_in_order(values);
  const int line = g->source().begin.line;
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
            throw InvalidInput(fmt::format("{}:{}: grid: case n={} tf={} phi={} c={}: {}", source,
                                           line, n, tf, p.phi, c, e.what()));
          }
          grid.cases.push_back({p});
        }
      }
    }
  }

  grid.methods = method_names();
  if (const auto* run = root["run"].as_table()) {
    for (const auto& [key, node] : *run) {
      const std::string k(key.str());
      if (k == "methods") {
        if (const auto s = node.value<std::string>()) {
          try {
            grid.methods = parse_method_list(*s);
          } catch (const InvalidInput& e) {
            fail(source, node, "run.methods", e.what());
          }
        } else if (const auto* list = node.as_array()) {
          std::string joined;
          for (const auto& item : *list) {
            const auto s2 = item.value<std::string>();
            if (!s2) fail(source, item, "run.methods", "entries must be method names");
            joined += (joined.empty() ? "" : ",") + *s2;
          }
          if (joined.empty())
            fail(source, node, "run.methods", "empty list: give at least one method");
          try {
            grid.methods = parse_method_list(joined);
          } catch (const InvalidInput& e) {
            fail(source, node, "run.methods", e.what());
          }
        } else {
          fail(source, node, "run.methods", "must be \"all\" or a list of method names");
        }
      } else if (k == "case_timeout_s") {
        const auto v = node.value<double>();
        if (!v || !(*v > 0) || !std::isfinite(*v)) {
          fail(source, node, "run.case_timeout_s", "must be a number > 0");
        }
        grid.case_timeout_s = *v;
      } else {
        fail(source, node, "run." + k, "unknown key; allowed: methods, case_timeout_s");
      }
    }
  }
  if (const auto* options = root["options"].as_table()) {
    for (const auto& [method, table] : *options) {
      const auto* t = table.as_table();
      if (!t) fail(source, table, "options." + std::string(method.str()), "must be a table");
      for (const auto& [key, value] : *t) {
        const std::string assignment =
            std::string(method.str()) + "." + std::string(key.str()) + "=" + option_text(value);
        try {
          add_override(grid.options, assignment);
        } catch (const InvalidInput& e) {
          fail(source, value, "options." + std::string(method.str()) + "." + std::string(key.str()),
               e.what());
        }
      }
    }
  }
  if (const auto* tolerances = root["tolerances"].as_table()) {
    for (const auto& [method, table] : *tolerances) {
      const std::string m(method.str());
      const auto* t = table.as_table();
      if (!t) fail(source, table, "tolerances." + m, "must be a table");
      if (!find_method(m)) fail(source, table, "tolerances." + m, "unknown method");
      ToleranceOverride o;
      for (const auto& [key, value] : *t) {
        const std::string k(key.str());
        const auto v = value.value<double>();
        if (!v || !(*v > 0))
          fail(source, value, "tolerances." + m + "." + k, "must be a number > 0");
        if (k == "s_max_rel") {
          o.s_max_rel = *v;
        } else if (k == "feasibility") {
          o.feasibility = *v;
        } else {
          fail(source, value, "tolerances." + m + "." + k,
               "unknown key; allowed: s_max_rel, feasibility");
        }
      }
      grid.tolerances[m] = o;
    }
  }
  refresh_hash(grid);
  return grid;
}

void set_methods(Grid& grid, const std::vector<std::string>& methods) {
  grid.methods = methods;
  refresh_hash(grid);
}

}  // namespace arcverify
