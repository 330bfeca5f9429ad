// Bad input everywhere (docs/reference.md, Bad input): the command line, grid files, results,
// manifests and registries. Each entry of the table is one input tried; each must exit 2 before
// anything runs, with one line on stderr that names the value and what is allowed, nothing on
// stdout, and nothing written. docs/reference.md's table of bad inputs is this table.
#define BOOST_TEST_MODULE bad_input
#include <fmt/format.h>

#include <boost/test/unit_test.hpp>
#include <filesystem>
#include <fstream>
#include <set>

#include "test_support.hpp"

using arcverify::test::run_arcverify;
using arcverify::test::slurp;
using arcverify::test::TempDir;
namespace fs = std::filesystem;

namespace {

std::string write_file(const std::string& path, const std::string& text) {
  fs::create_directories(fs::path(path).parent_path());
  std::ofstream(path) << text;
  return path;
}

const char* const one_case = "[grid]\nn = [3]\ntf = [1.0]\nphi = [1.0]\nc = [1.0]\n";

std::string with_axis(const std::string& axis) {
  return "[grid]\n" + axis + "\n";
}

// Every file under `dir` with its size: "nothing written" is this, unchanged.
std::set<std::string> listing(const std::string& dir) {
  std::set<std::string> out;
  if (!fs::exists(dir)) return out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    out.insert(e.path().string() +
               (e.is_regular_file() ? ":" + std::to_string(e.file_size()) : ""));
  }
  return out;
}

struct Bad {
  const char* name;
  std::string args;      // after `arcverify`; {dir} is the test's directory
  const char* says;      // stderr must contain this
  std::string env = "";  // NAME=VALUE words it runs with (a job engine's variables)
};

// Every row runs without a job engine's variables but those it sets, so that the table means
// the same inside a Slurm array task.
const char* const no_engine =
    "-u SLURM_ARRAY_TASK_ID -u SLURM_ARRAY_TASK_COUNT -u JOB_COMPLETION_INDEX -u HTCONDOR_PROCESS ";

// `{dir}` in args is the test's directory; the search resumes after each replacement (the
// directory's random name may itself contain anything).
std::string in_dir(std::string args, const std::string& dir) {
  const std::string mark = "{dir}";
  for (std::size_t at = 0; (at = args.find(mark, at)) != std::string::npos; at += dir.size()) {
    args.replace(at, mark.size(), dir);
  }
  return args;
}

// A complete sweep of one case (closed_form, certified) in t/name.
std::string good_sweep(const TempDir& t, const std::string& name) {
  const std::string dir = t.path + "/" + name;
  const auto grid = write_file(t.path + "/one.toml", one_case);
  const auto r = run_arcverify("sweep -q --grid " + grid + " --out " + dir +
                               " --methods closed_form,certified");
  BOOST_TEST_REQUIRE(r.exit_code == 0, r.err);
  return dir;
}

// The same, with its manifest replaced by `manifest`.
std::string sweep_with_manifest(const TempDir& t, const std::string& name,
                                const std::string& manifest) {
  const std::string dir = good_sweep(t, name);
  write_file(dir + "/manifest.json", manifest);
  return dir;
}

void check_refused(const Bad& bad, const std::string& dir) {
  const auto before = listing(dir);
  const auto r = arcverify::test::run_program(
      "/usr/bin/env", no_engine + bad.env + " '" + ARCVERIFY_EXE + "' " + in_dir(bad.args, dir));
  BOOST_TEST_CONTEXT(bad.name << ": " << bad.env << " arcverify " << in_dir(bad.args, dir) << "\n"
                              << r.err) {
    BOOST_TEST(r.exit_code == 2);
    BOOST_TEST(r.err.find(bad.says) != std::string::npos);
    BOOST_TEST(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    BOOST_TEST(r.out.empty());
    BOOST_TEST((listing(dir) == before), "something was written");
  }
}

}  // namespace

