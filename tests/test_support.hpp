#pragma once
// Helpers shared by the suites: command-line family size and seed, random problems, and
// running the arcverify executable.
#include <sys/wait.h>
#include <unistd.h>
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <sstream>
#include <string>

#include "arcverify/solver/problem.hpp"
#include "random_problem.hpp"

namespace arcverify::test {

// `--count N` and `--seed S` after `--` on the test program's command line.
inline long long argument(const char* name, long long fallback) {
  const auto& suite = boost::unit_test::framework::master_test_suite();
  for (int i = 1; i + 1 < suite.argc; ++i) {
    if (std::string(suite.argv[i]) == name) return std::atoll(suite.argv[i + 1]);
  }
  return fallback;
}
inline long long family_count(long long fallback) {
  return argument("--count", fallback);
}
inline unsigned family_seed() {
  return static_cast<unsigned>(argument("--seed", 20261214));
}

inline std::string describe(const Problem& p) {
  std::ostringstream out;
  out.precision(17);
  out << "n=" << p.n << " tf=" << p.tf << " phi=" << p.phi << " c=" << p.c << " kappa=" << kappa(p);
  return out.str();
}

inline double rel_diff(double a, double b) {
  return std::abs(a - b) / std::abs(b);
}

// A fresh directory under /tmp, removed with everything in it at the end of the scope.
struct TempDir {
  std::string path;
  TempDir() {
    char tmpl[] = "/tmp/arcverify-test-XXXXXX";
    path = mkdtemp(tmpl);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
};

struct Run {
  int exit_code = -1;
  std::string out;
  std::string err;
};

// How often `what` occurs in `text` (overlapping).
inline std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

inline std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs `EXE ARGS` through the shell, capturing both streams.
inline Run run_program(const std::string& exe, const std::string& args) {
  char out_path[] = "/tmp/arcverify-test-out-XXXXXX";
  char err_path[] = "/tmp/arcverify-test-err-XXXXXX";
  const int out_fd = mkstemp(out_path);
  const int err_fd = mkstemp(err_path);
  const std::string cmd =
      "'" + exe + "' " + args + " >" + out_path + " 2>" + err_path + " </dev/null";
  const int status = std::system(cmd.c_str());
  Run r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out_path);
  r.err = slurp(err_path);
  std::remove(out_path);
  std::remove(err_path);
  if (out_fd >= 0) close(out_fd);
  if (err_fd >= 0) close(err_fd);
  return r;
}

// Writes `text` to DIR/NAME; returns the path.
inline std::string write_file(const std::string& dir, const std::string& name,
                              const std::string& text) {
  const std::string path = dir + "/" + name;
  std::ofstream(path) << text;
  return path;
}

// DIR/results.jsonl as a set of lines without wall_time_s (the only field that may differ).
// A last line that is not JSON (torn) is counted in `torn`; one before the last fails the test.
inline std::multiset<std::string> result_set(const std::string& dir, int* torn = nullptr) {
  std::multiset<std::string> out;
  std::ifstream in(dir + "/results.jsonl");
  std::string line;
  while (std::getline(in, line)) {
    try {
      auto j = nlohmann::json::parse(line);
      j.erase("wall_time_s");
      out.insert(j.dump());
    } catch (const nlohmann::json::exception&) {
      BOOST_TEST_REQUIRE(in.peek() == EOF, "a line that is not JSON before the last: " << line);
      if (torn) ++*torn;
    }
  }
  return out;
}

// Runs `arcverify ARGS`.
inline Run run_arcverify(const std::string& args) {
  return run_program(ARCVERIFY_EXE, args);
}

}  // namespace arcverify::test
