// The sweep through the command line: jobs 1 vs 2, resume after kill -9, shards through GNU
// parallel and merge, merge refusals, injected crash and hang, malformed grid files.
#define BOOST_TEST_MODULE sweep
#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <boost/test/unit_test.hpp>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <thread>

#include "arcverify/methods/catalogue.hpp"
#include "arcverify/results/result_line.hpp"
#include "arcverify/results/result_line_writer.hpp"
#include "test_support.hpp"

using arcverify::test::result_set;
using arcverify::test::run_arcverify;
using arcverify::test::slurp;
using arcverify::test::TempDir;
using arcverify::test::write_file;
namespace fs = std::filesystem;

namespace {

// 3 n x (2 kappa + 1 switch) x 2 tf = 18 cases.
const char* const small_grid = R"(
[grid]
n = [3, 4, 5]
kappa = [1.0, 300.0]
switch_offsets = [0.0]
tf = [1.0, 3.0]
c = [1.0]
[run]
methods = ["closed_form", "certified", "ipopt", "nlopt_slsqp", "nlopt_isres"]
)";

}  // namespace

// The workers write results lines straight to text (result_line_writer.hpp): the same JSON as
// result_line's document. Every method's result at three cases, and one result with every
// optional field and the numbers and strings JSON treats specially, parse to the same document;
// where both print the shortest digits the text is the same byte for byte. Text that is not
// UTF-8 is refused as nlohmann refuses it.
BOOST_AUTO_TEST_CASE(results_text_is_the_json_of_result_line) {
  using arcverify::Json;
  auto text_of = [](const std::string& id, const arcverify::Problem& p,
                    const arcverify::MethodResult& r) {
    std::string out;
    arcverify::append_result_line(out, id, p, r);
    return out;
  };
  const arcverify::Problem cases[] = {{5, 5, 1, 1}, {3, 0.5, 0.02, 0.5}, {12, 8, 1e4, 4}};
  for (const auto& p : cases) {
    for (const auto& name : {"closed_form", "paper_printed", "certified", "nlopt_slsqp",
                             "physical_limit", "general_poly", "general_poly_slsqp"}) {
      const auto r = arcverify::run_method(*arcverify::find_method(name), p, {});
      BOOST_TEST(Json::parse(text_of("id", p, r)) == arcverify::result_line("id", p, r), name);
    }
  }
  // In two parts, as the worker writes them: the case's part kept for the case's methods, one
  // OptionsText per method kept across cases, and one shared by methods whose options differ;
  // one NumberText for all, as the worker keeps it.
  arcverify::OptionsText shared;
  std::vector<arcverify::OptionsText> per_method(3);
  arcverify::NumberText numbers;
  for (const auto& p : cases) {
    std::string case_text;
    arcverify::append_case_text(case_text, "id", p);
    int m = 0;
    for (const auto& name : {"certified", "nlopt_slsqp", "general_poly_slsqp"}) {
      const auto r = arcverify::run_method(*arcverify::find_method(name), p, {});
      for (arcverify::OptionsText* options : {&shared, &per_method[m++]}) {
        std::string line = case_text;
        arcverify::append_method_text(line, r, *options, numbers);
        BOOST_TEST(line == text_of("id", p, r), name);
      }
    }
  }
  arcverify::MethodResult r;
  r.method = "m";
  r.status = arcverify::Status::ok;
  r.message = "quote \" backslash \\ tab \t newline \n bell \a unicode \xc3\xa9";
  r.lambda1 = -0.0, r.lambda2 = 1e15, r.s_max = 1e16;
  r.max_accel_ratio = 1e-4, r.max_accel_at = 1e-5, r.end_velocity = NAN;
  r.iterations = -3, r.evaluations = 1LL << 40, r.wall_time_s = INFINITY;
  r.options = {{"int", 7LL}, {"double", 0.5}, {"whole", 2.0}, {"text", std::string("a\"b")}};
  r.lambda2_interval = std::pair{1.5e-300, 1.5e300};
  r.s_bracket = std::pair{3.5, 4.0};
  r.proved = false, r.example_s_max = 123456.789, r.claimed_s_max = -2.5e-7;
  r.exchange_rounds = 2, r.node_count = 17;
  const arcverify::Problem p{4, 2, 45.5625455625, 4};
  const std::string text = text_of("n4_tf2_phi45.5625455625_c4", p, r);
  const std::string dumped = arcverify::result_line("n4_tf2_phi45.5625455625_c4", p, r).dump();
  BOOST_TEST(text == dumped);
  r.message = "ASCII only: quote \" backslash \\ tab \t newline \n bell \a delete \x7f";
  BOOST_TEST(text_of("id", p, r) == arcverify::result_line("id", p, r).dump());
  // The longest texts their values can make (every byte escaped as \u00XX): the room the
  // text is laid out in is made from those.
  r.message = std::string(300, '\x01');
  r.options = {{std::string(40, '\x02'), std::string(50, '\x1f')}, {"d", -2.2250738585072014e-308}};
  BOOST_TEST(text_of(std::string(30, '\x03'), p, r) ==
             arcverify::result_line(std::string(30, '\x03'), p, r).dump());
  r.message = "not UTF-8: \xff";
  BOOST_CHECK_THROW(arcverify::result_line("x", p, r).dump(), Json::type_error);
  BOOST_CHECK_THROW(text_of("x", p, r), Json::type_error);
}