BOOST_AUTO_TEST_CASE(command_line_values_are_refused_naming_them) {
  TempDir t;
  write_file(t.path + "/a_file", "not a directory");
  const std::string g = write_file(t.path + "/one.toml", one_case);
  const std::string sweep = "sweep -q --grid " + g + " --out {dir}/out ";
  const Bad cases[] = {
      {"checks format", "checks --format xml", "--format: xml not in {markdown,json}"},
      {"degree", "solve --n 2 --tf 1 --phi 1 --c 1", "n must be an integer"},
      {"degree fraction", "solve --n 3.5 --tf 1 --phi 1 --c 1", "n must be an integer"},
      {"negative tf", "solve --n 3 --tf -1 --phi 1 --c 1", "tf"},
      {"nan phi", "solve --n 3 --tf 1 --phi nan --c 1", "phi"},
      {"unknown method", "solve --n 3 --tf 1 --phi 1 --c 1 --method nope", "unknown method 'nope'"},
      {"a degree the general family cannot take",
       "solve --n 25 --tf 1 --phi 1 --c 1 --method general_poly",
       "general_poly: degree 25 (the case's n): the general family takes 3..24"},
      {"tolerance without check",
       "solve --n 3 --tf 1 --phi 1 --c 1 --method closed_form --tolerance closed_form.s_max_rel=1",
       "--tolerance 'closed_form.s_max_rel=1': needs --check"},
      {"registry without check",
       "solve --n 3 --tf 1 --phi 1 --c 1 --method closed_form --registry {dir}/none.toml",
       "needs --check"},
      {"jobs 0", sweep + "--jobs 0", "--jobs must be in [1, 256], got 0"},
      {"jobs past the bound", sweep + "--jobs 100000", "--jobs must be in [1, 256], got 100000"},
      {"shard 0/3", sweep + "--shard 0/3", "--shard must be K/N"},
      {"shard 3/2", sweep + "--shard 3/2", "--shard must be K/N"},
      {"shard too many", sweep + "--shard 1/2000000", "N <= 1000000"},
      {"option form", sweep + "-o ipopt", "option must be method.key=value"},
      {"option method", sweep + "-o nope.tol=1", "unknown method 'nope'"},
      {"option key", sweep + "-o ipopt.toll=1", "has no option 'toll'"},
      {"option type", sweep + "-o ipopt.max_iter=abc", "must be an integer"},
      {"nlopt algorithm", sweep + "-o nlopt_slsqp.algorithm=FOO",
       "algorithm must be one of LD_SLSQP, got 'FOO'"},
      {"algorithm for another form", sweep + "-o nlopt_slsqp.algorithm=LD_MMA", "got 'LD_MMA'"},
      {"algorithm without its options", sweep + "-o nlopt_slsqp.algorithm=LN_COBYLA",
       "got 'LN_COBYLA'"},
      {"ipopt tol", sweep + "-o ipopt.tol=-1", "tol must be in"},
      {"ipopt mu_strategy", sweep + "-o ipopt.mu_strategy=fast",
       "mu_strategy must be one of monotone, adaptive, got 'fast'"},
      {"ipopt max_iter past int", sweep + "-o ipopt.max_iter=99999999999", "max_iter must be in"},
      {"exchange nodes", sweep + "-o nlopt_cobyla.nodes=1", "nodes must be in [2, 100000]"},
      {"certified samples", sweep + "-o certified.samples=0", "certified.samples must be in"},
      {"certified rounds past int", sweep + "-o certified.max_rounds=4294967297",
       "certified.max_rounds must be in"},
      {"out is a file", "sweep -q --grid " + g + " --out " + t.path + "/a_file",
       "exists and is not a directory"},
      {"out under a file", "sweep -q --grid " + g + " --out " + t.path + "/a_file/x",
       "cannot be made"},
      {"no grid file", "sweep -q --grid {dir}/missing.toml --out {dir}/out", "missing.toml"},
      {"report out is a file", "report " + good_sweep(t, "r") + " --out " + t.path + "/a_file",
       "exists and is not a directory"},
  };
  for (const auto& bad : cases) check_refused(bad, t.path);
}

