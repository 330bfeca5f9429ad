#include "arcverify/results/run_outputs.hpp"

#include <fmt/format.h>

namespace arcverify {
namespace {

constexpr std::array<RunOutputSpec, run_output_count> table{{
    {RunOutput::manifest, "manifest.json", OutputWriter::sweep, InBundle::required,
     "what ran: grid text and hash, methods, options, candidates, versions, host, times"},
    {RunOutput::results, "results.jsonl", OutputWriter::sweep, InBundle::required,
     "one line per (case, method): the case and the method's result"},
    {RunOutput::summary, "summary.json", OutputWriter::report, InBundle::required,
     "the verdict, per-method figures, flags with reproduce, registry, tolerances, triage"},
    {RunOutput::report_md, "report.md", OutputWriter::report, InBundle::required,
     "the report as Markdown"},
    {RunOutput::report_html, "report.html", OutputWriter::report, InBundle::if_there,
     "the report as one self-contained HTML file (inline SVG plots)"},
    {RunOutput::results_csv, "results.csv", OutputWriter::report, InBundle::if_there,
     "every (case, method) with its errors, flags and reproduce command"},
    {RunOutput::junit, "junit.xml", OutputWriter::report, InBundle::if_there,
     "a suite per method, a test case per (method, check)"},
    {RunOutput::profiles, "profiles.csv", OutputWriter::report, InBundle::if_there,
     "the performance and accuracy profiles' coordinates (method, profile, x, fraction, lo, hi)"},
}};

constexpr bool in_enum_order() {
  for (std::size_t i = 0; i < table.size(); ++i) {
    if (static_cast<std::size_t>(table[i].output) != i) return false;
  }
  return true;
}
static_assert(in_enum_order(), "the table of outputs is in RunOutput's order, one entry each");

std::string_view writer_name(OutputWriter writer) {
  switch (writer) {
    case OutputWriter::sweep:
      return "sweep";
    case OutputWriter::report:
      return "report";
  }
  return "?";
}

std::string_view bundle_text(InBundle bundle) {
  switch (bundle) {
    case InBundle::no:
      return "not bundled";
    case InBundle::if_there:
      return "bundled";
    case InBundle::required:
      return "bundled, required";
  }
  return "?";
}

}  // namespace

std::span<const RunOutputSpec> run_output_table() {
  return table;
}

const RunOutputSpec& run_output_spec(RunOutput output) {
  return table.at(static_cast<std::size_t>(output));
}

std::string run_output_names(OutputWriter writer) {
  std::string out;
  for (const auto& o : table) {
    if (o.writer == writer) out += (out.empty() ? "" : ", ") + std::string(o.name);
  }
  return out;
}

std::string run_outputs_text() {
  std::string out = "Files of a run (written by; in a bundle):\n";
  for (const auto& o : table) {
    out += fmt::format("  {:<14} ({}; {}) {}\n", o.name, writer_name(o.writer),
                       bundle_text(o.bundle), o.help);
  }
  return out;
}

}  // namespace arcverify
