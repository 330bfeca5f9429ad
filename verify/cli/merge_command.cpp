#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "arcverify/sweep/merge.hpp"
#include "commands.hpp"

namespace arcverify::cli {

void add_merge_command(CLI::App& app, std::function<int()>& run) {
  auto dirs = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  auto out_flags = std::make_shared<OutFlags>();
  CLI::App* cmd = app.add_subcommand(
      "merge", "Combine the shards of one grid into one run; refuses mismatches and gaps");
  cmd->add_option("dirs", *dirs, "shard output directories")->required();
  cmd->add_option("--out", *out, "output directory")->required();
  add_out_flags(cmd, "merge", *out_flags);
  cmd->callback([dirs, out, out_flags, &run] {
    run = [dirs, out, out_flags] {
      claim_out("merge", *out, *out_flags);
      const auto s = merge_sweeps(*dirs, *out);
      std::cerr << fmt::format("merge: {} shards, {} results -> {}\n", s.shards, s.lines, *out);
      return exit_code::ok;
    };
  });
}

}  // namespace arcverify::cli
