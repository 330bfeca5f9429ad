// The sweep's failure paths (docs/design.md §4.2): a write that fails (a file size limit, as a
// full disk), an exception no method may throw, signals at the parent and at a worker, file
// descriptors a started program would inherit, and what a failed start leaves behind. In
// process where the test must see the sweep's own state (signal dispositions, descriptors,
// children), through the command line where it must see exit codes and files.
#define BOOST_TEST_MODULE failure_paths
#include <dirent.h>
#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <boost/test/unit_test.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <thread>

#include "arcverify/sweep/grid.hpp"
#include "arcverify/sweep/sweep.hpp"
#include "test_support.hpp"

using arcverify::test::result_set;
using arcverify::test::run_program;
using arcverify::test::slurp;
using arcverify::test::TempDir;
using arcverify::test::write_file;
namespace fs = std::filesystem;

namespace {

// 10 n x 3 kappa x 2 tf = 60 cases x 2 fast methods: about 80 KB of results.
const char* const fast_grid = R"(
[grid]
n = { range = [3, 12] }
kappa = [0.5, 30.0, 3000.0]
tf = [1.0, 2.0]
c = [1.0]
[run]
methods = ["closed_form", "certified"]
)";

// n = 3..6 at kappa = 10 with one method (a fault method of arcverify_with_faults).
std::string four_case_grid(const TempDir& t, const std::string& method, double timeout_s = 60) {
  return write_file(t.path, "g.toml",
                    "[grid]\nn = [3, 4, 5, 6]\nkappa = [10.0]\ntf = [1.0]\nc = [1.0]\n[run]\n"
                    "methods = [\"" +
                        method + "\"]\ncase_timeout_s = " + std::to_string(timeout_s) + "\n");
}

int open_descriptors() {
  int count = 0;
  DIR* d = opendir("/proc/self/fd");
  while (const dirent* e = readdir(d)) count += e->d_name[0] != '.';
  closedir(d);
  return count - 1;  // the directory stream itself
}

bool has_children() {
  return waitpid(-1, nullptr, WNOHANG) != -1 || errno != ECHILD;
}

void handler(int) {}

// Handlers of the test's own for the signals the sweep takes over, to see that they come back.
struct Dispositions {
  static constexpr int signals[] = {SIGINT, SIGTERM, SIGPIPE, SIGXFSZ};
  Dispositions() {
    struct sigaction a {};
    a.sa_handler = handler;
    for (int s : signals) sigaction(s, &a, nullptr);
  }
  static bool all_ours() {
    for (int s : signals) {
      struct sigaction now {};
      sigaction(s, nullptr, &now);
      if (now.sa_handler != handler) return false;
    }
    return true;
  }
  ~Dispositions() {
    for (int s : signals) signal(s, SIG_DFL);
  }
};

arcverify::SweepOptions quiet_sweep(const std::string& out, int jobs) {
  arcverify::SweepOptions o;
  o.out_dir = out;
  o.jobs = jobs;
  o.progress = false;
  return o;
}

// Runs a sweep of `grid` with the soft limit of `resource` lowered to `soft` (restored after);
// returns what the sweep threw, empty when it did not fail.
std::string sweep_failure_under_limit(const arcverify::Grid& grid, const std::string& out, int jobs,
                                      int resource, rlim_t soft) {
  rlimit old{};
  getrlimit(resource, &old);
  const rlimit lowered{soft, old.rlim_max};
  setrlimit(resource, &lowered);
  std::string what;
  try {
    arcverify::run_sweep(grid, quiet_sweep(out, jobs));
  } catch (const std::runtime_error& e) {
    what = e.what();
  }
  setrlimit(resource, &old);
  return what;
}

}  // namespace

