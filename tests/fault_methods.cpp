// Test only: `arcverify` with methods that fail on chosen cases (abort, hang, throw what no
// method may throw) or report what a worker sees (the file descriptors a program it starts
// inherits), to prove that a sweep records them and loses nothing else. Nothing in the shipping
// binary knows them.
#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <thread>

#include "arcverify/methods/catalogue.hpp"
#include "arcverify/solver/closed_form.hpp"
#include "cli.hpp"

namespace {

using namespace arcverify;

MethodSpec faulty(const char* name, const char* description, const char* key, long long n,
                  std::function<void(const Options&)> fault) {
  OptionRow row;
  row.key = key;
  row.value = n;
  row.meaning = "the n of the cases it fails on";
  return {name,
          description,
          MethodRole::subject,
          tol::method::closed_form,
          {row},
          [key = std::string(key), fault](const Problem& p, const Options& o) {
            if (p.n == option_int(o, key)) fault(o);
            return find_method("closed_form")->run(p, {});
          },
          std::nullopt};
}

// The worker's descriptors past stdio that a program it started would inherit (no FD_CLOEXEC),
// each as "fd -> target"; "none" when there are none.
std::string inheritable_descriptors() {
  std::string out;
  for (const auto& entry : std::filesystem::directory_iterator("/proc/self/fd")) {
    const int fd = std::stoi(entry.path().filename().string());
    const int flags = fcntl(fd, F_GETFD);
    if (fd <= 2 || flags < 0 || (flags & FD_CLOEXEC)) continue;
    std::error_code ec;
    out += (out.empty() ? "" : ", ") + std::to_string(fd) + " -> " +
           std::filesystem::read_symlink(entry.path(), ec).string();
  }
  return out.empty() ? "none" : out;
}

}  // namespace

int main(int argc, char** argv) {
  add_method(faulty("fault_crash", "test only: aborts on cases with n = crash_n, else closed_form",
                    "crash_n", 4, [](const Options&) { std::abort(); }));
  // Hangs; with ARCVERIFY_FAULT_PID_DIR set, first writes its pid there (a file named by it), so
  // that a test can signal the worker.
  add_method(faulty("fault_hang",
                    "test only: never returns on cases with n = hang_n, else closed_form", "hang_n",
                    5, [](const Options&) {
                      if (const char* dir = std::getenv("ARCVERIFY_FAULT_PID_DIR")) {
                        const std::string pid = std::to_string(getpid());
                        std::ofstream(std::string(dir) + "/" + pid + ".tmp") << pid;
                        std::rename((std::string(dir) + "/" + pid + ".tmp").c_str(),
                                    (std::string(dir) + "/" + pid).c_str());
                      }
                      for (;;) std::this_thread::sleep_for(std::chrono::hours(1));
                    }));
  // Not a std::exception: it passes run_method's catch and reaches the worker's own loop.
  add_method(faulty("fault_throw",
                    "test only: throws an int on cases with n = throw_n, else closed_form",
                    "throw_n", 4, [](const Options&) { throw 42; }));
  add_method({"fault_fds",
              "test only: closed_form, with the descriptors a program it started would inherit as "
              "its message",
              MethodRole::subject,
              tol::method::closed_form,
              {},
              [](const Problem& p, const Options&) {
                MethodResult r = find_method("closed_form")->run(p, {});
                r.message = inheritable_descriptors();
                return r;
              },
              std::nullopt});
  // closed_form, ARCVERIFY_FAULT_SLOW_MS milliseconds slower per case (default 0): a planted
  // speed regression that changes no result and no grid hash (the nightly test). With
  // ARCVERIFY_FAULT_S_MAX_REL = r, also a planted wrong answer on the cases with n = 5: λ1, λ2
  // and s_max each (1 + r) times closed_form's (the same trajectory: scaling both multipliers
  // leaves the control as it was), which the checks catch against certified (s_max_error,
  // lambda1_error, lambda2_error) once r passes closed_form's tolerance.
  add_method({"fault_slow",
              "test only: closed_form, slowed by ARCVERIFY_FAULT_SLOW_MS milliseconds a case, "
              "scaled by 1 + ARCVERIFY_FAULT_S_MAX_REL on n = 5",
              MethodRole::subject,
              tol::method::closed_form,
              {},
              [](const Problem& p, const Options&) {
                if (const char* ms = std::getenv("ARCVERIFY_FAULT_SLOW_MS"))
                  std::this_thread::sleep_for(std::chrono::milliseconds(std::atoi(ms)));
                MethodResult r = find_method("closed_form")->run(p, {});
                const char* rel = std::getenv("ARCVERIFY_FAULT_S_MAX_REL");
                if (rel && p.n == 5) {
                  const double scale = 1.0 + std::atof(rel);
                  r.lambda1 *= scale;
                  r.lambda2 *= scale;
                  r.s_max *= scale;
                }
                return r;
              },
              std::nullopt});
  return cli::run_cli(argc, argv);
}
