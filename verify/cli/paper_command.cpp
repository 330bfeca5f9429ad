#include <iostream>
#include <memory>

#include "arcverify/bundle/bundle.hpp"
#include "commands.hpp"

namespace arcverify::cli {

void add_paper_command(CLI::App& app, std::function<int()>& run) {
  auto out = std::make_shared<std::string>("arcverify-paper");
  auto bundle = std::make_shared<std::string>();
  auto out_flags = std::make_shared<OutFlags>();
  CLI::App* cmd = app.add_subcommand(
      "paper",
      "Reproduce the paper's example and Fig. 2, show each erratum, print a verdict. "
      "Exit 0: reproduced, 1: not");
  cmd->add_option("--out", *out,
                  "output directory for paper.md and paper.html (default: arcverify-paper)");
  cmd->add_option("--bundle", *bundle,
                  "also pack the reproduction as FILE.tar.gz (environment.json, README.md, "
                  "SHA256SUMS; must not exist), as `arcverify bundle` packs a run");
  add_out_flags(cmd, "paper", *out_flags);
  cmd->callback([out, bundle, out_flags, &run] {
    run = [out, bundle, out_flags] {
      if (!bundle->empty()) bundle::check_bundle_out(*bundle);  // refused before any work
      claim_out("paper", *out, *out_flags);
      const auto p = reports::write_paper(*out);
      if (!p.plots_written) std::cerr << "arcverify: " << p.plot_problem << "; Fig. 2 not drawn\n";
      std::cout << p.verdict << "\n" << p.best_possible << "\n";
      for (const auto& f : p.files) std::cout << "  " << f << "\n";
      if (!bundle->empty()) {
        std::cout << "  " << bundle::bundle_paper(p.files, p.verdict, *bundle).archive << "\n";
      }
      return p.reproduced ? exit_code::ok : exit_code::new_flags;
    };
  });
}

}  // namespace arcverify::cli