// result_line_writer's numbers, against std::to_chars (the C++ library's Ryu, not the digits
// result_line_writer reads): every double reads back to itself, bit for bit, with as many
// significant digits as the shortest round trip has. 50,000 random bit patterns and their roundings
// to integers, which take the plain layout.
BOOST_AUTO_TEST_CASE(results_text_numbers_read_back_exactly_with_the_fewest_digits) {
  const auto significant = [](std::string_view text) {  // digits of "-d.ddde+XX" or "0.00ddd"
    text = text.substr(0, text.find('e'));
    std::string digits;
    for (const char c : text) {
      if (c >= '0' && c <= '9' && !(digits.empty() && c == '0')) digits += c;
    }
    while (digits.size() > 1 && digits.back() == '0') digits.pop_back();
    return digits.size();
  };
  std::mt19937_64 bits(29);
  arcverify::MethodResult r;
  r.method = "m";
  int checked = 0, wrong = 0;
  for (int i = 0; i < 50000; ++i) {
    const std::uint64_t b = bits();
    double v;
    std::memcpy(&v, &b, sizeof v);
    if (!std::isfinite(v) || v == 0.0) continue;
    for (const double x : {v, std::round(std::fmod(v, 1e17))}) {
      if (x == 0.0) continue;
      r.lambda1 = x;
      std::string line;
      arcverify::append_result_line(line, "id", {5, 5, 1, 1}, r);
      const std::size_t at = line.find("\"lambda1\":") + 10;
      const std::string text = line.substr(at, line.find(',', at) - at);
      char shortest[40];
      const auto end =
          std::to_chars(shortest, shortest + sizeof shortest, x, std::chars_format::scientific).ptr;
      const double back = arcverify::Json::parse(text).get<double>();
      if (std::memcmp(&back, &x, sizeof x) != 0 ||
          significant(text) != significant({shortest, end})) {
        BOOST_ERROR(text << " for " << std::string_view(shortest, end - shortest));
        if (++wrong == 10) return;
      }
      ++checked;
    }
  }
  BOOST_TEST(checked > 70000);  // about 75,000: half the patterns round to 0
}

// NumberText keeps the text of the numbers written lately: a number it finds is written as it
// would be made again, whatever was in its slot before. 100 numbers (random bit patterns, and
// their neighbours one ulp up, which differ only in the last bits) drawn 20,000 times: most are
// found, the rest take a slot another one held (64 slots). Each must read back to itself (none
// is zero or NaN, so equal values are equal bits) and be its text made afresh, by a NumberText
// that has seen nothing (whose digits are the shortest: the test above); and zeros, NaN and
// infinities keep their texts.
BOOST_AUTO_TEST_CASE(a_number_found_in_number_text_is_written_as_if_made_again) {
  std::mt19937_64 bits(31);
  std::vector<double> pool;
  while (pool.size() < 100) {
    const std::uint64_t b = bits();
    double v;
    std::memcpy(&v, &b, sizeof v);
    if (!std::isfinite(v) || v == 0.0) continue;
    pool.push_back(v);
    pool.push_back(std::nextafter(v, INFINITY));
  }
  const auto afresh = [](double v) {
    arcverify::NumberText empty;
    std::string text;
    empty.append(text, v);
    return text;
  };
  arcverify::NumberText numbers;
  int wrong = 0;
  for (int i = 0; i < 20000 && wrong < 10; ++i) {
    const double v = pool[bits() % pool.size()];
    std::string text;
    numbers.append(text, v);
    const double back = arcverify::Json::parse(text).get<double>();
    if (text != afresh(v) || back != v) {
      BOOST_ERROR(text << " for " << afresh(v));
      ++wrong;
    }
  }
  const std::pair<double, const char*> specials[] = {
      {0.0, "0.0"},        {-0.0, "-0.0"}, {NAN, "null"}, {INFINITY, "null"},
      {-INFINITY, "null"}, {1.0, "1.0"},   {1.0, "1.0"},  {-0.0, "-0.0"}};
  for (const auto& [v, expected] : specials) {
    std::string text;
    numbers.append(text, v);
    BOOST_TEST(text == expected);
  }
}

