#pragma once
// The one `--out` policy of every command that writes a directory or an archive (docs/design.md
// §4.9): an existing, non-empty target is refused (exit 2, nothing touched) with a message that
// says what it holds and the one command that most likely does what was wanted; `--resume`
// completes it where the command can, `--force` replaces it where the command can. One table,
// `out_rules`, says which command allows which; reference.md's table is printed from it.
#include <CLI/CLI.hpp>
#include <array>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

namespace arcverify::cli {

// What an existing --out holds, as far as arcverify can tell from the names it writes.
enum class OutHolding {
  absent,          // no such path, or an empty directory
  finished_run,    // manifest.json of a sweep that completed
  unfinished_run,  // manifest.json of a sweep that did not complete, or results without one
  reproduction,    // reproduce.json: what `arcverify reproduce` wrote
  report,          // report.html or summary.json without a run beside it
  paper,           // paper.html: what `arcverify paper` wrote
  trend,           // trend.html: what `arcverify history report` wrote
  hunt,            // evaluations.jsonl: what `arcverify hunt` wrote (hunt.json once finished)
  site,            // index.json and regressions.xml: what `arcverify history publish` wrote
  archive,         // an existing file where an archive goes (bundle --out)
  other,           // anything else: files arcverify did not write
};

// A set of holdings: a column of the table.
class OutHoldings {
 public:
  constexpr OutHoldings() = default;
  constexpr OutHoldings(std::initializer_list<OutHolding> holdings) {
    for (const OutHolding h : holdings) bits_ |= 1U << static_cast<unsigned>(h);
  }
  constexpr bool has(OutHolding h) const { return ((bits_ >> static_cast<unsigned>(h)) & 1U) != 0; }
  constexpr bool empty() const { return bits_ == 0; }

 private:
  unsigned bits_ = 0;
};

// What --resume completes: a run (stopped, killed or finished) for run and sweep, a run or a
// reproduction for reproduce, a hunt for hunt.
inline constexpr OutHoldings resumes_run{OutHolding::finished_run, OutHolding::unfinished_run};

// One row a command: what its --out is and which of --resume and --force it takes.
struct OutRule {
  std::string_view command;  // as typed after `arcverify`: "run", "history report"
  bool is_archive;           // --out names a file (FILE.tar.gz), not a directory
  OutHoldings resumes;       // what --resume completes; none: the command has no --resume
  bool force;                // --force replaces what arcverify wrote there
  std::string_view what;     // what the command writes there, for the docs
  // An --out holding this is the command's own and is updated in place (history publish: its
  // site, rewriting only what changed); absent: none is.
  OutHolding updates = OutHolding::absent;
};

inline constexpr std::array out_rules{
    OutRule{"run", false, resumes_run, true, "a run: results.jsonl, manifest.json and its report"},
    OutRule{"sweep", false, resumes_run, true, "a run's results.jsonl and manifest.json"},
    OutRule{"merge", false, {}, true, "the merged run"},
    OutRule{"report",
            false,
            {},
            true,
            "the report (without --out: beside the run's results, replacing its earlier report)"},
    OutRule{"paper", false, {}, true, "paper.md, paper.html"},
    OutRule{"history report", false, {}, true, "trend.md, trend.html"},
    OutRule{"history publish",
            false,
            {},
            false,
            "a static site (index.html, series/, runs/, compare/, regressions.xml, index.json); "
            "a site it published is updated in place, rewriting only the files that changed",
            OutHolding::site},
    OutRule{"bundle", true, {}, true, "the archive FILE.tar.gz"},
    OutRule{"reproduce",
            false,
            {OutHolding::finished_run, OutHolding::unfinished_run, OutHolding::reproduction},
            true,
            "the re-run and reproduce.md, .html, .json"},
    OutRule{"hunt", false, {OutHolding::hunt}, true, "hunt.json, hunt.md and evaluations.jsonl"},
};

// The row of `command`; throws std::logic_error for a command not in the table.
const OutRule& out_rule(std::string_view command);

// --resume and --force as the command's row allows (each bound to `resume` / `force`).
struct OutFlags {
  bool resume = false;
  bool force = false;
};
void add_out_flags(CLI::App* cmd, std::string_view command, OutFlags& flags);

OutHolding out_holding(const std::string& out);
std::string_view holding_name(OutHolding holding);

// Applies the policy before any work. Returns normally when `out` may be written: absent or
// empty, or what the row updates in place, or `--resume` of what it holds, or `--force` (in which
// case what arcverify wrote there has been removed, and nothing else was there). Throws
// InvalidInput otherwise, saying what `out` holds and the command to run instead (the invocation
// with --resume or --force).
void claim_out(std::string_view command, const std::string& out, const OutFlags& flags);

// The words this process was started with (argv), as run_cli saw them; the policy prints them
// back, with one flag added, as the command to run instead.
void set_invocation(int argc, char** argv);
const std::vector<std::string>& invocation();

}  // namespace arcverify::cli
