#pragma once
// Internal to the sweep: worker processes fed over pipes (docs/design.md §4.2). Ipopt 3.11 is not
// thread-safe, and a process also isolates a crash: a worker that dies or passes the case
// timeout costs its task alone, recorded as crashed / timeout, and is replaced.
#include <sys/types.h>

#include <chrono>
#include <csignal>
#include <cstdint>
#include <deque>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "arcverify/results/method_result.hpp"
#include "arcverify/sweep/grid.hpp"

namespace arcverify::detail {

struct Task {
  std::uint32_t case_index;
  std::uint32_t method_index;
};

// Where a worker finds a task's case: in the grid it was forked with (a sweep, whose cases are
// all known before its workers start), or in the batch's message, which then carries each
// task's method and case (a pool kept open and fed cases as they come: pool_rows.hpp).
enum class TaskCases : std::uint8_t { forked, sent };

// Writes all of data to fd, again after EINTR: 0, or the errno of the write that failed (EIO
// for one that wrote nothing). What was written before a failure stays written.
int write_all(int fd, std::string_view data);

class WorkerPool {
 public:
  // Called once per finished task (its index in `tasks`) with its results line in two parts,
  // the case's (made here: append_case_text) and the rest (the worker's); ok: its status is ok.
  using Record = std::function<void(std::size_t task, std::string_view case_part,
                                    std::string_view method_part, bool ok)>;
  // Called after the lines of one read (or a lost task's) are recorded: the moment to flush.
  using Flush = std::function<void()>;

  // `grid` and `tasks` are read, never copied: with TaskCases::sent their owner may append to
  // them (or, after every task is recorded, replace them and call restart()) and run again.
  WorkerPool(const Grid& grid, const std::vector<Task>& tasks, int jobs, Record record, Flush flush,
             TaskCases cases = TaskCases::forked);
  ~WorkerPool();  // kills and reaps any worker still running (an exception's path)
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  // Runs until every task is recorded or `stop` is set (by a signal handler).
  void run(const volatile std::sig_atomic_t& stop);
  // Once every task is recorded and the owner has replaced the tasks (TaskCases::sent): the
  // next run starts at the first of them, with the same workers.
  void restart();
  // Ends the workers: they finish when their task pipe closes, or are killed.
  void shutdown(bool kill);

 private:
  using Clock = std::chrono::steady_clock;
  // Tasks [next, end) of one batch sent to a worker: next is the first not yet reported.
  struct Batch {
    std::size_t next = 0, end = 0;
  };
  struct Worker {
    pid_t pid = -1;
    int to = -1;    // task pipe, parent's end
    int from = -1;  // result pipe, parent's end
    std::string buffer;
    // The batches sent and not yet reported, in order: the front one runs, the next waits in
    // the task pipe, so that the worker never idles while the parent answers.
    std::deque<Batch> batches;
    Clock::time_point started;  // of the task it runs now
    // The case part of its last line, and the index of its case.
    std::string case_text;
    std::size_t text_case = SIZE_MAX;
    bool busy() const { return !batches.empty(); }
  };

  Worker spawn();
  void dispatch();
  void lose(const Worker& w, Status status, const std::string& why);
  void read_from(Worker& w);
  void replace_dead(Worker& w);
  void replace_hung(Worker& w);
  void record_lost(std::size_t task, Status status, const std::string& why);
  std::size_t batch_size() const;
  std::string batch_message(const Batch& b) const;
  static void stop_worker(Worker& w, bool kill);

  const Grid& grid_;
  const std::vector<Task>& tasks_;
  Record record_;
  Flush flush_;
  std::vector<Worker> workers_;
  std::deque<std::size_t> suspects_;  // tasks of a lost batch, to run again one at a time
  std::deque<Batch> returned_;        // batches a lost worker never started, to send again
  std::size_t next_ = 0;
  std::size_t finished_ = 0;
  const TaskCases cases_;
  const int pipe_bytes_;                                          // of each result pipe
  std::vector<char> read_buffer_ = std::vector<char>(256 << 10);  // one read from a worker
};

}  // namespace arcverify::detail
