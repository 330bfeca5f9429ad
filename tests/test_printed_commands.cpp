// The commands the suite prints run as printed (docs/design.md §4.6): every flag's `reproduce`
// (summary.json, results.csv), pasted into a shell from / with a PATH that lacks arcverify,
// re-runs the case and exits 1 naming the flag's method and kind, also when the binary sits in a
// directory whose path has spaces and the candidate was declared with a relative path. With the
// binary first on PATH the command starts with a bare `arcverify`.
#define BOOST_TEST_MODULE printed_commands
#include <boost/test/unit_test.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "arcverify/results/shell_command.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using arcverify::shell_word;
using arcverify::test::run_program;
using arcverify::test::slurp;
using arcverify::test::TempDir;
using arcverify::test::write_file;

namespace {

// The printed formula fails on every case (its errata), so each case earns flags.
const char* grid_text =
    "[grid]\nn = [4]\nkappa = [2.0]\ntf = [1.0]\nc = [3.0]\n"
    "[run]\nmethods = [\"closed_form\", \"certified\"]\n";

// `arcverify` copied under a directory whose path has spaces (a checkout there).
std::string binary_under_spaces(const TempDir& dir) {
  const fs::path bin = fs::path(dir.path) / "a checkout with spaces" / "build";
  fs::create_directories(bin);
  fs::copy_file(ARCVERIFY_EXE, bin / "arcverify");
  fs::permissions(bin / "arcverify", fs::perms::owner_all);
  return (bin / "arcverify").string();
}

// A run with a candidate named by a path relative to the source tree, run from there.
std::string run_from_source(const std::string& exe, const TempDir& dir, const std::string& env) {
  const std::string grid = write_file(dir.path, "grid.toml", grid_text);
  const std::string out = dir.path + "/run";
  const std::string command =
      "cd " + shell_word(ARCVERIFY_SOURCE_DIR) + " && " + env + shell_word(exe) +
      " run -q --grid " + shell_word(grid) + " --out " + shell_word(out) +
      " --candidate 'printed=python3 examples/candidates/printed_formula.py' >/dev/null 2>&1";
  BOOST_TEST_REQUIRE(WEXITSTATUS(std::system(command.c_str())) == 1, command);
  return out;
}

struct Pasted {
  int exit_code;
  std::string output;
};

Pasted paste_from_root(const std::string& command, const TempDir& dir) {
  const std::string script = write_file(dir.path, "pasted.sh", command + "\n");
  const auto r = run_program("/usr/bin/env", "-i PATH=/usr/bin:/bin HOME=/ bash -c " +
                                                 shell_word("cd / && bash " + script));
  return {r.exit_code, r.out + r.err};
}

}  // namespace

BOOST_AUTO_TEST_CASE(every_flags_command_runs_from_root_without_arcverify_on_path) {
  const TempDir dir;
  const std::string exe = binary_under_spaces(dir);
  const std::string out = run_from_source(exe, dir, "");
  const auto summary = nlohmann::json::parse(slurp(out + "/summary.json"));
  int pasted = 0;
  for (const auto& flag : summary.at("flags")) {
    const std::string command = flag.value("reproduce", "");
    if (command.empty()) continue;  // a kind no single case raises
    BOOST_TEST_CONTEXT(command) {
      BOOST_TEST(command.rfind(shell_word(exe) + " solve ", 0) == 0);
      const Pasted p = paste_from_root(command, dir);
      BOOST_TEST(p.exit_code == 1, p.output);
      const std::string named =
          "FLAG " + flag.at("method").get<std::string>() + " " + flag.at("kind").get<std::string>();
      BOOST_TEST(p.output.find(named) != std::string::npos, named << " in " << p.output);
      ++pasted;
    }
  }
  BOOST_TEST(pasted > 0, "no flag with a command in " << out);
  // results.csv's last column is the same command for a row with flags.
  const std::string csv = slurp(out + "/results.csv");
  BOOST_TEST(csv.find(shell_word(exe) + " solve ") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(the_binary_on_path_is_named_bare) {
  const TempDir dir;
  const std::string exe = binary_under_spaces(dir);
  const std::string bin = fs::path(exe).parent_path().string();
  BOOST_TEST(arcverify::program_word(exe, bin + ":/usr/bin") == "arcverify");
  // Another arcverify first on PATH: the command must not run that one.
  BOOST_TEST(arcverify::program_word(exe, std::string(fs::path(ARCVERIFY_EXE).parent_path()) + ":" +
                                              bin) == shell_word(exe));
  BOOST_TEST(arcverify::program_word(exe, "/usr/bin:/bin") == shell_word(exe));
  BOOST_TEST(arcverify::program_word("", "/usr/bin") == "arcverify");
  const std::string out = run_from_source(exe, dir, "PATH=" + shell_word(bin) + ":$PATH ");
  const auto summary = nlohmann::json::parse(slurp(out + "/summary.json"));
  BOOST_TEST_REQUIRE(!summary.at("flags").empty());
  BOOST_TEST(summary.at("flags")[0].value("reproduce", "").rfind("arcverify solve ", 0) == 0);
}
