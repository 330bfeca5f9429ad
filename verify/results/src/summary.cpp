#include "arcverify/results/summary.hpp"

#include "arcverify/results/atomic_file.hpp"
#include "record_fields.hpp"

namespace arcverify {
namespace {

using record::Fields;
using record::Kind;
using record::number;

Summary::MethodFigures figures_from(const Fields& f) {
  Summary::MethodFigures m;
  m.results = f.integer("results");
  m.ok = f.integer("ok");
  m.worst_error = f.number("worst_error");
  m.median_error = f.number("median_error");
  m.worst_violation = f.number("worst_violation");
  m.median_time_s = f.number("median_time_s");
  m.total_time_s = f.number("total_time_s");
  m.new_flags = f.integer("new_flags");
  m.known_flags = f.integer("known_flags");
  m.proved = f.integer("proved");
  m.tolerance_s_max = f.number("tolerance_s_max");
  m.tolerance_feasibility = f.number("tolerance_feasibility");
  return m;
}

Summary::Flag flag_from(const Fields& f) {
  Summary::Flag flag;
  flag.case_id = f.text("case_id");
  try {
    flag.problem = case_from_json(f.at("case", Kind::object));
  } catch (const Json::exception& e) {
    f.refuse("case", std::string("is not a case: ") + e.what());
  } catch (const std::invalid_argument& e) {
    f.refuse("case", std::string("is not a case: ") + e.what());
  }
  flag.method = f.text("method");
  flag.kind = f.text("kind");
  flag.detail = f.text("detail");
  flag.size = f.number("size");
  flag.tolerance = f.number("tolerance");
  flag.known = f.at("known", Kind::boolean).get<bool>();
  flag.finding = f.text("finding");
  flag.over_bound = f.text("over_bound");
  if (const Json* command = f.find("reproduce", Kind::string_or_null)) {
    flag.reproduce = Summary::Reproduce{
        command->is_null() ? std::nullopt : std::optional(command->get<std::string>())};
  }
  return flag;
}

Summary::Finding finding_from(const Fields& f) {
  return {f.text("id"),
          f.text("reason"),
          f.integer("matched"),
          f.text("bound"),
          f.integer("allowed"),
          f.integer("exceeded"),
          f.at("stale", Kind::boolean).get<bool>()};
}

Summary::MethodChange change_from(const Fields& f) {
  Summary::MethodChange c;
  c.median_time_ratio = f.number("median_time_ratio");
  c.worst_error_ratio = f.number("worst_error_ratio");
  c.worst_error_before = f.number("worst_error_before");
  c.worst_error_now = f.number("worst_error_now");
  c.ok_before = f.integer("ok_before");
  c.ok_now = f.integer("ok_now");
  c.speed_regression = f.at("speed_regression", Kind::boolean).get<bool>();
  c.accuracy_regression = f.at("accuracy_regression", Kind::boolean).get<bool>();
  return c;
}

// Each element of the array at `key` an object, read by `read`.
template <class Read>
auto objects_of(const Fields& s, const std::string& key, Read read) {
  std::vector<decltype(read(s))> out;
  for (const auto& entry : s.at(key, Kind::array)) {
    if (!entry.is_object()) s.refuse(key, "must hold objects");
    out.push_back(read(Fields(entry, s.where(), s.path(key + "[]"))));
  }
  return out;
}

Summary::TriageGroup triage_group_from(const Fields& f) {
  Summary::TriageGroup g;
  g.method = f.text("method");
  g.kind = f.text("kind");
  g.n = f.integer("n");
  g.tf = f.number("tf");
  g.c = f.number("c");
  for (const auto& edge : f.at("edges", Kind::array)) {
    if (!edge.is_number()) f.refuse("edges", "must hold numbers");
    g.edges.push_back(edge.get<double>());
  }
  g.solves = f.integer("solves");
  g.note = f.text("note");
  return g;
}

Summary::TriageLimits triage_limits_from(const Fields& f) {
  Summary::TriageLimits l;
  l.groups = f.integer("groups");
  l.solves_per_edge = f.integer("solves_per_edge");
  l.edges_per_group = f.integer("edges_per_group");
  l.edge_rel = f.number("edge_rel");
  l.solve_budget_s = f.number("solve_budget_s");
  l.total_budget_s = f.number("total_budget_s");
  l.budget_spent = f.at("budget_spent", Kind::boolean).get<bool>();
  l.groups_found = f.integer("groups_found");
  l.not_bisectable_flags = f.integer("not_bisectable_flags");
  return l;
}

Summary::Tolerances tolerances_from(const Fields& t) {
  Summary::Tolerances out;
  const Fields methods = t.object("methods");
  for (const auto& [name, tolerance] : methods.json().items()) {
    const Fields m = methods.object(name);
    out.methods.emplace_back(
        name, Summary::Tolerances::PerMethod{m.number("s_max_rel"), m.number("feasibility")});
  }
  for (const auto& [key, value] : t.json().items()) {
    if (key != "methods" && key != "checks") out.constants.emplace_back(key, t.number(key));
  }
  if (t.find("checks", Kind::object)) {
    const Fields checks = t.object("checks");
    out.checks.emplace();
    for (const auto& [check, keys] : checks.json().items()) {
      std::vector<std::string> names;
      for (const auto& k : checks.at(check, Kind::array)) {
        if (!k.is_string()) checks.refuse(check, "must hold strings");
        names.push_back(k.get<std::string>());
      }
      out.checks->emplace_back(check, names);
    }
  }
  return out;
}

Summary::BaselineChange baseline_from(const Fields& b) {
  Summary::BaselineChange out;
  out.source = b.text("source");
  out.appeared_flags = objects_of(b, "appeared_flags", flag_from);
  out.vanished_flags = objects_of(b, "vanished_flags", flag_from);
  const Fields methods = b.object("methods");
  for (const auto& [name, change] : methods.json().items()) {
    out.methods.emplace_back(name, change_from(methods.object(name)));
  }
  return out;
}

}  // namespace

Summary summary_from_json(const Json& j, const std::string& where) {
  if (!j.is_object()) throw InvalidInput(where + ": must be a JSON object (a report's summary)");
  const Fields s(j, where);
  Summary out;
  out.verdict = s.text("verdict");
  out.new_flags = s.integer("new_flags");
  out.known_flags = s.integer("known_flags");
  out.results = s.integer("results");
  const Fields methods = s.object("methods");
  for (const auto& [name, figures] : methods.json().items()) {
    out.methods.emplace_back(name, figures_from(methods.object(name)));
  }
  out.flags = objects_of(s, "flags", flag_from);
  out.registry = objects_of(s, "registry", finding_from);
  out.tolerances = tolerances_from(s.object("tolerances"));
  out.manifest = manifest_from_json(s.at("manifest", Kind::object), where, "manifest.");
  if (s.find("triage", Kind::array)) out.triage = objects_of(s, "triage", triage_group_from);
  if (s.find("triage_limits", Kind::object)) {
    out.triage_limits = triage_limits_from(s.object("triage_limits"));
  }
  if (const auto it = j.find("baseline"); it != j.end() && !it->is_null()) {
    out.baseline = baseline_from(s.object("baseline"));
  }
  if (s.find("plots", Kind::object)) {
    const Fields p = s.object("plots");
    out.plots = Summary::Plots{p.integer("written"), p.text("problem")};
  }
  return out;
}

Summary::Tolerances tolerances_from_json(const Json& j, const std::string& where) {
  if (!j.is_object()) throw InvalidInput(where + ": tolerances must be a JSON object");
  return tolerances_from(Fields(j, where, "tolerances."));
}

Summary read_summary(const std::string& path) {
  return summary_from_json(read_json_file(path), path);
}

Json figures_json(const Summary::MethodFigures& s) {
  return {{"results", s.results},
          {"ok", s.ok},
          {"worst_error", number(s.worst_error)},
          {"median_error", number(s.median_error)},
          {"worst_violation", number(s.worst_violation)},
          {"median_time_s", number(s.median_time_s)},
          {"total_time_s", number(s.total_time_s)},
          {"new_flags", s.new_flags},
          {"known_flags", s.known_flags},
          {"proved", s.proved},
          {"tolerance_s_max", number(s.tolerance_s_max)},
          {"tolerance_feasibility", number(s.tolerance_feasibility)}};
}

namespace {

Json flag_json(const Summary::Flag& f) {
  Json j{{"case_id", f.case_id},
         {"case", case_to_json(f.problem)},
         {"method", f.method},
         {"kind", f.kind},
         {"detail", f.detail},
         {"size", number(f.size)},
         {"tolerance", number(f.tolerance)},
         {"known", f.known},
         {"finding", f.finding},
         {"over_bound", f.over_bound}};
  if (f.reproduce) j["reproduce"] = f.reproduce->command ? Json(*f.reproduce->command) : Json();
  return j;
}

Json finding_json(const Summary::Finding& k) {
  return {{"id", k.id},       {"reason", k.reason},   {"matched", k.matched},
          {"bound", k.bound}, {"allowed", k.allowed}, {"exceeded", k.exceeded},
          {"stale", k.stale}};
}

Json triage_json(const std::vector<Summary::TriageGroup>& groups) {
  Json out = Json::array();
  for (const auto& g : groups) {
    Json edges = Json::array();
    for (const double e : g.edges) edges.push_back(number(e));
    out.push_back({{"method", g.method},
                   {"kind", g.kind},
                   {"n", g.n},
                   {"tf", number(g.tf)},
                   {"c", number(g.c)},
                   {"edges", edges},
                   {"solves", g.solves},
                   {"note", g.note}});
  }
  return out;
}

Json triage_limits_json(const Summary::TriageLimits& l) {
  return {{"groups", l.groups},
          {"solves_per_edge", l.solves_per_edge},
          {"edges_per_group", l.edges_per_group},
          {"edge_rel", number(l.edge_rel)},
          {"solve_budget_s", number(l.solve_budget_s)},
          {"total_budget_s", number(l.total_budget_s)},
          {"budget_spent", l.budget_spent},
          {"groups_found", l.groups_found},
          {"not_bisectable_flags", l.not_bisectable_flags}};
}

// "methods", then the constants in the order they were read or made, then "checks".
Json tolerances_json(const Summary::Tolerances& t) {
  Json methods = Json::object();
  for (const auto& [name, m] : t.methods) {
    methods[name] = {{"s_max_rel", number(m.s_max_rel)}, {"feasibility", number(m.feasibility)}};
  }
  Json out{{"methods", methods}};
  for (const auto& [key, value] : t.constants) out[key] = number(value);
  if (t.checks) {
    Json checks = Json::object();
    for (const auto& [check, keys] : *t.checks) checks[check] = keys;
    out["checks"] = checks;
  }
  return out;
}

Json flags_json(const std::vector<Summary::Flag>& flags) {
  Json out = Json::array();
  for (const auto& f : flags) out.push_back(flag_json(f));
  return out;
}

Json change_json(const Summary::MethodChange& c) {
  return {{"median_time_ratio", number(c.median_time_ratio)},
          {"worst_error_ratio", number(c.worst_error_ratio)},
          {"worst_error_before", number(c.worst_error_before)},
          {"worst_error_now", number(c.worst_error_now)},
          {"ok_before", c.ok_before},
          {"ok_now", c.ok_now},
          {"speed_regression", c.speed_regression},
          {"accuracy_regression", c.accuracy_regression}};
}

Json baseline_json(const Summary::BaselineChange& b) {
  Json methods = Json::object();
  for (const auto& [name, change] : b.methods) methods[name] = change_json(change);
  return {{"source", b.source},
          {"appeared", b.appeared_flags.size()},
          {"vanished", b.vanished_flags.size()},
          {"appeared_flags", flags_json(b.appeared_flags)},
          {"vanished_flags", flags_json(b.vanished_flags)},
          {"methods", methods}};
}

}  // namespace

Json summary_json(const Summary& s) {
  Json j;
  j["verdict"] = s.verdict;
  j["new_flags"] = s.new_flags;
  j["known_flags"] = s.known_flags;
  j["results"] = s.results;
  Json methods = Json::object();
  for (const auto& [name, figures] : s.methods) methods[name] = figures_json(figures);
  j["methods"] = methods;
  j["flags"] = flags_json(s.flags);
  Json registry = Json::array();
  for (const auto& k : s.registry) registry.push_back(finding_json(k));
  j["registry"] = registry;
  j["tolerances"] = tolerances_json(s.tolerances);
  j["manifest"] = manifest_json(s.manifest);
  if (s.triage) j["triage"] = triage_json(*s.triage);
  if (s.triage_limits) j["triage_limits"] = triage_limits_json(*s.triage_limits);
  if (s.baseline) j["baseline"] = baseline_json(*s.baseline);
  if (s.plots) j["plots"] = {{"written", s.plots->written}, {"problem", s.plots->problem}};
  return j;
}

void write_summary(const std::string& path, const Summary& summary) {
  write_json_atomically(path, summary_json(summary));
}

}  // namespace arcverify
