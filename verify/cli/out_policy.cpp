#include "out_policy.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>
#include <set>
#include <stdexcept>
#include <system_error>

#include "arcverify/results/manifest.hpp"
#include "arcverify/results/run_outputs.hpp"
#include "arcverify/results/shell_command.hpp"
#include "arcverify/solver/problem.hpp"

namespace arcverify::cli {
namespace {

namespace fs = std::filesystem;

// Every name a command of the table writes into its --out; --force removes a directory of these
// and nothing else. A run's outputs come from their table (run_outputs.hpp); beside them the
// sweep's lock, the night's mutation report, and what paper, the trend and a reproduction write
// (a reproduction: the bundle's files under `recorded`, its own documents, its sort's scratch).
const std::set<std::string>& generated_names() {
  static const std::set<std::string> names = [] {
    std::set<std::string> n{
        ".arcverify.lock", "mutation.json",    "paper.md",        "paper.html",
        "trend.md",        "trend.html",       "reproduce.md",    "reproduce.html",
        "reproduce.json",  "environment.json", ".reproduce-sort", "recorded",
        "hunt.json",       "hunt.md",          "hunt.html",       "evaluations.jsonl"};
    for (const auto& spec : run_output_table()) n.emplace(spec.name);
    return n;
  }();
  return names;
}

bool has(const fs::path& dir, const char* name) {
  std::error_code ec;
  return fs::exists(dir / name, ec);
}

OutHolding run_holding(const fs::path& dir) {
  if (!has(dir, "manifest.json")) return OutHolding::unfinished_run;
  try {
    return read_manifest((dir / "manifest.json").string()).complete ? OutHolding::finished_run
                                                                    : OutHolding::unfinished_run;
  } catch (const std::exception&) {
    return OutHolding::unfinished_run;  // a manifest torn or foreign: not finished, at least
  }
}

// The invocation with `flag` added; without one (a test program), the flag alone.
std::string command_with(std::string_view flag) {
  if (invocation().empty()) return "add " + std::string(flag);
  std::string text;
  for (const auto& word : invocation()) text += (text.empty() ? "" : " ") + shell_word(word);
  return text + " " + std::string(flag);
}

// Whether --resume of `rule`'s command can complete what --out holds.
bool completable(const OutRule& rule, OutHolding holding) {
  return rule.resumes.has(holding);
}

// The sentence after "--out DIR holds X": what to run instead.
std::string advice(const OutRule& rule, OutHolding holding, const std::string& out) {
  // A hunt without its hunt.json was stopped before its end, as an unfinished run is.
  const bool unfinished_hunt = holding == OutHolding::hunt && !has(out, "hunt.json");
  if ((holding == OutHolding::unfinished_run || unfinished_hunt) && completable(rule, holding)) {
    return "to complete it: " + command_with("--resume");
  }
  if (holding == OutHolding::other) {
    return "arcverify never replaces those: choose a new or empty --out";
  }
  std::string text = rule.force ? "to replace it: " + command_with("--force") : "";
  if (holding == OutHolding::finished_run && rule.command != "reproduce") {
    text += "; to report it again: " + this_program_word() + " report " + shell_word(out);
  }
  return text.empty() ? "choose a new --out" : text + "; or choose a new --out";
}

// What --force removes: `out`, when everything in it is a name arcverify writes; refused before
// anything is removed when anything else is there, or when a sweep holds the directory's lock.
void replace_generated(const std::string& out) {
  for (const auto& entry : fs::directory_iterator(out)) {
    const std::string name = entry.path().filename().string();
    if (!generated_names().count(name)) {
      throw InvalidInput("--force: --out " + out + " holds " + name +
                         ", which arcverify did not write; nothing was removed");
    }
  }
  const std::string lock = out + "/.arcverify.lock";
  const int fd = ::open(lock.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd >= 0) {
    const bool held = ::flock(fd, LOCK_EX | LOCK_NB) != 0;
    ::close(fd);
    if (held) throw InvalidInput("--force: a sweep is writing into " + out + " now");
  }
  // The directory goes too: a command that wants a new directory (reproduce) then finds none.
  fs::remove_all(out);
}

std::vector<std::string>& invocation_words() {
  static std::vector<std::string> words;
  return words;
}

}  // namespace

const OutRule& out_rule(std::string_view command) {
  for (const auto& rule : out_rules) {
    if (rule.command == command) return rule;
  }
  throw std::logic_error("no --out rule for " + std::string(command));
}

void add_out_flags(CLI::App* cmd, std::string_view command, OutFlags& flags) {
  const OutRule& rule = out_rule(command);
  if (!rule.resumes.empty()) {
    cmd->add_flag("--resume", flags.resume,
                  "complete what --out holds (a run stopped or killed): what is there is kept, "
                  "the rest is run");
  }
  if (rule.force) {
    cmd->add_flag("--force", flags.force,
                  rule.is_archive ? "replace an existing --out archive"
                                  : "replace what arcverify wrote in --out (refused when anything "
                                    "else is there)");
  }
}

OutHolding out_holding(const std::string& out) {
  std::error_code ec;
  const fs::path dir(out);
  if (!fs::exists(dir, ec)) return OutHolding::absent;
  if (!fs::is_directory(dir, ec)) return OutHolding::archive;
  if (fs::is_empty(dir, ec)) return OutHolding::absent;
  if (has(dir, "index.json") && has(dir, "regressions.xml")) return OutHolding::site;
  if (has(dir, "reproduce.json")) return OutHolding::reproduction;
  if (has(dir, "manifest.json") || has(dir, "results.jsonl")) return run_holding(dir);
  if (has(dir, "report.html") || has(dir, "summary.json")) return OutHolding::report;
  if (has(dir, "paper.html")) return OutHolding::paper;
  if (has(dir, "trend.html")) return OutHolding::trend;
  if (has(dir, "evaluations.jsonl")) return OutHolding::hunt;
  return OutHolding::other;
}

std::string_view holding_name(OutHolding holding) {
  switch (holding) {
    case OutHolding::absent:
      return "nothing";
    case OutHolding::finished_run:
      return "a finished run";
    case OutHolding::unfinished_run:
      return "an unfinished run";
    case OutHolding::reproduction:
      return "a reproduction";
    case OutHolding::report:
      return "a report";
    case OutHolding::paper:
      return "a paper reproduction";
    case OutHolding::trend:
      return "a trend report";
    case OutHolding::site:
      return "a published site";
    case OutHolding::archive:
      return "a file";
    case OutHolding::hunt:
      return "a hunt";
    case OutHolding::other:
      return "files arcverify did not write";
  }
  return "?";
}

void claim_out(std::string_view command, const std::string& out, const OutFlags& flags) {
  const OutRule& rule = out_rule(command);
  if (flags.resume && flags.force) throw InvalidInput("--resume and --force exclude each other");
  const OutHolding holding = out_holding(out);
  if (holding == OutHolding::absent) return;
  const std::string holds = "--out " + out + " holds " + std::string(holding_name(holding));
  if (rule.is_archive) {
    if (holding != OutHolding::archive) throw InvalidInput(holds + ", not an archive");
    if (!flags.force) throw InvalidInput("--out " + out + " exists; " + advice(rule, holding, out));
    fs::remove(out);
    return;
  }
  if (holding == OutHolding::archive) {
    throw InvalidInput("--out " + out + ": exists and is not a directory");
  }
  if (rule.updates != OutHolding::absent && holding == rule.updates) return;
  if (flags.resume && completable(rule, holding)) return;
  if (flags.force && rule.force && holding != OutHolding::other) return replace_generated(out);
  throw InvalidInput(holds + (flags.resume ? ", nothing --resume can complete" : "") + "; " +
                     advice(rule, holding, out));
}

void set_invocation(int argc, char** argv) {
  auto& words = invocation_words();
  words.assign(argv, argv + argc);
}

const std::vector<std::string>& invocation() {
  return invocation_words();
}

}  // namespace arcverify::cli