// A failed write. Before every write was checked, they were unchecked: past the limit the sweep
// computed on and dropped every result. Now: exit 3 naming results.jsonl at the first failed
// write, every line before it intact, and --resume completes the run to the same results.
BOOST_AUTO_TEST_CASE(a_write_past_the_file_size_limit_stops_with_exit_3_and_resume_completes) {
  TempDir t;
  const auto grid = write_file(t.path, "g.toml", fast_grid);
  const auto whole = run_program(
      ARCVERIFY_EXE, "sweep -q --grid " + grid + " --out " + t.path + "/whole --jobs 2");
  BOOST_TEST_REQUIRE(whole.exit_code == 0, whole.err);
  const auto expected = result_set(t.path + "/whole");
  BOOST_TEST_REQUIRE(expected.size() == 120u);

  // 32 KiB: the manifest (a few KB) fits, results.jsonl (about 80 KB) does not.
  const std::string out = t.path + "/limited";
  const auto limited = run_program("/bin/sh", "-c 'ulimit -f 32 && exec \"$0\" \"$@\"' " +
                                                  std::string(ARCVERIFY_EXE) + " sweep -q --grid " +
                                                  grid + " --out " + out + " --jobs 2");
  BOOST_TEST(limited.exit_code == 3, limited.err);
  BOOST_TEST(limited.err.find("cannot write " + out + "/results.jsonl: File too large") !=
                 std::string::npos,
             limited.err);
  int torn = 0;
  const auto partial = result_set(out, &torn);
  BOOST_TEST(partial.size() > 10u);
  BOOST_TEST(partial.size() < expected.size());
  BOOST_TEST(!fs::exists(out + "/manifest.json.tmp"));

  const auto resumed =
      run_program(ARCVERIFY_EXE, "sweep -q --grid " + grid + " --out " + out + " --resume");
  BOOST_TEST_REQUIRE(resumed.exit_code == 0, resumed.err);
  BOOST_TEST((result_set(out) == expected));
}

// Items 1, 3 and 4 in process: a results write that fails once the pool runs. The sweep throws;
// the test's own signal handlers are back, no child is left and no descriptor is open.
BOOST_AUTO_TEST_CASE(a_failed_write_leaves_no_worker_no_descriptor_and_the_old_handlers) {
  TempDir t;
  const arcverify::Grid grid = arcverify::parse_grid(fast_grid, "fast grid");
  const Dispositions ours;
  const int descriptors = open_descriptors();
  const std::string what = sweep_failure_under_limit(grid, t.path + "/w", 2, RLIMIT_FSIZE, 20000);
  BOOST_TEST(what.find("results.jsonl: File too large") != std::string::npos, what);
  BOOST_TEST(Dispositions::all_ours());
  BOOST_TEST(!has_children());
  BOOST_TEST(open_descriptors() == descriptors);
}

// Item 3: bad input found after the handlers are installed (a directory that holds a sweep,
// without --resume) restores them too.
BOOST_AUTO_TEST_CASE(a_refused_sweep_restores_the_handlers) {
  TempDir t;
  const arcverify::Grid grid = arcverify::parse_grid(fast_grid, "fast grid");
  const Dispositions ours;
  arcverify::run_sweep(grid, quiet_sweep(t.path + "/r", 2));
  BOOST_TEST(Dispositions::all_ours());
  BOOST_CHECK_THROW(arcverify::run_sweep(grid, quiet_sweep(t.path + "/r", 2)),
                    arcverify::InvalidInput);
  BOOST_TEST(Dispositions::all_ours());
  BOOST_TEST(!has_children());
}

// Item 4: a second worker whose pipe cannot be made (descriptor limit) stops the start; the first
// worker is reaped and every descriptor closed.
BOOST_AUTO_TEST_CASE(a_failed_worker_start_leaks_nothing) {
  TempDir t;
  const arcverify::Grid grid = arcverify::parse_grid(fast_grid, "fast grid");
  const int descriptors = open_descriptors();
  // Room for the lock, the results file and one worker's two pipes, not for a second worker.
  const std::string what = sweep_failure_under_limit(grid, t.path + "/p", 4, RLIMIT_NOFILE,
                                                     static_cast<rlim_t>(descriptors + 7));
  BOOST_TEST(what.find("Too many open files") != std::string::npos, what);
  BOOST_TEST(!has_children());
  BOOST_TEST(open_descriptors() == descriptors);
}