BOOST_AUTO_TEST_CASE(hunt_values_are_refused_naming_them) {
  TempDir t;
  const std::string g = write_file(t.path + "/one.toml", one_case);
  const std::string hunt = "hunt -q --grid " + g + " --out {dir}/hunt ";
  const Bad cases[] = {
      {"hunt evaluations 0", hunt + "--evaluations 0", "--evaluations 0: allowed 1..10000000"},
      {"hunt evaluations negative", hunt + "--evaluations -5",
       "--evaluations -5: allowed 1..10000000"},
      {"hunt evaluations not a number", hunt + "--evaluations many",
       "--evaluations many: must be an integer"},
      {"hunt budget negative", hunt + "--budget-s -1",
       "--budget-s -1: allowed a finite number >= 0 (0: none)"},
      {"hunt seed not a number", hunt + "--seed x1", "--seed x1: must be a whole number >= 0"},
      {"hunt unknown method", hunt + "--methods nope", "unknown method 'nope'"},
      {"hunt jobs 0", hunt + "--jobs 0", "--jobs must be in [1, 256], got 0"},
      {"hunt no grid file", "hunt -q --grid {dir}/missing.toml --out {dir}/hunt", "missing.toml"},
      {"hunt candidate without a command", hunt + "--candidate mine",
       "--candidate mine: must be NAME=COMMAND"},
  };
  for (const auto& bad : cases) check_refused(bad, t.path);
}

// --shard auto reads a job engine's variables (docs/design.md §4.4): none set, a count missing,
// a count of 0 and an index past the count are refused naming them.
BOOST_AUTO_TEST_CASE(shard_auto_is_refused_without_an_engine_or_a_count) {
  TempDir t;
  const std::string g = write_file(t.path + "/one.toml", one_case);
  const std::string sweep = "sweep -q --grid " + g;
  const Bad cases[] = {
      {"shard auto without an engine", sweep + " --out {dir}/out --shard auto",
       "--shard auto: no job engine's index in the environment (SLURM_ARRAY_TASK_ID, "
       "JOB_COMPLETION_INDEX, HTCONDOR_PROCESS)"},
      {"shard auto without its count", sweep + " --out {dir}/out --shard auto",
       "--shard auto: JOB_COMPLETION_INDEX is set; --shard-count N (the number of tasks) is "
       "required",
       "JOB_COMPLETION_INDEX=0"},
      {"shard count 0", sweep + " --out {dir}/out --shard auto --shard-count 0",
       "--shard-count 0: must be from 1 to 1000000", "JOB_COMPLETION_INDEX=0"},
      {"shard index past the count", sweep + " --out {dir}/out --shard auto --shard-count 3",
       "--shard auto: JOB_COMPLETION_INDEX=3 gives shard 4/3, outside 1..3",
       "JOB_COMPLETION_INDEX=3"},
      {"shard count without auto", sweep + " --out {dir}/out --shard-count 2",
       "--shard-count 2: goes with --shard auto"},
  };
  for (const auto& bad : cases) check_refused(bad, t.path);
}

// A store of two runs of different grids (ids 1 and 2), for `history compare` and `publish`.
std::string two_series_store(const TempDir& t) {
  const std::string db = t.path + "/h.sqlite";
  for (const char* grid : {"3", "4"}) {
    const std::string g =
        write_file(t.path + "/n" + grid + ".toml",
                   "[grid]\nn = [" + std::string(grid) + "]\ntf = [1.0]\nphi = [1.0]\nc = [1.0]\n");
    const auto r = run_arcverify("run -q --grid " + g + " --out " + t.path + "/run" + grid +
                                 " --methods closed_form,certified --history " + db);
    BOOST_TEST_REQUIRE(r.exit_code == 0, r.err);
  }
  return db;
}

