// `arcverify history publish --db FILE --out SITE [--runs-root DIR]`: the store as a static site
// (docs/design.md §7); a site it published before is updated, rewriting only what changed.
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "arcverify/history/history_store.hpp"
#include "arcverify/reports/site.hpp"
#include "commands.hpp"

namespace arcverify::cli {
namespace {

struct PublishArgs {
  reports::SiteOptions site;
  std::vector<std::string> compares;  // "A-B"
  OutFlags out_flags;                 // none: the row updates its own site instead
};

std::pair<long long, long long> parse_pair(const std::string& text) {
  const auto dash = text.find('-');
  const auto id = [&](const std::string& digits) {
    if (digits.empty() || digits.size() > 12 ||
        digits.find_first_not_of("0123456789") != std::string::npos)
      throw InvalidInput("--compare " + text + ": must be A-B, two run ids (history list)");
    return std::stoll(digits);
  };
  if (dash == std::string::npos)
    throw InvalidInput("--compare " + text + ": must be A-B, two run ids (history list)");
  return {id(text.substr(0, dash)), id(text.substr(dash + 1))};
}

int publish_main(PublishArgs& a) {
  for (const auto& c : a.compares) a.site.extra_compares.push_back(parse_pair(c));
  if (!a.site.runs_root.empty() && !std::filesystem::is_directory(a.site.runs_root))
    throw InvalidInput("--runs-root " + a.site.runs_root + ": not a directory");
  { const history::HistoryStore readable(a.site.db); }  // an unreadable store touches nothing
  claim_out("history publish", a.site.out_dir, a.out_flags);
  const auto o = reports::publish_site(a.site);
  fmt::print(
      "published {}: {} series, {} runs, {} regression steps; {} files written, {} "
      "unchanged\n",
      a.site.out_dir, o.series, o.runs, o.regressions, o.written, o.unchanged);
  for (const auto& r : o.latest_regressions) fmt::print("  the latest run starts: {}\n", r);
  return o.latest_regressions.empty() ? exit_code::ok : exit_code::new_flags;
}

}  // namespace

void add_history_publish_command(CLI::App* history, std::function<int()>& run) {
  auto a = std::make_shared<PublishArgs>();
  CLI::App* cmd = history->add_subcommand(
      "publish",
      "Write the store as a static site (index, series, run and compare pages, regressions.xml, "
      "index.json). Exit 0: no series' latest run starts a regression step, 1: one does");
  cmd->add_option("--db", a->site.db, "the history store")->required();
  cmd->add_option("--out", a->site.out_dir,
                  "the site's directory (a site published there before is updated)")
      ->required();
  add_out_flags(cmd, "history publish", a->out_flags);
  cmd->add_option("--runs-root", a->site.runs_root,
                  "where the runs' directories are (by path or base name): each run's "
                  "report.html is copied into the site and linked");
  cmd->add_option("--compare", a->compares, "A-B: also a compare page of this pair (repeatable)");
  cmd->callback([a, &run] { run = [a] { return publish_main(*a); }; });
}

}  // namespace arcverify::cli
