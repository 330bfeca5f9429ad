#include "run_frames.hpp"

#include <filesystem>

#include "arcverify/history/history_store.hpp"
#include "arcverify/results/atomic_file.hpp"
#include "arcverify/results/result_line.hpp"
#include "arcverify/results/summary.hpp"
#include "json_to_python.hpp"

namespace py = pybind11;

namespace arcverify::python {
namespace {

std::string file_in(const std::string& run, const std::string& name) {
  return std::filesystem::is_directory(run) ? run + "/" + name : run;
}

}  // namespace

py::dict result_columns(const std::string& run) {
  Columns columns;
  scan_results(file_in(run, "results.jsonl"), [&](ResultRow&& row) {
    columns.add_row(result_line(row.case_id, row.problem, row.result));
    return true;
  });
  return columns.as_dict();
}

py::dict summary_columns(const std::string& run) {
  // The typed reader (every key checked, as the history store and a baseline read it) and the
  // writer's own keys for each method's figures.
  const Summary summary = read_summary(file_in(run, "summary.json"));
  Columns columns;
  for (const auto& [method, figures] : summary.methods) {
    Json row{{"method", method}};
    const Json written = figures_json(figures);  // named: a temporary would die before the loop
    for (const auto& [key, value] : written.items()) row[key] = value;
    columns.add_row(row);
  }
  return columns.as_dict();
}

py::dict history_columns(const std::string& db) {
  history::HistoryStore store(db, history::HistoryStore::Open::existing);
  Columns columns;
  for (const auto& r : store.runs()) {
    Json row{{"id", r.id},
             {"added_at", r.added_at},
             {"run_dir", r.run_dir},
             {"started", r.started},
             {"finished", r.finished},
             {"host", r.host},
             {"revision", r.revision},
             {"arcverify_version", r.arcverify_version},
             {"grid_hash", r.grid_hash},
             {"grid_source", r.grid_source},
             {"command", r.command},
             {"cases", r.cases},
             {"results", r.results},
             {"complete", r.complete},
             {"verdict", r.verdict},
             {"passed", r.passed()},
             {"new_flags", r.new_flags},
             {"known_flags", r.known_flags}};
    Json versions = Json::object();
    for (const auto& [library, version] : r.versions) versions[library] = version;
    row["versions"] = versions;
    columns.add_row(row);
  }
  return columns.as_dict();
}

}  // namespace arcverify::python
