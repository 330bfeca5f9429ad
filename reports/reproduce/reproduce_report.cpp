#include "arcverify/reports/reproduce_report.hpp"

#include <fmt/format.h>

#include "arcverify/results/atomic_file.hpp"
#include "document.hpp"

namespace arcverify::reports {
namespace {

using bundle::Agreement;
using bundle::AgreementCounts;
using bundle::Reproduction;

Json counts_json(const AgreementCounts& c) {
  return {{"identical", c.identical},
          {"within_tolerance", c.within_tolerance},
          {"differ", c.differ},
          {"missing", c.missing}};
}

Json difference_json(const bundle::ResultDifference& d) {
  Json fields = Json::array();
  for (const auto& f : d.fields) {
    fields.push_back({{"field", f.field},
                      {"recorded", f.recorded},
                      {"now", f.now},
                      {"tolerance", f.tolerance},
                      {"beyond", f.beyond}});
  }
  return {{"case_id", d.case_id},
          {"method", d.method},
          {"agreement", bundle::to_string(d.agreement)},
          {"tolerance", d.tolerance},
          {"fields", fields}};
}

Json reproduce_json(const Reproduction& r) {
  Json j = counts_json(r.counts);
  j["verdict"] = reproduce_verdict(r);
  j["reproduced"] = r.reproduced();
  j["archive"] = r.archive;
  j["grid"] = {{"source", r.grid_source}, {"hash", r.grid_hash}};
  j["shard"] = fmt::format("{}/{}", r.shard.k, r.shard.n);
  j["recorded"] = {{"host", r.recorded_host}, {"end", r.recorded_end}, {"dir", r.recorded_dir}};
  Json methods = Json::object();
  for (const auto& m : r.methods) {
    const auto it = r.per_method.find(m);
    methods[m] = counts_json(it == r.per_method.end() ? AgreementCounts{} : it->second);
  }
  j["methods"] = methods;
  j["unavailable_candidates"] = r.unavailable;
  Json env = Json::array();
  for (const auto& e : r.environment_differences) {
    env.push_back({{"key", e.key}, {"recorded", e.recorded}, {"here", e.here}});
  }
  j["environment_differences"] = env;
  Json differences = Json::array();
  for (const auto& d : r.differences) differences.push_back(difference_json(d));
  j["differences"] = differences;
  j["differences_unlisted"] = r.unlisted;
  j["environment_here"] = r.environment_here;
  return j;
}

Table method_table(const Reproduction& r) {
  Table t{{"method", "identical", "within tolerance", "differ", "missing"}, {}};
  for (const auto& m : r.methods) {
    const auto it = r.per_method.find(m);
    const AgreementCounts c = it == r.per_method.end() ? AgreementCounts{} : it->second;
    t.rows.push_back({m, std::to_string(c.identical), std::to_string(c.within_tolerance),
                      std::to_string(c.differ), std::to_string(c.missing)});
  }
  return t;
}

Table difference_table(const Reproduction& r) {
  Table t{{"case", "method", "agreement", "field", "recorded", "now", "judged by"}, {}};
  for (const auto& d : r.differences) {
    for (const auto& f : d.fields) {
      t.rows.push_back({d.case_id, d.method, bundle::to_string(d.agreement), f.field, f.recorded,
                        f.now, f.tolerance + (f.beyond ? " (beyond)" : "")});
    }
  }
  return t;
}

Document reproduce_document(const Reproduction& r) {
  Document doc;
  doc.title = "arcverify reproduce: " + r.archive;
  doc.html_name = "reproduce.html";
  doc.paragraph("**" + reproduce_verdict(r) + "**");
  doc.paragraph(fmt::format(
      "Grid {} (`{}`), shard {}/{}, recorded on {} (ended {}); the bundle's files are in `{}`, "
      "this machine's results in `{}/results.jsonl`. Wall times are never compared.",
      r.grid_source, r.grid_hash, r.shard.k, r.shard.n, r.recorded_host, r.recorded_end,
      r.recorded_dir, r.out_dir));
  doc.heading("Results by method");
  doc.table(method_table(r));
  if (!r.unavailable.empty()) {
    doc.heading("Candidates that cannot run here");
    for (const auto& u : r.unavailable) doc.paragraph("`" + u + "`");
  }
  doc.heading("Environment: recorded and here");
  if (r.environment_differences.empty()) {
    doc.paragraph("No difference between the bundle's environment.json and this machine.");
  } else {
    Table env{{"key", "recorded", "here"}, {}};
    for (const auto& e : r.environment_differences) env.rows.push_back({e.key, e.recorded, e.here});
    doc.table(env);
  }
  doc.heading("Differences");
  doc.paragraph(
      "Each field judged by its rule: numbers by the method's tolerance (named), status, "
      "bound and options equal, iteration counts and messages listed but not judged. Those "
      "that differ first, then the missing, then those within tolerance.");
  if (r.differences.empty()) {
    doc.paragraph("None: every result is bit-identical.");
  } else {
    doc.table(difference_table(r));
  }
  if (r.unlisted > 0) doc.paragraph(fmt::format("{} more differences not listed.", r.unlisted));
  return doc;
}

}  // namespace

std::string reproduce_verdict(const Reproduction& r) {
  const auto& c = r.counts;
  const std::string counts = fmt::format("{} identical, {} within tolerance, {} differ, {} missing",
                                         c.identical, c.within_tolerance, c.differ, c.missing);
  if (!r.reproduced()) return "NOT REPRODUCED: " + counts;
  return (c.missing > 0 ? "REPRODUCED IN PART (results missing here): " : "REPRODUCED: ") + counts;
}

std::vector<std::string> write_reproduce_report(const Reproduction& r) {
  const Document doc = reproduce_document(r);
  const std::vector<std::string> files{r.out_dir + "/reproduce.md", r.out_dir + "/reproduce.html",
                                       r.out_dir + "/reproduce.json"};
  write_text_atomically(files[0], to_markdown(doc));
  write_text_atomically(files[1], to_html(doc));
  write_json_atomically(files[2], reproduce_json(r));
  return files;
}

}  // namespace arcverify::reports
