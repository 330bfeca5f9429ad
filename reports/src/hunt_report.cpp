#include "arcverify/reports/hunt_report.hpp"

#include <fmt/format.h>

#include "arcverify/results/atomic_file.hpp"
#include "arcverify/results/shell_command.hpp"
#include "flag_reproduce_command.hpp"

namespace arcverify::reports {
namespace {

Json case_json(const HuntCase& c) {
  const Problem p = c.problem();
  return {{"n", c.n}, {"tf", c.tf}, {"phi", p.phi}, {"c", c.c}, {"kappa", c.kappa}};
}

Json box_json(const HuntBox& b) {
  return {{"n", {b.n_lo, b.n_hi}},
          {"kappa", {b.kappa_lo, b.kappa_hi}},
          {"tf", {b.tf_lo, b.tf_hi}},
          {"c", {b.c_lo, b.c_hi}}};
}

Json finding_json(const Finding& f, const ReproduceContext& context) {
  return {
      {"kind", f.kind},
      {"known", f.known},
      {"case", case_json(f.original)},
      {"badness", f.badness},
      {"shrunk", {{"case", case_json(f.shrunk)}, {"kind", f.kind}, {"badness", f.shrunk_badness}}},
      {"reproduce", reproduce_command(f.shrunk.problem(), f.method, context)},
      {"reproduce_original", reproduce_command(f.original.problem(), f.method, context)}};
}

std::string hunt_markdown(const HuntResult& hunt, const Json& doc) {
  std::string md = fmt::format(
      "# Hunt\n\nSeed {}, {} evaluations of at most {}{}, {:.1f} s. Box: n {}..{}, kappa "
      "{:g}..{:g}, "
      "t_f {:g}..{:g} s, c {:g}..{:g} m.\n\n| method | evaluations | best badness | findings |\n"
      "| --- | --- | --- | --- |\n",
      hunt.seed, hunt.evaluations, hunt.evaluations_limit,
      hunt.budget_cut ? " (cut by --budget-s)" : "", hunt.wall_time_s, hunt.box.n_lo, hunt.box.n_hi,
      hunt.box.kappa_lo, hunt.box.kappa_hi, hunt.box.tf_lo, hunt.box.tf_hi, hunt.box.c_lo,
      hunt.box.c_hi);
  for (const auto& m : hunt.methods) {
    md += fmt::format("| {} | {} | {:.3g} | {} |\n", m.method, m.evaluations, m.best_badness,
                      m.findings.size());
  }
  for (const auto& m : doc.at("methods")) {
    for (const auto& f : m.at("findings")) {
      md += fmt::format("\n## {} {}{}\n\nFound at {}, badness {:.3g}; shrunk to {}.\n\n    {}\n",
                        m.at("method").get<std::string>(), f.at("kind").get<std::string>(),
                        f.at("known").get<bool>() ? " (known)" : "", f.at("case").dump(),
                        f.at("badness").get<double>(), f.at("shrunk").at("case").dump(),
                        f.at("reproduce").get<std::string>());
    }
  }
  return md;
}

}  // namespace

void write_hunt_report(const HuntResult& hunt, const Grid& grid, const std::string& registry_path,
                       const std::string& out_dir) {
  const ReproduceContext context = reproduce_context(grid, registry_path, this_program_word());
  Json methods = Json::array();
  for (const auto& m : hunt.methods) {
    Json findings = Json::array();
    for (const auto& f : m.findings) findings.push_back(finding_json(f, context));
    methods.push_back({{"method", m.method},
                       {"evaluations", m.evaluations},
                       {"best_badness", m.best_badness},
                       {"best_case", case_json(m.best_case)},
                       {"findings", findings}});
  }
  const Json doc = {{"seed", hunt.seed},
                    {"evaluations", hunt.evaluations},
                    {"evaluations_limit", hunt.evaluations_limit},
                    {"budget_cut", hunt.budget_cut},
                    {"wall_time_s", hunt.wall_time_s},
                    {"box", box_json(hunt.box)},
                    {"new_findings", hunt.new_findings()},
                    {"methods", methods}};
  write_json_atomically(out_dir + "/hunt.json", doc);
  write_text_atomically(out_dir + "/hunt.md", hunt_markdown(hunt, doc));
}

}  // namespace arcverify::reports
