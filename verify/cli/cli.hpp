#pragma once
// The `arcverify` command line as a function, so that a test program can run it after adding
// methods of its own to the catalogue.
namespace arcverify::cli {

// Parses, runs the chosen subcommand, and maps every exception to an exit code.
int run_cli(int argc, char** argv);

}  // namespace arcverify::cli
