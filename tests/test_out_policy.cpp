// The one --out policy (docs/design.md §4.9), row by row of out_rules: every command that writes
// a directory or an archive refuses an existing --out with exit 2, touching nothing, says what
// it holds and the command to run instead; --force replaces what arcverify wrote (and refuses a
// foreign file); --resume completes where the row allows it; the two together are refused. A row
// without a case here fails the suite, so a command added to the table is tested.
#define BOOST_TEST_MODULE out_policy
#include <boost/test/unit_test.hpp>
#include <cstdlib>
#include <filesystem>
#include <map>

#include "out_policy.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using arcverify::test::run_arcverify;
using arcverify::test::TempDir;
using arcverify::test::write_file;

namespace {

const char* tiny_grid =
    "[grid]\nn = [4]\nkappa = [1.0, 100.0]\ntf = [1.0]\nc = [1.0]\n"
    "[run]\nmethods = [\"closed_form\", \"certified\"]\n";

// One finished, reported run, its bundle and a history store holding it: what the commands of the
// table read.
struct Fixture {
  TempDir dir;
  std::string grid, run, bundle, db;
  Fixture() {
    grid = write_file(dir.path, "tiny.toml", tiny_grid);
    run = dir.path + "/run";
    bundle = dir.path + "/run.tar.gz";
    db = dir.path + "/history.sqlite";
    BOOST_TEST_REQUIRE(run_arcverify("run -q --grid " + grid + " --out " + run).exit_code == 0);
    BOOST_TEST_REQUIRE(run_arcverify("bundle " + run + " --out " + bundle).exit_code == 0);
    BOOST_TEST_REQUIRE(run_arcverify("history add " + run + " --db " + db).exit_code == 0);
  }
};

// The arguments of each row's command, writing to OUT.
std::map<std::string, std::string> invocations(const Fixture& f) {
  return {
      {"run", "run -q --grid " + f.grid + " --out OUT"},
      {"sweep", "sweep -q --grid " + f.grid + " --out OUT"},
      {"merge", "merge " + f.run + " --out OUT"},
      {"report", "report " + f.run + " --out OUT"},
      {"paper", "paper --out OUT"},
      {"history report", "history report --db " + f.db + " --out OUT"},
      {"history publish", "history publish --db " + f.db + " --out OUT"},
      {"bundle", "bundle " + f.run + " --out OUT"},
      {"reproduce", "reproduce -q " + f.bundle + " --out OUT"},
      {"hunt", "hunt -q --grid " + f.grid + " --methods closed_form --evaluations 12 --out OUT"},
  };
}

std::string with_out(std::string args, const std::string& out) {
  args.replace(args.find("OUT"), 3, out);
  return args;
}

// Every file below `path` with its size and modification time: "nothing touched" is this, equal.
std::map<std::string, std::pair<std::uintmax_t, fs::file_time_type>> listing(
    const std::string& path) {
  std::map<std::string, std::pair<std::uintmax_t, fs::file_time_type>> files;
  if (fs::is_regular_file(path)) {
    files[path] = {fs::file_size(path), fs::last_write_time(path)};
    return files;
  }
  for (const auto& e : fs::recursive_directory_iterator(path)) {
    if (e.is_regular_file()) files[e.path().string()] = {e.file_size(), e.last_write_time()};
  }
  return files;
}

bool wrote(int exit_code) {
  return exit_code == 0 || exit_code == 1;  // a verdict; 2 is a refusal
}

}  // namespace

