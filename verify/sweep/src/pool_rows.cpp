#include "arcverify/sweep/pool_rows.hpp"

#include <csignal>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "worker_pool.hpp"

namespace arcverify {

std::vector<ResultRow> run_in_pool(const Grid& grid, int jobs) {
  std::vector<detail::Task> tasks;
  std::unordered_map<std::string, std::size_t> slot_of;  // "case_id method" -> its row
  for (std::uint32_t c = 0; c < grid.cases.size(); ++c) {
    for (std::uint32_t m = 0; m < grid.methods.size(); ++m) {
      slot_of.emplace(grid.cases[c].id() + ' ' + grid.methods[m], tasks.size());
      tasks.push_back({c, m});
    }
  }
  std::vector<ResultRow> rows(tasks.size());
  auto record = [&](std::string_view case_part, std::string_view method_part, bool) {
    ResultRow row = row_from_line(Json::parse(std::string(case_part) + std::string(method_part)));
    const auto at = slot_of.find(row.case_id + ' ' + row.result.method);
    if (at == slot_of.end()) throw std::runtime_error("a worker answered no task: " + row.case_id);
    rows[at->second] = std::move(row);
  };
  static const volatile std::sig_atomic_t never = 0;
  detail::WorkerPool pool(grid, tasks, jobs, record, [] {});
  pool.run(never);
  pool.shutdown(false);
  return rows;
}

}  // namespace arcverify