// An integer field given as a float out of range was converted anyway, undefined behaviour
// (fuzz_results' finding); now it is bad input naming the field, and an integer still reads.
BOOST_AUTO_TEST_CASE(an_integer_field_out_of_range_is_bad_input_not_a_conversion) {
  const arcverify::Problem p{5, 5, 1, 1};
  const auto r = arcverify::run_method(*arcverify::find_method("closed_form"), p, {});
  auto line = arcverify::result_line("id", p, r);
  line["iterations"] = 7;
  BOOST_TEST(arcverify::row_from_line(line).result.iterations == 7);
  line["iterations"] = 6.666666666666667e33;
  try {
    arcverify::row_from_line(line);
    BOOST_ERROR("a float of 6.7e33 iterations was read");
  } catch (const std::invalid_argument& e) {
    BOOST_TEST(std::string(e.what()).find("iterations must be an integer") != std::string::npos,
               e.what());
  }
  line["iterations"] = 7;
  line["case"]["n"] = 1e40;
  BOOST_CHECK_THROW(arcverify::row_from_line(line), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(jobs_one_and_two_give_the_same_results) {
  TempDir t;
  const auto grid = write_file(t.path, "g.toml", small_grid);
  const auto one = run_arcverify("sweep -q --grid " + grid + " --out " + t.path + "/j1 --jobs 1");
  const auto two = run_arcverify("sweep -q --grid " + grid + " --out " + t.path + "/j2 --jobs 2");
  BOOST_TEST_REQUIRE(one.exit_code == 0, one.err);
  BOOST_TEST_REQUIRE(two.exit_code == 0, two.err);
  const auto a = result_set(t.path + "/j1");
  const auto b = result_set(t.path + "/j2");
  BOOST_TEST(a.size() == 18u * 5u);
  BOOST_TEST((a == b));
  const auto manifest = nlohmann::json::parse(slurp(t.path + "/j2/manifest.json"));
  BOOST_TEST(manifest["complete"].get<bool>());
  BOOST_TEST(manifest["jobs"].get<int>() == 2);
  BOOST_TEST(manifest["grid"]["cases"].get<int>() == 18);
  for (const char* key : {"ipopt", "nlopt", "boost", "compiler", "git_revision"}) {
    BOOST_TEST(manifest["versions"].contains(key), key);
  }
  // An existing run is not overwritten without --resume.
  const auto again = run_arcverify("sweep -q --grid " + grid + " --out " + t.path + "/j1");
  BOOST_TEST(again.exit_code == 2);
}

BOOST_AUTO_TEST_CASE(resume_after_kill_9_completes_to_the_same_results) {
  TempDir t;
  // ~190 Ipopt solves: long enough to be killed in the middle.
  const auto grid = write_file(t.path, "g.toml", R"(
[grid]
n = { range = [3, 8] }
kappa = { logspace = [0.1, 1e4, 8] }
tf = [1.0, 2.0, 4.0, 8.0]
c = [1.0]
[run]
methods = ["closed_form", "ipopt"]
)");
  const auto full =
      run_arcverify("sweep -q --grid " + grid + " --out " + t.path + "/full --jobs 2");
  BOOST_TEST_REQUIRE(full.exit_code == 0, full.err);

  const std::string out = t.path + "/killed";
  const pid_t pid = fork();
  if (pid == 0) {
    execl(ARCVERIFY_EXE, ARCVERIFY_EXE, "sweep", "-q", "--grid", grid.c_str(), "--out", out.c_str(),
          "--jobs", "2", static_cast<char*>(nullptr));
    _exit(127);
  }
  // Kill once some, not all, results are on disk.
  const std::size_t expected = result_set(t.path + "/full").size();
  std::size_t seen = 0;
  for (int i = 0; i < 400; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    std::ifstream in(out + "/results.jsonl");
    seen = std::count(std::istreambuf_iterator<char>(in), {}, '\n');
    if (seen >= expected / 4) break;
  }
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  BOOST_TEST(WIFSIGNALED(status));
  const std::size_t after_kill = result_set(out).size();
  BOOST_TEST_MESSAGE("killed with " << after_kill << " of " << expected << " results on disk");
  BOOST_TEST_REQUIRE(after_kill < expected, "the sweep finished before the kill: grid too small");

  // A killed sweep is not a pass: INCOMPLETE, exit 1, every missing result counted.
  const auto incomplete =
      run_arcverify("report " + out + " --out " + t.path + "/incomplete-report");
  BOOST_TEST(incomplete.exit_code == 1, incomplete.out + incomplete.err);
  const std::string missing = std::to_string(expected - after_kill) + " of " +
                              std::to_string(expected) + " results missing";
  BOOST_TEST(incomplete.out.find("INCOMPLETE: " + missing) != std::string::npos, incomplete.out);
  const auto csv = slurp(t.path + "/incomplete-report/results.csv");
  BOOST_TEST(static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')) == expected + 1);
  // Whatever the registry says of the missing results: a registry that knows every status flag
  // still leaves the run INCOMPLETE, exit 1.
  const auto lenient = write_file(t.path, "lenient.toml",
                                  "[[finding]]\nid = \"any-status\"\nkind = \"status\"\n"
                                  "reason = \"test: every status flag is known\"\n");
  const auto known =
      run_arcverify("report " + out + " --out " + t.path + "/lenient-report --registry " + lenient);
  BOOST_TEST(known.exit_code == 1, known.out + known.err);
  BOOST_TEST(known.out.find("INCOMPLETE: " + missing) != std::string::npos, known.out);

  const auto resumed = run_arcverify("sweep -q --grid " + grid + " --out " + out + " --resume");
  BOOST_TEST_REQUIRE(resumed.exit_code == 0, resumed.err);
  BOOST_TEST((result_set(out) == result_set(t.path + "/full")));
  // Resuming a complete run does nothing and changes nothing.
  const auto noop = run_arcverify("sweep -q --grid " + grid + " --out " + out + " --resume");
  BOOST_TEST(noop.exit_code == 0);
  BOOST_TEST(result_set(out).size() == expected);
  // Resuming with another grid is refused.
  const auto other = write_file(t.path, "other.toml", small_grid);
  const auto refused = run_arcverify("sweep -q --grid " + other + " --out " + out + " --resume");
  BOOST_TEST(refused.exit_code == 2);
  BOOST_TEST(refused.err.find("refusing to resume") != std::string::npos, refused.err);
}

BOOST_AUTO_TEST_CASE(shards_through_gnu_parallel_merge_to_the_single_run) {
  TempDir t;
  const auto grid = write_file(t.path, "g.toml", small_grid);
  const auto single = run_arcverify("sweep -q --grid " + grid + " --out " + t.path + "/single");
  BOOST_TEST_REQUIRE(single.exit_code == 0, single.err);
  const std::string cmd = "parallel --will-cite --halt now,fail=1 '" + std::string(ARCVERIFY_EXE) +
                          "' sweep -q --grid " + grid + " --jobs 1 --out " + t.path +
                          "/shard{} --shard {}/3 ::: 1 2 3 >/dev/null 2>&1";
  BOOST_TEST_REQUIRE(std::system(cmd.c_str()) == 0, "GNU parallel failed: " << cmd);
  const std::string shards = t.path + "/shard1 " + t.path + "/shard2 " + t.path + "/shard3";
  const auto merged = run_arcverify("merge " + shards + " --out " + t.path + "/merged");
  BOOST_TEST_REQUIRE(merged.exit_code == 0, merged.err);
  BOOST_TEST((result_set(t.path + "/merged") == result_set(t.path + "/single")));

  // Shards run with --methods and --option merge too (the landed merge refused them), and the
  // manifest's command says how they were run.
  const std::string tuned = "' sweep -q --grid " + grid +
                            " --methods closed_form,ipopt -o ipopt.tol=1e-11 --jobs 1 --out " +
                            t.path + "/tuned{} --shard {}/2 ::: 1 2 >/dev/null 2>&1";
  const std::string tuned_cmd =
      "parallel --will-cite --halt now,fail=1 '" + std::string(ARCVERIFY_EXE) + tuned;
  BOOST_TEST_REQUIRE(std::system(tuned_cmd.c_str()) == 0, "GNU parallel failed: " << tuned_cmd);
  const auto tuned_merge =
      run_arcverify("merge " + t.path + "/tuned1 " + t.path + "/tuned2 --out " + t.path + "/tuned");
  BOOST_TEST(tuned_merge.exit_code == 0, tuned_merge.err);
  const auto tuned_manifest = nlohmann::json::parse(slurp(t.path + "/tuned/manifest.json"));
  BOOST_TEST(tuned_manifest["command"].get<std::string>().find(
                 "--methods closed_form,ipopt -o ipopt.tol=1e-11") != std::string::npos);
  BOOST_TEST(tuned_manifest["options"]["ipopt"]["tol"].get<double>() == 1e-11);

  // Refusals: a missing shard, a shard given twice, a shard of another grid.
  const auto missing =
      run_arcverify("merge " + t.path + "/shard1 " + t.path + "/shard2 --out " + t.path + "/m2");
  BOOST_TEST(missing.exit_code == 2);
  BOOST_TEST(missing.err.find("missing shards") != std::string::npos, missing.err);
  const auto twice =
      run_arcverify("merge " + shards + " " + t.path + "/shard2 --out " + t.path + "/m3");
  BOOST_TEST(twice.exit_code == 2);
  BOOST_TEST(twice.err.find("given twice") != std::string::npos, twice.err);
  const auto other = write_file(
      t.path, "other.toml",
      std::string(small_grid).replace(std::string(small_grid).find("300.0"), 5, "301.0"));
  const auto other_run =
      run_arcverify("sweep -q --grid " + other + " --out " + t.path + "/other --shard 3/3");
  BOOST_TEST_REQUIRE(other_run.exit_code == 0, other_run.err);
  const auto mismatched = run_arcverify("merge " + t.path + "/shard1 " + t.path + "/shard2 " +
                                        t.path + "/other --out " + t.path + "/m4");
  BOOST_TEST(mismatched.exit_code == 2);
  BOOST_TEST(mismatched.err.find("mismatched grids") != std::string::npos, mismatched.err);
  // A duplicated result line.
  fs::create_directories(t.path + "/dup");
  fs::copy(t.path + "/shard3", t.path + "/dup", fs::copy_options::recursive);
  {
    const std::string first_line =
        slurp(t.path + "/shard3/results.jsonl")
            .substr(0, slurp(t.path + "/shard3/results.jsonl").find('\n') + 1);
    std::ofstream(t.path + "/dup/results.jsonl", std::ios::app) << first_line;
  }
  const auto duplicate = run_arcverify("merge " + t.path + "/shard1 " + t.path + "/shard2 " +
                                       t.path + "/dup --out " + t.path + "/m5");
  BOOST_TEST(duplicate.exit_code == 2);
  BOOST_TEST(duplicate.err.find("duplicate result") != std::string::npos, duplicate.err);
}

BOOST_AUTO_TEST_CASE(injected_crash_and_hang_cost_only_their_case) {
  TempDir t;
  const auto grid = write_file(t.path, "g.toml", R"(
[grid]
n = [3, 4, 5, 6]
kappa = [10.0, 20.0, 30.0]
tf = [1.0]
c = [1.0]
[run]
methods = ["closed_form", "fault_crash", "fault_hang"]
case_timeout_s = 1.0
)");
  // One worker: three crashes and three hangs in a row, each replacement must work. The tasks go
  // out in batches (9 here) and their lines come back together: a crash or hang loses the lines
  // not yet written, those tasks run again one at a time, and the culprit alone is recorded.
  const auto r = arcverify::test::run_program(
      ARCVERIFY_WITH_FAULTS_EXE, "sweep -q --grid " + grid + " --out " + t.path + "/f --jobs 1");
  BOOST_TEST_REQUIRE(r.exit_code == 0, r.err);
  int crashed = 0, timed_out = 0, ok = 0;
  std::set<std::string> tasks;  // each (case, method) once: none lost, none run twice
  std::ifstream in(t.path + "/f/results.jsonl");
  std::string line;
  while (std::getline(in, line)) {
    const auto j = nlohmann::json::parse(line);
    const int n = j["case"]["n"].get<int>();
    const std::string method = j["method"], status = j["status"];
    BOOST_TEST(tasks.insert(j["case_id"].get<std::string>() + " " + method).second, line);
    if (method == "fault_crash" && n == 4) {
      BOOST_TEST(status == "crashed", line);
      ++crashed;
    } else if (method == "fault_hang" && n == 5) {
      BOOST_TEST(status == "timeout", line);
      ++timed_out;
    } else {
      BOOST_TEST(status == "ok", line);
      ++ok;
    }
  }
  BOOST_TEST(crashed == 3);
  BOOST_TEST(timed_out == 3);
  BOOST_TEST(ok == 4 * 3 * 3 - 6);
  BOOST_TEST(tasks.size() == 4u * 3u * 3u);
}

BOOST_AUTO_TEST_CASE(malformed_grid_files_exit_2_naming_the_line) {
  TempDir t;
  struct Bad {
    const char* name;
    const char* text;
    const char* line;  // "file:LINE:" must appear
    const char* says;
  };
  const Bad cases[] = {
      {"syntax", "[grid]\nn = [3, 4\ntf = [1.0]\n", ":3:", "syntax error"},
      {"unknown", "[grid]\nn = [3]\ntf = [1.0]\nphi = [1.0]\nc = [1.0]\ncolour = 1\n",
       ":6:", "unknown key"},
      {"empty", "[grid]\nn = [3]\ntf = []\nphi = [1.0]\nc = [1.0]\n", ":3:", "empty list"},
      {"n2", "[grid]\nn = [2, 3]\ntf = [1.0]\nphi = [1.0]\nc = [1.0]\n",
       ":2:", "n must be an integer"},
      {"negative", "[grid]\nn = [3]\ntf = [1.0, -2.0]\nphi = [1.0]\nc = [1.0]\n", ":3:", "> 0"},
      {"method",
       "[grid]\nn = [3]\ntf = [1.0]\nphi = [1.0]\nc = [1.0]\n[run]\nmethods = [\"nope\"]\n",
       ":7:", "unknown method"},
      {"option", "[grid]\nn = [3]\ntf = [1.0]\nphi = [1.0]\nc = [1.0]\n[options.ipopt]\ntoll = 1\n",
       ":7:", "no option"},
  };
  for (const auto& bad : cases) {
    const auto path = write_file(t.path, std::string(bad.name) + ".toml", bad.text);
    const auto r = run_arcverify("sweep -q --grid " + path + " --out " + t.path + "/o");
    BOOST_TEST_CONTEXT(bad.name << ": " << r.err) {
      BOOST_TEST(r.exit_code == 2);
      BOOST_TEST(r.err.find(path + bad.line) != std::string::npos);
      BOOST_TEST(r.err.find(bad.says) != std::string::npos);
      BOOST_TEST(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    }
  }
}

BOOST_AUTO_TEST_CASE(example_grid_file_parses) {
  TempDir t;
  const auto r = run_arcverify(std::string("sweep -q --grid ") + ARCVERIFY_SOURCE_DIR +
                               "/grids/example.toml --out " + t.path + "/e --methods closed_form");
  BOOST_TEST(r.exit_code == 0, r.err);
}

// The small grid swept into `out`; returns its grid file.
std::string swept_small_grid(const TempDir& t, const std::string& out) {
  const auto grid = write_file(t.path, "g.toml", small_grid);
  const auto r = run_arcverify("sweep -q --grid " + grid + " --out " + out);
  BOOST_TEST_REQUIRE(r.exit_code == 0, r.err);
  return grid;
}

BOOST_AUTO_TEST_CASE(resume_refuses_a_corrupt_middle_line_naming_it) {
  TempDir t;
  const std::string out = t.path + "/r";
  const auto grid = swept_small_grid(t, out);
  const std::string path = out + "/results.jsonl";
  std::string text = slurp(path);
  const std::size_t second = text.find('\n') + 1;
  text.replace(second, 10, "garbage!!!");  // line 2 of the file: no longer JSON
  std::ofstream(path, std::ios::trunc) << text;
  const auto before = fs::file_size(path);
  const auto r = run_arcverify("sweep -q --grid " + grid + " --out " + out + " --resume");
  BOOST_TEST(r.exit_code == 2, r.err);
  BOOST_TEST(r.err.find("results.jsonl:2: not a result line") != std::string::npos, r.err);
  BOOST_TEST(fs::file_size(path) == before);  // nothing cut, nothing appended
}

BOOST_AUTO_TEST_CASE(report_refuses_duplicate_results_naming_the_first) {
  TempDir t;
  const std::string out = t.path + "/d";
  swept_small_grid(t, out);
  const std::string path = out + "/results.jsonl";
  const std::string text = slurp(path);
  std::ofstream(path, std::ios::app) << text.substr(0, text.find('\n') + 1);
  const auto lines = std::count(text.begin(), text.end(), '\n');
  const auto r = run_arcverify("report " + out);
  BOOST_TEST(r.exit_code == 2, r.err);
  const std::string expected = "results.jsonl:" + std::to_string(lines + 1) +
                               ": not a result line: duplicate result for case";
  BOOST_TEST(r.err.find(expected) != std::string::npos, r.err);
  BOOST_TEST(r.err.find("(first at line 1)") != std::string::npos, r.err);
}

BOOST_AUTO_TEST_CASE(a_second_sweep_into_a_busy_directory_is_refused_naming_the_pid) {
  TempDir t;
  // The first sweep hangs on its first case (fault_hang at n = 3) for up to 30 s.
  const auto grid = write_file(t.path, "g.toml", R"(
[grid]
n = [3]
kappa = [1.0]
tf = [1.0]
c = [1.0]
[run]
methods = ["fault_hang"]
case_timeout_s = 30.0
[options.fault_hang]
hang_n = 3
)");
  const std::string out = t.path + "/busy";
  const pid_t pid = fork();
  if (pid == 0) {
    execl(ARCVERIFY_WITH_FAULTS_EXE, ARCVERIFY_WITH_FAULTS_EXE, "sweep", "-q", "--grid",
          grid.c_str(), "--out", out.c_str(), "--jobs", "1", static_cast<char*>(nullptr));
    _exit(127);
  }
  for (int i = 0; i < 500 && !fs::exists(out + "/manifest.json"); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  const auto second = arcverify::test::run_program(
      ARCVERIFY_WITH_FAULTS_EXE, "sweep -q --grid " + grid + " --out " + out + " --resume");
  kill(pid, SIGTERM);
  int status = 0;
  waitpid(pid, &status, 0);
  BOOST_TEST(second.exit_code == 2, second.err);
  BOOST_TEST(second.err.find("being written by another sweep (pid " + std::to_string(pid) + ")") !=
                 std::string::npos,
             second.err);
  BOOST_TEST(!fs::exists(out + "/results.jsonl.tmp"));
  // Once the first is gone (SIGTERM: it stops between results), the kernel has let go.
  BOOST_TEST(WIFEXITED(status));
  BOOST_TEST(WEXITSTATUS(status) == 130);
  const int fd = open((out + "/.arcverify.lock").c_str(), O_RDWR);
  BOOST_TEST_REQUIRE(fd >= 0);
  BOOST_TEST(flock(fd, LOCK_EX | LOCK_NB) == 0);
  close(fd);
}

// A shard resumes only as itself: the same grid with another k of the same n, or another n, is
// refused naming the shard the directory holds, and nothing is added to it.
BOOST_AUTO_TEST_CASE(resuming_a_shard_as_another_is_refused) {
  TempDir t;
  const auto grid = write_file(t.path, "g.toml",
                               "[grid]\nn = [3, 4]\nkappa = [1.0]\ntf = [1.0]\nc = [1.0]\n"
                               "[run]\nmethods = [\"closed_form\"]\n");
  const std::string out = t.path + "/shard";
  const auto first = run_arcverify("sweep -q --grid " + grid + " --out " + out + " --shard 1/2");
  BOOST_TEST_REQUIRE(first.exit_code == 0, first.err);
  const std::string before = slurp(out + "/results.jsonl");
  for (const std::string shard : {"2/2", "1/3"}) {
    const auto r =
        run_arcverify("sweep -q --grid " + grid + " --out " + out + " --resume --shard " + shard);
    BOOST_TEST(r.exit_code == 2, shard << ": " << r.err);
    BOOST_TEST(r.err.find("it holds shard 1/2") != std::string::npos, shard << ": " << r.err);
  }
  BOOST_TEST(slurp(out + "/results.jsonl") == before);
}
