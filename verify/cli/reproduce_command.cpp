#include <iostream>
#include <memory>

#include "arcverify/bundle/reproduce.hpp"
#include "arcverify/reports/reproduce_report.hpp"
#include "commands.hpp"

namespace arcverify::cli {
namespace {

struct ReproduceArgs {
  std::string archive, out, shard;
  int jobs = 1;
  OutFlags out_flags;
  bool quiet = false;
};

// Prints the verdict, then each result that differs beyond tolerance (as listed), then the files.
int reproduce_main(const ReproduceArgs& a) {
  bundle::ReproduceOptions o;
  o.archive = a.archive;
  o.out_dir = a.out;
  check_jobs(a.jobs);
  claim_out("reproduce", a.out, a.out_flags);
  o.jobs = a.jobs;
  o.shard_given = !a.shard.empty();
  if (o.shard_given) o.shard = parse_shard(a.shard);
  o.resume = a.out_flags.resume;
  o.progress = !a.quiet;
  o.command = "arcverify reproduce " + a.archive + " --out " + a.out +
              (a.shard.empty() ? "" : " --shard " + a.shard) +
              (a.out_flags.resume ? " --resume" : "");
  const bundle::Reproduction r = bundle::reproduce_bundle(o);
  const auto files = reports::write_reproduce_report(r);
  std::cout << reports::reproduce_verdict(r) << "\n";
  for (const auto& d : r.differences) {
    if (d.agreement != bundle::Agreement::differ) continue;
    std::string fields;
    for (const auto& f : d.fields) {
      if (f.beyond) fields += " " + f.field + ": " + f.recorded + " -> " + f.now + ";";
    }
    std::cout << "  differs: case " << d.case_id << " method " << d.method << ":" << fields << "\n";
  }
  for (const auto& u : r.unavailable) std::cout << "  cannot run here: " << u << "\n";
  for (const auto& e : r.environment_differences) {
    std::cout << "  environment: " << e.key << ": " << e.recorded << " | here: " << e.here << "\n";
  }
  for (const auto& f : files) std::cout << "  " << f << "\n";
  return r.reproduced() ? exit_code::ok : exit_code::new_flags;
}

}  // namespace

void add_reproduce_command(CLI::App& app, std::function<int()>& run) {
  auto a = std::make_shared<ReproduceArgs>();
  CLI::App* cmd = app.add_subcommand(
      "reproduce",
      "Check a bundle's SHA256SUMS, re-run every recorded case and method here, compare result "
      "by result. Exit 0: nothing differs beyond tolerance, 1: something does, 2: bad bundle");
  cmd->add_option("BUNDLE", a->archive, "the archive `arcverify bundle` wrote")->required();
  cmd->add_option("--out", a->out,
                  "a new directory for the re-run and reproduce.md/.html/.json (with --resume: "
                  "the one a stopped reproduce left)")
      ->required();
  add_jobs_option(cmd, a->jobs);
  cmd->add_option("--shard", a->shard, "K/N: reproduce this part of the recorded cases");
  add_out_flags(cmd, "reproduce", a->out_flags);
  cmd->add_flag("--quiet,-q", a->quiet, "no progress on stderr");
  cmd->callback([a, &run] { run = [a] { return reproduce_main(*a); }; });
}

}  // namespace arcverify::cli
