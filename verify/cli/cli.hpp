#pragma once
// The `arcverify` command line as a function, so that a test program can run it after adding
// methods of its own to the catalogue.
#include <CLI/CLI.hpp>
#include <functional>
#include <memory>

namespace arcverify::cli {

// The app with every subcommand on it; the chosen one sets `run` when parsed. run_cli parses
// with it, and `arcverify completion` and the man page walk it, so none of them can drift.
std::unique_ptr<CLI::App> make_app(std::function<int()>& run);

// Parses, runs the chosen subcommand, and maps every exception to an exit code.
int run_cli(int argc, char** argv);

}  // namespace arcverify::cli
