// arcverify: cross-verification of the arc-trajectory closed form against a certified reference
// and optimizers. See README.md.
#include "cli.hpp"

int main(int argc, char** argv) {
  return arcverify::cli::run_cli(argc, argv);
}