BOOST_AUTO_TEST_CASE(history_compare_and_publish_are_refused_naming_the_value) {
  TempDir t;
  write_file(t.path + "/a_file", "not a directory");
  const std::string db = two_series_store(t);
  const Bad cases[] = {
      {"compare an unknown run", "history compare --db " + db + " 1 9", "run 9: no such run in"},
      {"compare past the store", "history compare --db " + db + " latest~9 latest",
       "run 'latest~9': the latest run's grid has 1 runs, so at most latest~0"},
      {"compare without a store", "history compare --db {dir}/none.sqlite 1 2",
       "none.sqlite: no history store there"},
      {"compare runs of two series", "history compare --db " + db + " 1 2",
       "runs 1 and 2 are of different grids"},
      {"publish without a store", "history publish --out {dir}/site --db {dir}/none.sqlite",
       "none.sqlite: no history store there"},
      {"publish runs root not a directory",
       "history publish --out {dir}/site --db " + db + " --runs-root {dir}/a_file",
       "a_file: not a directory"},
  };
  for (const auto& bad : cases) check_refused(bad, t.path);
}

BOOST_AUTO_TEST_CASE(grid_files_past_their_bounds_are_refused) {
  TempDir t;
  const auto grid = [&](const char* name, const std::string& text) {
    return "sweep -q --out {dir}/out --grid " + write_file(t.path + "/" + name + ".toml", text);
  };
  const Bad cases[] = {
      {"linspace count 1e10",
       grid("linspace", with_axis("n = [3]\ntf = { linspace = [1, 2, 10000000000] }\nphi = "
                                  "[1.0]\nc = [1.0]")),
       "count in [1, 1000000], got count 10000000000"},
      {"linspace count 0",
       grid("linspace0", with_axis("n = [3]\ntf = { linspace = [1, 2, 0] }\nphi = [1.0]\nc = "
                                   "[1.0]")),
       "count in [1, 1000000]"},
      {"range too long",
       grid("range", with_axis("n = { range = [3, 2000000] }\ntf = [1.0]\nphi = [1.0]\nc = [1.0]")),
       "1999998 values; at most 1000000"},
      {"grid too large",
       grid("large", with_axis("n = { range = [3, 1002] }\ntf = { linspace = [1, 2, 200] }\n"
                               "phi = { logspace = [1, 10, 100] }\nc = [1.0]")),
       "expands to 20000000 cases; at most 10000000"},
      {"logspace from 0",
       grid("logspace", with_axis("n = [3]\ntf = { logspace = [0, 2, 3] }\nphi = [1.0]\nc = "
                                  "[1.0]")),
       "start and stop must be > 0"},
      {"option value in a grid",
       grid("option", std::string(one_case) + "[options.nlopt_slsqp]\nalgorithm = \"FOO\"\n"),
       "options.nlopt_slsqp.algorithm"},
      {"method of an options table",
       grid("typo", std::string(one_case) + "[options.ipopot]\ntol = 1e-12\n"),
       "options.ipopot: unknown method 'ipopot'; known: all, closed_form"},
      {"timeout", grid("timeout", std::string(one_case) + "[run]\ncase_timeout_s = -1\n"),
       "run.case_timeout_s"},
  };
  for (const auto& bad : cases) check_refused(bad, t.path);
}

