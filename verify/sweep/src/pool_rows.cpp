#include "arcverify/sweep/pool_rows.hpp"

#include <signal.h>

#include <algorithm>
#include <csignal>
#include <exception>
#include <stdexcept>
#include <string>

#include "worker_pool.hpp"

namespace arcverify {
namespace {

// While a batch runs, SIGPIPE is ignored: a write to a worker that has just died fails with
// EPIPE instead of killing the caller, and the pool's poll records the loss (worker_pool.hpp).
class IgnoreSigpipe {
 public:
  IgnoreSigpipe() {
    struct sigaction ignore {};
    ignore.sa_handler = SIG_IGN;
    sigemptyset(&ignore.sa_mask);
    sigaction(SIGPIPE, &ignore, &old_);
  }
  ~IgnoreSigpipe() { sigaction(SIGPIPE, &old_, nullptr); }
  IgnoreSigpipe(const IgnoreSigpipe&) = delete;
  IgnoreSigpipe& operator=(const IgnoreSigpipe&) = delete;

 private:
  struct sigaction old_ {};
};

}  // namespace

RowPool::RowPool(const Grid& settings, int jobs) : grid_(settings), jobs_(jobs) {
  grid_.cases.clear();
}

RowPool::~RowPool() {
  // Closing the task pipes ends the workers (and their candidates' sessions) in order; on an
  // exception's path they are killed.
  if (pool_) pool_->shutdown(std::uncaught_exceptions() > 0);
}

std::vector<ResultRow> RowPool::run(const std::vector<GridCase>& cases,
                                    const std::vector<std::string>& methods) {
  std::vector<std::uint32_t> indices;
  for (const auto& m : methods) {
    const auto at = std::find(grid_.methods.begin(), grid_.methods.end(), m);
    if (at == grid_.methods.end()) throw std::invalid_argument("RowPool: no method " + m);
    indices.push_back(static_cast<std::uint32_t>(at - grid_.methods.begin()));
  }
  const IgnoreSigpipe pipe_errors;
  grid_.cases = cases;
  tasks_.clear();
  for (std::uint32_t c = 0; c < cases.size(); ++c) {
    for (const std::uint32_t m : indices) tasks_.push_back({c, m});
  }
  rows_.assign(tasks_.size(), {});
  if (!pool_) {
    auto record = [this](std::size_t task, std::string_view case_part, std::string_view method_part,
                         bool) {
      rows_.at(task) =
          row_from_line(Json::parse(std::string(case_part) + std::string(method_part)));
    };
    pool_ = std::make_unique<detail::WorkerPool>(
        grid_, tasks_, jobs_, record, [] {}, detail::TaskCases::sent);
  } else {
    pool_->restart();
  }
  static const volatile std::sig_atomic_t never = 0;
  pool_->run(never);
  return std::move(rows_);
}

}  // namespace arcverify