BOOST_AUTO_TEST_CASE(every_row_refuses_replaces_and_resumes_as_its_table_says) {
  const Fixture f;
  const auto commands = invocations(f);
  int row = 0;
  for (const auto& rule : arcverify::cli::out_rules) {
    const std::string name(rule.command);
    BOOST_TEST_CONTEXT("arcverify " << name) {
      const auto it = commands.find(name);
      BOOST_TEST_REQUIRE((it != commands.end()), "the table's row has no case in this test");
      const std::string out =
          f.dir.path + "/out-" + std::to_string(++row) + (rule.is_archive ? ".tar.gz" : "");
      const std::string args = with_out(it->second, out);
      const auto first = run_arcverify(args);
      BOOST_TEST_REQUIRE(wrote(first.exit_code), first.err);

      const auto before = listing(out);
      const auto again = run_arcverify(args);
      if (rule.updates != arcverify::cli::OutHolding::absent) {
        // Its own output is updated in place: the same store again changes no file; what is not
        // its own (a trend report) is refused, untouched.
        BOOST_TEST(wrote(again.exit_code), again.err);
        BOOST_TEST((listing(out) == before), "an update from the same store rewrote a file");
        const std::string trend = f.dir.path + "/trend-" + std::to_string(row);
        BOOST_TEST_REQUIRE(
            wrote(run_arcverify("history report --db " + f.db + " --out " + trend).exit_code));
        const auto trend_before = listing(trend);
        const auto refused = run_arcverify(with_out(it->second, trend));
        BOOST_TEST(refused.exit_code == 2, refused.err);
        BOOST_TEST(refused.err.find("holds a trend report") != std::string::npos, refused.err);
        BOOST_TEST((listing(trend) == trend_before), "a refused command touched --out");
        continue;
      }
      BOOST_TEST(again.exit_code == 2, again.err);
      BOOST_TEST((listing(out) == before), "a refused command touched --out");
      BOOST_TEST(again.err.find("--out " + out) != std::string::npos, again.err);
      BOOST_TEST(again.err.find(rule.force ? "--force" : "choose a new --out") != std::string::npos,
                 again.err);
      BOOST_TEST(again.err.find('\n') == again.err.size() - 1, "one line: " << again.err);

      if (rule.force) {
        const auto forced = run_arcverify(args + " --force");
        BOOST_TEST(wrote(forced.exit_code), forced.err);
        BOOST_TEST((listing(out) != before), "--force did not write");
      }
      if (!rule.resumes.empty()) {
        const auto resumed = run_arcverify(args + " --resume");
        BOOST_TEST(wrote(resumed.exit_code), resumed.err);
        BOOST_TEST(run_arcverify(args + " --resume --force").exit_code == 2);
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(force_replaces_only_what_arcverify_wrote) {
  const Fixture f;
  const auto commands = invocations(f);
  for (const auto& rule : arcverify::cli::out_rules) {
    if (rule.is_archive) continue;
    BOOST_TEST_CONTEXT("arcverify " << rule.command) {
      TempDir out;
      write_file(out.path, "notes.txt", "mine\n");
      const std::string args = with_out(commands.at(std::string(rule.command)), out.path);
      for (const char* flags : {"", rule.force ? " --force" : ""}) {
        const auto r = run_arcverify(args + flags);
        BOOST_TEST(r.exit_code == 2, flags << ": " << r.err);
        BOOST_TEST(r.err.find("did not write") != std::string::npos, r.err);
      }
      BOOST_TEST(fs::directory_iterator(out.path)->path().filename() == "notes.txt");
      BOOST_TEST(std::distance(fs::directory_iterator(out.path), fs::directory_iterator{}) == 1);
    }
  }
}

BOOST_AUTO_TEST_CASE(the_advice_runs_as_printed) {
  // A finished run refused: the suggested command (the invocation with --force) replaces it.
  const Fixture f;
  const auto refused = run_arcverify("run -q --grid " + f.grid + " --out " + f.run);
  BOOST_TEST_REQUIRE(refused.exit_code == 2);
  const std::string marker = "to replace it: ";
  const auto at = refused.err.find(marker);
  BOOST_TEST_REQUIRE(at != std::string::npos, refused.err);
  const std::string command =
      refused.err.substr(at + marker.size(), refused.err.find(';', at) - at - marker.size());
  BOOST_TEST(command.find("--force") != std::string::npos, command);
  BOOST_TEST(std::system((command + " >/dev/null 2>&1").c_str()) == 0, command);
}
