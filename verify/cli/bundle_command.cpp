#include <iostream>
#include <memory>

#include "arcverify/bundle/bundle.hpp"
#include "arcverify/results/run_outputs.hpp"
#include "commands.hpp"

namespace arcverify::cli {
namespace {

struct BundleArgs {
  std::string run_dir, out;
  OutFlags out_flags;
};

}  // namespace

void add_bundle_command(CLI::App& app, std::function<int()>& run) {
  auto a = std::make_shared<BundleArgs>();
  CLI::App* cmd = app.add_subcommand(
      "bundle",
      "Pack a finished, reported run as one checked archive (the files marked bundled below, "
      "environment.json, README.md, SHA256SUMS) for `arcverify reproduce`. Exit 0: written, 2: "
      "refused");
  cmd->footer(run_outputs_text());
  cmd->add_option("RUN_DIR", a->run_dir, "the run's directory (its --out)")->required();
  cmd->add_option("--out", a->out, "the archive to write, FILE.tar.gz")->required();
  add_out_flags(cmd, "bundle", a->out_flags);
  cmd->callback([a, &run] {
    run = [a] {
      claim_out("bundle", a->out, a->out_flags);
      const bundle::BundleOutcome b = bundle::bundle_run(a->run_dir, a->out);
      std::cout << "bundle: " << b.archive << " (" << b.files.size() << " files under " << b.top
                << "/)\n";
      return exit_code::ok;
    };
  });
}

}  // namespace arcverify::cli