// Item 3: signals with handlers of the parent's own (here SIGUSR1, without SA_RESTART) make
// poll() and read() return EINTR all through the sweep; not one result may be taken for a
// dead worker's.
BOOST_AUTO_TEST_CASE(eintr_in_the_parent_loses_no_result) {
  TempDir t;
  const arcverify::Grid grid = arcverify::parse_grid(fast_grid, "fast grid");
  struct sigaction a {};
  a.sa_handler = handler;  // no SA_RESTART: every blocking call it interrupts says EINTR
  sigaction(SIGUSR1, &a, nullptr);
  std::atomic<bool> done{false};
  const pthread_t main_thread = pthread_self();
  std::thread pester([&] {
    while (!done) {
      pthread_kill(main_thread, SIGUSR1);
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
  });
  const auto summary = arcverify::run_sweep(grid, quiet_sweep(t.path + "/e", 2));
  done = true;
  pester.join();
  signal(SIGUSR1, SIG_DFL);
  BOOST_TEST(summary.written == 120);
  BOOST_TEST(summary.not_ok == 0);
  for (const auto& line : result_set(t.path + "/e")) {
    BOOST_TEST(nlohmann::json::parse(line)["status"] == "ok", line);
  }
}

// Item 2: an exception that is not a std::exception passes run_method and reaches the worker's
// loop. On the landed main it unwound into the parent's code in the child; now the worker exits
// (code 3), its task is recorded as crashed and the sweep goes on.
BOOST_AUTO_TEST_CASE(an_exception_in_a_worker_costs_only_its_task) {
  TempDir t;
  const auto grid = write_file(t.path, "g.toml", R"(
[grid]
n = [3, 4, 5]
kappa = [10.0, 20.0]
tf = [1.0]
c = [1.0]
[run]
methods = ["closed_form", "fault_throw"]
)");
  const auto r = run_program(ARCVERIFY_WITH_FAULTS_EXE,
                             "sweep -q --grid " + grid + " --out " + t.path + "/x --jobs 1");
  BOOST_TEST_REQUIRE(r.exit_code == 0, r.err);
  int crashed = 0, ok = 0;
  for (const auto& line : result_set(t.path + "/x")) {
    const auto j = nlohmann::json::parse(line);
    if (j["method"] == "fault_throw" && j["case"]["n"] == 4) {
      BOOST_TEST(j["status"] == "crashed", line);
      BOOST_TEST(j["message"] == "worker exited with code 3", line);
      ++crashed;
    } else {
      BOOST_TEST(j["status"] == "ok", line);
      ++ok;
    }
  }
  BOOST_TEST(crashed == 2);
  BOOST_TEST(ok == 10);
}

// Item 3: a worker has the default SIGTERM (not the parent's handler, which would only set a flag
// in the worker and leave it running): SIGTERM at a worker ends that worker, its task is
// recorded as crashed, and the sweep completes.
BOOST_AUTO_TEST_CASE(sigterm_at_a_worker_ends_only_that_task) {
  TempDir t;
  const auto grid = four_case_grid(t, "fault_hang");
  const std::string pids = t.path + "/pids";
  fs::create_directory(pids);
  std::thread signaller([&] {
    for (int i = 0; i < 3000; ++i) {
      for (const auto& e : fs::directory_iterator(pids)) {
        if (e.path().extension() == ".tmp") continue;
        kill(std::stoi(e.path().filename().string()), SIGTERM);
        return;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  });
  const auto r = run_program("/usr/bin/env", "ARCVERIFY_FAULT_PID_DIR=" + pids + " " +
                                                 ARCVERIFY_WITH_FAULTS_EXE + " sweep -q --grid " +
                                                 grid + " --out " + t.path + "/s --jobs 2");
  signaller.join();
  BOOST_TEST_REQUIRE(r.exit_code == 0, r.err);
  int crashed = 0;
  for (const auto& line : result_set(t.path + "/s")) {
    const auto j = nlohmann::json::parse(line);
    if (j["case"]["n"] == 5) {
      BOOST_TEST(j["status"] == "crashed", line);
      BOOST_TEST(j["message"].get<std::string>().find("signal 15") != std::string::npos, line);
      ++crashed;
    } else {
      BOOST_TEST(j["status"] == "ok", line);
    }
  }
  BOOST_TEST(crashed == 1);
}

// `sh -c COMMAND` with nothing open past stdio (the harness may pass descriptors of its own to
// the test); stdout and stderr to files in `dir`. Returns the exit code.
int run_with_only_stdio(const std::string& command, const std::string& dir) {
  const pid_t pid = fork();
  if (pid == 0) {
    const int out = open((dir + "/stdout").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = open((dir + "/stderr").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(out, 1);
    dup2(err, 2);
    close_range(3, ~0U, 0);
    execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Item 4: a program a method starts (a candidate, later) would inherit no descriptor of the
// sweep's: not results.jsonl, not the lock, not a worker's pipes. On the landed main it would
// have inherited results.jsonl and every pipe.
BOOST_AUTO_TEST_CASE(a_program_started_by_a_worker_inherits_only_stdio) {
  TempDir t;
  const auto grid = four_case_grid(t, "fault_fds");
  const int code =
      run_with_only_stdio(std::string(ARCVERIFY_WITH_FAULTS_EXE) + " sweep -q --grid " + grid +
                              " --out " + t.path + "/d --jobs 2",
                          t.path);
  BOOST_TEST_REQUIRE(code == 0, slurp(t.path + "/stderr"));
  const auto lines = result_set(t.path + "/d");
  BOOST_TEST(lines.size() == 4u);
  for (const auto& line : lines) {
    BOOST_TEST(nlohmann::json::parse(line)["message"] == "none", line);
  }
}

// The report's rows wait (docs/design.md §4.5) in a temporary file in TMPDIR. A TMPDIR that is not
// a directory is bad input (exit 2); a write refused past the file size limit (a full disk, as far
// as the writer can tell) is exit 3 naming the directory. Neither writes any document. And
// results.csv, the one document streamed, is whole or absent like the others.
BOOST_AUTO_TEST_CASE(a_report_that_cannot_write_its_rows_says_why_and_leaves_no_partial_file) {
  TempDir t;
  const auto grid = write_file(t.path, "g.toml", fast_grid);
  const std::string sweep = t.path + "/sweep";
  const auto swept =
      run_program(ARCVERIFY_EXE, "sweep -q --grid " + grid + " --out " + sweep + " --jobs 2");
  BOOST_TEST_REQUIRE(swept.exit_code == 0, swept.err);

  const std::string nowhere = t.path + "/no-such-dir";
  const auto bad = run_program("/usr/bin/env", "TMPDIR=" + nowhere + " " + ARCVERIFY_EXE +
                                                   " report " + sweep + " --out " + t.path + "/a");
  BOOST_TEST(bad.exit_code == 2, bad.err);
  BOOST_TEST(bad.err.find("TMPDIR = " + nowhere + " is not a directory") != std::string::npos,
             bad.err);
  BOOST_TEST(!fs::exists(t.path + "/a"));

  // 16 KiB: the spill of 120 rows (about 60 KB) does not fit.
  const std::string spill_dir = t.path + "/spill";
  fs::create_directory(spill_dir);
  const auto full = run_program(
      "/bin/sh", "-c 'ulimit -f 16 && TMPDIR=" + spill_dir + " exec \"$0\" \"$@\"' " +
                     std::string(ARCVERIFY_EXE) + " report " + sweep + " --out " + t.path + "/b");
  BOOST_TEST(full.exit_code == 3, full.err);
  BOOST_TEST(full.err.find("cannot write the report's rows to a temporary file in " + spill_dir +
                           ": File too large") != std::string::npos,
             full.err);
  BOOST_TEST(!fs::exists(t.path + "/b"));
  BOOST_TEST(fs::is_empty(spill_dir));  // unlinked at once: nothing left behind

  const auto fine = run_program(ARCVERIFY_EXE, "report " + sweep + " --out " + t.path + "/c");
  BOOST_TEST(fine.exit_code == 0, fine.err);

  // results.csv, streamed, is whole or absent like the others: here its place is taken, in a
  // run directory reported where it is (an --out that holds anything is refused before any work:
  // docs/design.md §4.9).
  fs::copy(sweep, t.path + "/d", fs::copy_options::recursive);
  fs::create_directories(t.path + "/d/results.csv/occupied");
  const auto taken = run_program(ARCVERIFY_EXE, "report " + t.path + "/d");
  BOOST_TEST(taken.exit_code == 3, taken.err);
  BOOST_TEST(taken.err.find("cannot write " + t.path + "/d/results.csv") != std::string::npos,
             taken.err);
  BOOST_TEST(!fs::exists(t.path + "/d/results.csv.tmp"));
}
