#pragma once
// The table of a run's output files (docs/design.md §4.6): one entry per file a sweep or a report
// leaves in its directory, with what writes it, whether a bundle carries it and its help line.
// The report writes its files by entry (an exhaustive switch over RunOutput,
// reports/run_report/report.cpp), the bundle packs and describes the entries it carries
// (verify/bundle), and `arcverify report --help` and `bundle --help` list them, so an output
// cannot be half-added: an enum value needs its entry (a static_assert on the table's size) and
// the report's word on how it is written.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

namespace arcverify {

// In the table's order: the order of a bundle's members and of the report's list of its files.
enum class RunOutput : std::uint8_t {
  manifest,
  results,
  summary,
  report_md,
  report_html,
  results_csv,
  junit,
  profiles,
};
inline constexpr std::size_t run_output_count = 8;

enum class OutputWriter : std::uint8_t {
  sweep,   // sweep, run, merge: the run directory
  report,  // report, run: the report directory (the run directory unless --out)
};

enum class InBundle : std::uint8_t {
  no,        // left out of a bundle
  if_there,  // carried when the run directory has it
  required,  // a run without it is refused (a bundle must be reproducible and reported)
};

struct RunOutputSpec {
  RunOutput output;
  std::string_view name;  // the file's name in its directory
  OutputWriter writer;
  InBundle bundle;
  std::string_view help;  // one line: what it holds
};

std::span<const RunOutputSpec> run_output_table();
const RunOutputSpec& run_output_spec(RunOutput output);

// "report.md, report.html, ...": the names `writer` writes, in the table's order.
std::string run_output_names(OutputWriter writer);
// One line a file, "  NAME  (WRITER; in a bundle: ...) HELP": the help's footer and the
// bundle's README.
std::string run_outputs_text();

}  // namespace arcverify
