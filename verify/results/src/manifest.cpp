#include "arcverify/results/manifest.hpp"

#include <fmt/format.h>

#include "arcverify/results/atomic_file.hpp"
#include "record_fields.hpp"

namespace arcverify {
namespace {

using record::Fields;
using record::Kind;

Manifest::RecordedGrid grid_from(const Fields& m) {
  const Fields g = m.object("grid");
  Manifest::RecordedGrid grid;
  grid.source = g.text("source");
  grid.hash = g.text("hash");
  grid.text = g.text("text");
  grid.cases = g.integer_or("cases", 0);
  return grid;
}

Manifest::RecordedShard shard_from(const Fields& m) {
  const Fields s = m.object("shard");
  const long long k = s.integer("k"), n = s.integer("n");
  if (!(n >= 1 && n <= limits::shards_max && k >= 1 && k <= n)) {
    throw InvalidInput(fmt::format("{}: shard {}/{}: must be K/N with 1 <= K <= N <= {}", m.where(),
                                   k, n, limits::shards_max));
  }
  return {static_cast<int>(k), static_cast<int>(n)};
}

std::vector<std::string> strings_of(const Fields& m, const std::string& key, bool required) {
  const Json* list = required ? &m.at(key, Kind::array) : m.find(key, Kind::array);
  std::vector<std::string> out;
  if (!list) return out;
  for (const auto& s : *list) {
    if (!s.is_string()) m.refuse(key, "must hold strings");
    out.push_back(s.get<std::string>());
  }
  return out;
}

void read_versions(const Fields& m, Manifest& out) {
  const Fields v = m.object("versions");
  for (const auto& [library, version] : v.json().items()) {
    out.versions.emplace_back(library, v.text(library));
  }
}

// Each value of `key` (when present) an object: method -> its options, each an integer, a
// number or a string.
RecordedOptions options_of(const Fields& m, const std::string& key) {
  RecordedOptions out;
  const Json* all = m.find(key, Kind::object);
  if (!all) return out;
  const Fields f(*all, m.where(), m.path(key));
  for (const auto& [method, options] : all->items()) {
    f.at(method, Kind::object);
    const Fields o(options, m.where(), m.path(key + "." + method));
    Options& into = out.emplace_back(method, Options{}).second;
    for (const auto& [name, value] : options.items()) {
      if (value.is_number_integer()) {
        into.emplace_back(name, value.get<long long>());
      } else if (value.is_number_float()) {
        into.emplace_back(name, value.get<double>());
      } else if (value.is_string()) {
        into.emplace_back(name, value.get<std::string>());
      } else {
        o.refuse(name, "must be an integer, a number or a string");
      }
    }
  }
  return out;
}

std::optional<std::vector<Manifest::MergedShard>> merged_from(const Fields& m) {
  const Json* list = m.find("merged_from", Kind::array);
  if (!list) return std::nullopt;
  std::vector<Manifest::MergedShard> out;
  for (const auto& entry : *list) {
    const Fields f(entry, m.where(), m.path("merged_from[]"));
    if (!entry.is_object()) m.refuse("merged_from", "must hold objects");
    out.push_back(
        {f.text("shard"), f.text("dir"), f.text("host"), f.text("start"), f.text_or_null("end")});
  }
  return out;
}

Manifest::RecordedCandidate candidate_from(const Fields& c) {
  Manifest::RecordedCandidate r;
  r.name = c.text("name");
  r.command = strings_of(c, "command", true);
  r.case_timeout_s = c.at("case_timeout_s", Kind::number).get<double>();
  if (const Json* t = c.find("hello_timeout_s", Kind::number)) r.hello_timeout_s = t->get<double>();
  const Fields env = c.object("env");
  for (const auto& [name, value] : env.json().items()) r.env.emplace_back(name, env.text(name));
  r.cwd = c.text("cwd");
  if (const Json* p = c.find("protocol", Kind::integer)) r.protocol = p->get<long long>();
  if (c.find("hello", Kind::object)) {
    const Fields h = c.object("hello");
    r.hello = Manifest::RecordedCandidate::Hello{h.text_or("name", ""), h.text_or("version", "")};
  }
  return r;
}

std::vector<Manifest::RecordedCandidate> candidates_from(const Fields& m) {
  std::vector<Manifest::RecordedCandidate> out;
  const Json* list = m.find("candidates", Kind::array);
  if (!list) return out;
  for (const auto& entry : *list) {
    if (!entry.is_object()) m.refuse("candidates", "must hold objects");
    out.push_back(candidate_from(Fields(entry, m.where(), m.path("candidates[]"))));
  }
  return out;
}

// Keys no reader requires: absent in hand-made or older manifests, then their defaults.
void read_optional_keys(const Fields& m, Manifest& out) {
  out.tool = m.text_or("tool", out.tool);
  out.command = m.text_or("command", "");
  out.options = options_of(m, "options");
  out.overrides = options_of(m, "overrides");
  if (const Json* t = m.find("case_timeout_s", Kind::number)) out.case_timeout_s = t->get<double>();
  if (const Json* c = m.find("complete", Kind::boolean)) out.complete = c->get<bool>();
  out.resumed = strings_of(m, "resumed", false);
  out.candidates = candidates_from(m);
  if (m.find("results", Kind::object)) {
    const Fields r = m.object("results");
    out.results = Manifest::ResultCount{r.integer("lines"), r.integer("expected")};
  }
  out.merged_from = merged_from(m);
}

}  // namespace

std::string Manifest::version(const std::string& library) const {
  for (const auto& [name, text] : versions)
    if (name == library) return text;
  return "?";
}

Manifest manifest_from_json(const Json& j, const std::string& where, const std::string& prefix) {
  if (!j.is_object()) {
    throw InvalidInput(where + ": " + (prefix.empty() ? "" : "key '" + prefix + "' ") +
                       "must be a JSON object (a sweep's manifest)");
  }
  const Fields m(j, where, prefix);
  Manifest out;
  out.grid = grid_from(m);
  out.methods = strings_of(m, "methods", true);
  out.shard = shard_from(m);
  read_versions(m, out);
  out.start = m.text("start");
  out.host = m.text("host");
  out.jobs = static_cast<int>(m.integer("jobs"));
  read_optional_keys(m, out);
  if (!j.contains("end") || !(j["end"].is_null() || j["end"].is_string())) {
    throw InvalidInput(where + ": key '" + prefix +
                       "end' missing or of another type: must be null or a string");
  }
  out.end = m.text_or_null("end");
  return out;
}

Manifest read_manifest(const std::string& path) {
  return manifest_from_json(read_json_file(path), path);
}

namespace {

Json or_null(const std::optional<std::string>& text) {
  return text ? Json(*text) : Json(nullptr);
}

Json merged_json(const std::vector<Manifest::MergedShard>& shards) {
  Json out = Json::array();
  for (const auto& s : shards) {
    out.push_back({{"shard", s.shard},
                   {"dir", s.dir},
                   {"host", s.host},
                   {"start", s.start},
                   {"end", or_null(s.end)}});
  }
  return out;
}

Json candidates_json(const std::vector<Manifest::RecordedCandidate>& candidates) {
  Json out = Json::array();
  for (const auto& c : candidates) out.push_back(candidate_json(c));
  return out;
}

}  // namespace

// The keys in the order grid_candidates has always written them; the optional ones only when
// the record had them.
Json candidate_json(const Manifest::RecordedCandidate& c) {
  Json env = Json::object();
  for (const auto& [name, value] : c.env) env[name] = value;
  Json j{{"name", c.name}, {"command", c.command}, {"case_timeout_s", c.case_timeout_s}};
  if (c.hello_timeout_s) j["hello_timeout_s"] = *c.hello_timeout_s;
  j["env"] = env;
  j["cwd"] = c.cwd;
  if (c.protocol) j["protocol"] = *c.protocol;
  if (c.hello) j["hello"] = {{"name", c.hello->name}, {"version", c.hello->version}};
  return j;
}

// The keys in the order the manifest has always had them; results and merged_from are added
// at the end of a run and by a merge.
const Options* recorded_for(const RecordedOptions& options, const std::string& method) {
  for (const auto& [name, list] : options) {
    if (name == method) return &list;
  }
  return nullptr;
}

Json recorded_options_json(const RecordedOptions& options) {
  Json all = Json::object();
  for (const auto& [method, list] : options) all[method] = options_to_json(list);
  return all;
}

Json manifest_json(const Manifest& m) {
  Json versions = Json::object();
  for (const auto& [library, version] : m.versions) versions[library] = version;
  Json j{{"tool", m.tool},
         {"versions", versions},
         {"command", m.command},
         {"grid",
          {{"source", m.grid.source},
           {"hash", m.grid.hash},
           {"cases", m.grid.cases},
           {"text", m.grid.text}}},
         {"methods", m.methods},
         {"options", recorded_options_json(m.options)},
         {"overrides", recorded_options_json(m.overrides)},
         {"case_timeout_s", m.case_timeout_s},
         {"shard", {{"k", m.shard.k}, {"n", m.shard.n}}},
         {"jobs", m.jobs},
         {"host", m.host},
         {"start", m.start},
         {"end", or_null(m.end)},
         {"complete", m.complete},
         {"resumed", m.resumed},
         {"candidates", candidates_json(m.candidates)}};
  if (m.results) j["results"] = {{"lines", m.results->lines}, {"expected", m.results->expected}};
  if (m.merged_from) j["merged_from"] = merged_json(*m.merged_from);
  return j;
}

Json manifest_shown_json(const Manifest& manifest) {
  Json shown = manifest_json(manifest);
  shown.erase("options");
  shown["grid"].erase("text");
  return shown;
}

void write_manifest(const std::string& path, const Manifest& manifest) {
  write_json_atomically(path, manifest_json(manifest));
}

}  // namespace arcverify
