// Test only: `arcverify` with two more methods that crash or hang on chosen cases, to prove that
// a sweep records them and loses nothing else. Nothing in the shipping binary knows them.
#include <chrono>
#include <cstdlib>
#include <thread>

#include "arcverify/methods/catalogue.hpp"
#include "arcverify/solver/closed_form.hpp"
#include "cli.hpp"

int main(int argc, char** argv) {
  using namespace arcverify;
  add_method({"fault_crash",
              "test only: aborts on cases with n = crash_n, else closed_form",
              MethodRole::subject,
              tol::method::closed_form,
              {{"crash_n", 4LL}},
              [](const Problem& p, const Options& o) {
                if (p.n == option_int(o, "crash_n")) std::abort();
                return closed_form(p);
              }});
  add_method({"fault_hang",
              "test only: never returns on cases with n = hang_n, else closed_form",
              MethodRole::subject,
              tol::method::closed_form,
              {{"hang_n", 5LL}},
              [](const Problem& p, const Options& o) {
                while (p.n == option_int(o, "hang_n")) {
                  std::this_thread::sleep_for(std::chrono::hours(1));
                }
                return closed_form(p);
              }});
  return cli::run_cli(argc, argv);
}
