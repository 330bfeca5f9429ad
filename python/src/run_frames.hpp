#pragma once
// A run's records and the history store as columns for pandas (arcverify.read_results,
// read_summary, history), each through the suite's own reader: results.jsonl through
// scan_results (the one JSON-lines reader, its torn-tail rule and its duplicate check),
// summary.json through read_summary (the typed Summary), the store through HistoryStore.
#include <pybind11/pybind11.h>

#include <string>

namespace arcverify::python {

// One row per result line, its fields as result_line writes them, flattened ("case.n").
// RUN may be the run's directory or its results.jsonl.
pybind11::dict result_columns(const std::string& run);
// One row per method of summary.json's "methods", in the report's order.
pybind11::dict summary_columns(const std::string& run);
// One row per stored run, oldest first; the manifest's versions as "versions.LIBRARY".
pybind11::dict history_columns(const std::string& db);

}  // namespace arcverify::python