BOOST_AUTO_TEST_CASE(manifests_of_the_wrong_shape_are_refused_by_every_reader) {
  TempDir t;
  const std::string grid = write_file(t.path + "/one.toml", one_case);
  struct Manifest {
    const char* name;
    const char* text;
    const char* says;
  };
  const Manifest manifests[] = {
      {"empty object", "{}", "key 'grid' missing: must be an object"},
      {"not json", "{\"grid\": ", "not valid JSON"},
      {"an array", "[1, 2]", "must be a JSON object"},
      {"no shard",
       R"({"grid": {"source": "s", "hash": "h", "text": "t"}, "methods": ["closed_form"]})",
       "key 'shard' missing"},
      {"shard of another type",
       R"({"grid": {"source": "s", "hash": "h", "text": "t"}, "methods": [], "shard": {"k": "1", "n": 1}})",
       "key 'shard.k' of another type: must be an integer"},
      {"shard k > n",
       R"({"grid": {"source": "s", "hash": "h", "text": "t"}, "methods": [], "shard": {"k": 5, "n": 2}})",
       "shard 5/2: must be K/N"},
  };
  int index = 0;
  for (const auto& m : manifests) {
    const std::string name = fmt::format("m{}", index++);
    const std::string dir = sweep_with_manifest(t, name, m.text);
    const Bad readers[] = {
        {"report", "report " + dir, m.says},
        {"resume", "sweep -q --grid " + grid + " --out " + dir + " --resume", m.says},
        {"merge", "merge " + dir + " --out {dir}/merged", m.says},
    };
    for (const auto& bad : readers) {
      BOOST_TEST_CONTEXT(m.name) {
        check_refused(bad, t.path);
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(registries_and_results_of_the_wrong_shape_are_refused) {
  TempDir t;
  const std::string dir = good_sweep(t, "ok");
  const auto registry = [&](const char* name, const char* text) {
    return "report " + dir + " --out {dir}/rep --registry " +
           write_file(t.path + "/" + name + ".toml", text);
  };
  const std::string not_results = t.path + "/not-results";
  fs::create_directories(not_results);
  fs::copy_file(dir + "/manifest.json", not_results + "/manifest.json");
  write_file(not_results + "/results.jsonl", "{\"case_id\": 1}\n{\"case_id\": 2}\n");
  // Found by fuzz_results: a one-element interval was read past its end.
  const std::string short_interval = t.path + "/short-interval";
  fs::create_directories(short_interval);
  fs::copy_file(dir + "/manifest.json", short_interval + "/manifest.json");
  std::string line = slurp(dir + "/results.jsonl");
  line = line.substr(0, line.find('\n'));
  const std::string interval_line = R"(,"lambda2_interval":[0.5]})";
  write_file(short_interval + "/results.jsonl",
             line.substr(0, line.size() - 1) + interval_line + "\n");
  const Bad cases[] = {
      {"registry syntax", registry("syntax", "[[finding]\nid = 1\n"), "syntax.toml:1"},
      {"registry key", registry("key", "[[finding]]\nid = \"x\"\nreason = \"r\"\ncolour = 1\n"),
       "colour"},
      {"registry share past 1",
       registry("share",
                "[[finding]]\nid = \"x\"\nreason = \"r\"\nkind = \"status\"\nmax_share = 2.0\n"),
       "share.toml:5: finding.max_share must be a number in [0, 1]"},
      {"registry unknown kind",
       registry("kind", "[[finding]]\nid = \"x\"\nreason = \"r\"\nkind = \"stauts\"\n"),
       "finding.kind: unknown kind stauts; allowed: status, reference"},
      {"registry negative count",
       registry("count",
                "[[finding]]\nid = \"x\"\nreason = \"r\"\nkind = \"status\"\nmax_count = -1\n"),
       "count.toml:5: finding.max_count must be an integer >= 0"},
      {"registry where range reversed",
       registry(
           "where",
           "[[finding]]\nid = \"x\"\nreason = \"r\"\nkind = \"status\"\nwhere = { n = [5, 3] }\n"),
       "finding.where.n = [5, 3]: low must not exceed high"},
      {"registry where key",
       registry(
           "wkey",
           "[[finding]]\nid = \"x\"\nreason = \"r\"\nkind = \"status\"\nwhere = { m = [1, 2] }\n"),
       "finding.where.m: unknown key; allowed: n, kappa, near_switch"},
      {"registry file", "report " + dir + " --out {dir}/rep --registry {dir}/none.toml",
       "none.toml"},
      {"results not of the contract", "report " + not_results + " --out {dir}/rep",
       "results.jsonl:1: not a result line"},
      {"no manifest", "report " + t.path + "/nowhere --out {dir}/rep", "manifest.json"},
      {"a one-element interval", "report " + short_interval + " --out {dir}/rep",
       "results.jsonl:1: not a result line: lambda2_interval: must be an array [lo, hi], got "
       "[0.5]"},
  };
  for (const auto& bad : cases) check_refused(bad, t.path);
}
