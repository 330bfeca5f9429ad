#include "worker_pool.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string_view>

#include "arcverify/candidates/candidate_session.hpp"
#include "arcverify/methods/catalogue.hpp"
#include "arcverify/results/result_line_writer.hpp"

namespace arcverify::detail {

int write_all(int fd, std::string_view data) {
  std::size_t done = 0;
  while (done < data.size()) {
    const ssize_t w = ::write(fd, data.data() + done, data.size() - done);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return w < 0 ? errno : EIO;
    done += static_cast<std::size_t>(w);
  }
  return 0;
}

namespace {

constexpr std::size_t max_batch = 256, batch_depth = 2;  // WorkerPool::dispatch

// A worker's result pipe: room for a few batches' lines, 1 MiB, but at most 32 MiB over all
// workers, half of what Linux lets a user's pipes hold before it shrinks new ones (the
// default pipe-user-pages-soft).

int result_pipe_bytes(int jobs) {
  return std::clamp((32 << 20) / std::max(jobs, 1), 64 << 10, 1 << 20);
}

// Leaves the worker: its candidates' processes (and what they started) end with it.
[[noreturn]] void leave(int code) {
  stop_candidates();
  _exit(code);
}

// The task pipe's lines, read a chunk at a time.
class TaskLines {
 public:
  explicit TaskLines(int fd) : fd_(fd) {}
  // The next line without its newline; false once the pipe ends (the parent closed it).
  bool next(std::string& line) {
    while (true) {
      const std::size_t newline = buffer_.find('\n', at_);
      if (newline != std::string::npos) {
        line.assign(buffer_, at_, newline - at_);
        at_ = newline + 1;
        return true;
      }
      buffer_.erase(0, at_);
      at_ = 0;
      char chunk[4096];
      const ssize_t r = ::read(fd_, chunk, sizeof chunk);
      if (r < 0 && errno == EINTR) continue;
      if (r <= 0) return false;
      buffer_.append(chunk, static_cast<std::size_t>(r));
    }
  }

 private:
  int fd_;
  std::string buffer_;
  std::size_t at_ = 0;
};

std::uint64_t bits_of(double v) {
  std::uint64_t u = 0;
  std::memcpy(&u, &v, sizeof u);
  return u;
}

double double_of(std::uint64_t u) {
  double v = 0.0;
  std::memcpy(&v, &u, sizeof v);
  return v;
}

// A task with its case, as TaskCases::sent carries it: "method n tf phi c", the three numbers
// as their bit patterns in hexadecimal (exact).
std::string sent_task_text(std::uint32_t method, const Problem& p) {
  return fmt::format("{} {} {:x} {:x} {:x}\n", method, p.n, bits_of(p.tf), bits_of(p.phi),
                     bits_of(p.c));
}

struct SentTask {
  std::uint32_t method_index = 0;
  Problem problem;
};

SentTask parse_sent_task(const std::string& line) {
  SentTask t;
  char* at = nullptr;
  t.method_index = static_cast<std::uint32_t>(std::strtoul(line.c_str(), &at, 10));
  t.problem.n = static_cast<int>(std::strtol(at, &at, 10));
  t.problem.tf = double_of(std::strtoull(at, &at, 16));
  t.problem.phi = double_of(std::strtoull(at, &at, 16));
  t.problem.c = double_of(std::strtoull(at, &at, 16));
  if (*at != '\0') throw std::runtime_error("a task line that does not parse: " + line);
  return t;
}

// A worker's answers: each task's line, its status ('1' ok, '0' not) and then its results
// line without the case's part, which the parent adds (a case id and four numbers, which the
// parent has: made there, they cost the worker no time and the pipe no bytes). Lines are
// written together (at the batch's end, past 256 KiB, or once the methods have run 5 ms since
// the last write: their own wall times, summed, so that no clock is read for it), since every
// write and the wake-up of the parent it causes is a fixed cost that the fastest methods would
// otherwise pay per result; a crash or hang therefore loses the lines not yet written, and the
// parent runs those tasks again one at a time (WorkerPool::lose).
class WorkerAnswers {
 public:
  WorkerAnswers(int result_fd, const Grid& grid) : fd_(result_fd), grid_(grid) {
    // What stays the same from line to line, made once: each method's spec and options text.
    for (const auto& name : grid.methods) specs_.push_back(find_method(name));
    options_texts_.resize(grid.methods.size());
  }

  void run(std::uint32_t method_index, const Problem& problem, bool last_of_batch) {
    constexpr std::size_t flush_bytes = 256 << 10;
    constexpr double flush_after_s = 5e-3;
    const MethodResult r = run_method(*specs_.at(method_index), problem, grid_.options);
    lines_ += r.status == Status::ok ? '1' : '0';
    append_method_text(lines_, r, options_texts_.at(method_index), numbers_);
    lines_ += '\n';
    unwritten_s_ += r.wall_time_s;
    if (last_of_batch || lines_.size() >= flush_bytes || unwritten_s_ >= flush_after_s) {
      if (write_all(fd_, lines_) != 0) leave(1);
      lines_.clear();
      unwritten_s_ = 0.0;
    }
  }

 private:
  int fd_;
  const Grid& grid_;
  std::vector<const MethodSpec*> specs_;
  std::vector<OptionsText> options_texts_;
  NumberText numbers_;  // one for all methods: a case's methods share many numbers
  std::string lines_;
  double unwritten_s_ = 0.0;  // the methods' time since the last write
};

// A worker: reads batches of tasks, "first count" a line (with TaskCases::sent, followed by
// each task's line) and answers each task (WorkerAnswers). Nothing may unwind out of it into
// the parent's code: any exception ends the process (exit code 3), which the parent records
// as the task's crash.
[[noreturn]] void worker_main(int task_fd, int result_fd, const Grid& grid,
                              const std::vector<Task>& tasks, TaskCases cases) {
  prctl(PR_SET_PDEATHSIG, SIGKILL);  // never outlive the sweep (kill -9 of the parent)
  signal(SIGINT, SIG_IGN);           // the parent decides what an interrupt means
  signal(SIGTERM, SIG_DFL);          // not the parent's handler
  try {
    TaskLines in(task_fd);
    WorkerAnswers answers(result_fd, grid);
    std::string line;
    std::vector<SentTask> sent;
    while (in.next(line)) {
      char* end = nullptr;
      const std::size_t first = std::strtoul(line.c_str(), &end, 10);
      const std::size_t count = std::strtoul(end, nullptr, 10);
      sent.clear();
      for (std::size_t i = 0; i < count && cases == TaskCases::sent; ++i) {
        if (!in.next(line)) leave(0);
        sent.push_back(parse_sent_task(line));
      }
      for (std::size_t i = 0; i < count; ++i) {
        if (cases == TaskCases::sent) {
          answers.run(sent[i].method_index, sent[i].problem, i + 1 == count);
        } else {
          const Task& t = tasks.at(first + i);
          answers.run(t.method_index, grid.cases.at(t.case_index).problem, i + 1 == count);
        }
      }
    }
    leave(0);
  } catch (...) {
    leave(3);
  }
}

}  // namespace

WorkerPool::WorkerPool(const Grid& grid, const std::vector<Task>& tasks, int jobs, Record record,
                       Flush flush, TaskCases cases)
    : grid_(grid),
      tasks_(tasks),
      record_(std::move(record)),
      flush_(std::move(flush)),
      cases_(cases),
      pipe_bytes_(result_pipe_bytes(jobs)) {
  try {
    const bool fed_later = cases == TaskCases::sent;
    for (int i = 0; i < jobs && (fed_later || !tasks.empty()); ++i) workers_.push_back(spawn());
  } catch (...) {
    shutdown(true);  // no destructor runs for a constructor that throws: reap what started
    throw;
  }
}

WorkerPool::~WorkerPool() {
  shutdown(true);
}

WorkerPool::Worker WorkerPool::spawn() {
  int task_pipe[2], result_pipe[2];
  if (pipe2(task_pipe, O_CLOEXEC) != 0) {
    throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  }
  if (pipe2(result_pipe, O_CLOEXEC) != 0) {
    const int error = errno;
    close(task_pipe[0]);
    close(task_pipe[1]);
    throw std::runtime_error(std::string("pipe: ") + std::strerror(error));
  }
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid < 0) {
    const int error = errno;
    for (int fd : {task_pipe[0], task_pipe[1], result_pipe[0], result_pipe[1]}) close(fd);
    throw std::runtime_error(std::string("fork: ") + std::strerror(error));
  }
  if (pid == 0) {
    for (auto& w : workers_) {
      if (w.to >= 0) close(w.to);
      if (w.from >= 0) close(w.from);
    }
    close(task_pipe[1]);
    close(result_pipe[0]);
    worker_main(task_pipe[0], result_pipe[1], grid_, tasks_, cases_);
  }
  close(task_pipe[0]);
  close(result_pipe[1]);
  // Room for a few batches' lines (64 KiB by default): the worker never waits for the parent
  // to read. Where the system refuses (a user's limit on pipe memory), the default serves.
  (void)fcntl(result_pipe[0], F_SETPIPE_SZ, pipe_bytes_);
  Worker w;
  w.pid = pid;
  w.to = task_pipe[1];
  w.from = result_pipe[0];
  return w;
}

void WorkerPool::stop_worker(Worker& w, bool kill) {
  if (w.to >= 0) close(w.to);
  if (w.from >= 0) close(w.from);
  w.to = w.from = -1;
  if (w.pid > 0) {
    if (kill) ::kill(w.pid, SIGKILL);
    int status = 0;
    while (waitpid(w.pid, &status, 0) < 0 && errno == EINTR) {
    }
  }
  w.pid = -1;
}

void WorkerPool::shutdown(bool kill) {
  for (auto& w : workers_) stop_worker(w, kill);
  workers_.clear();
}

void WorkerPool::record_lost(std::size_t task, Status status, const std::string& why) {
  const Task& t = tasks_[task];
  MethodResult r;
  r.method = grid_.methods[t.method_index];
  r.status = status;
  r.message = why;
  clear_numbers(r);
  r.options = merged_options(*find_method(r.method), grid_.options);
  const GridCase& c = grid_.cases[t.case_index];
  std::string case_part, method_part;
  append_case_text(case_part, c.id(), c.problem);
  OptionsText options_text;
  NumberText numbers;
  append_method_text(method_part, r, options_text, numbers);
  record_(task, case_part, method_part, false);
  flush_();
  ++finished_;
}

// Tasks go out in batches, so that a worker costs the sweep a message and a write per batch,
// not per task: at most max_batch (a larger one slowed the fastest methods' sweep:
// docs/performance.md), and fewer as the end nears (a quarter of a fair share), so that no
// worker holds the last tasks while the others idle. A pool fed small runs (TaskCases::sent,
// the hunt's chunks of a few dozen cases) cuts each run into depth batches a worker from the
// start instead: the shrinking shares would cost a small run a dozen round trips to the
// workers, each a wake-up of two processes, for tasks of microseconds.
std::size_t WorkerPool::batch_size() const {
  if (cases_ == TaskCases::sent) {
    const std::size_t shares = batch_depth * workers_.size();
    return std::clamp<std::size_t>((tasks_.size() + shares - 1) / shares, 1, max_batch);
  }
  const std::size_t fair = (tasks_.size() - next_) / (4 * workers_.size());
  return std::clamp<std::size_t>(fair, 1, max_batch);
}

// Each worker holds batch_depth batches, so that the next one is already in its pipe when it
// ends one (with one, it would idle for the parent's read, record and answer after every
// batch). The suspects of a lost batch go out first, one at a time; then the batches a lost
// worker never started.
void WorkerPool::dispatch() {
  for (auto& w : workers_) {
    while (w.batches.size() < batch_depth) {
      Batch b;
      if (!suspects_.empty()) {
        b = {suspects_.front(), suspects_.front() + 1};
        suspects_.pop_front();
      } else if (!returned_.empty()) {
        b = returned_.front();
        returned_.pop_front();
      } else if (next_ < tasks_.size()) {
        b = {next_, std::min(next_ + batch_size(), tasks_.size())};
        next_ = b.end;
      } else {
        break;
      }
      if (!w.busy()) w.started = Clock::now();
      w.batches.push_back(b);
      // A failed write means the worker is gone: the poll sees its end and records the loss.
      (void)write_all(w.to, batch_message(b));
    }
  }
}

std::string WorkerPool::batch_message(const Batch& b) const {
  std::string message = fmt::format("{} {}\n", b.next, b.end - b.next);
  if (cases_ == TaskCases::sent) {
    for (std::size_t t = b.next; t < b.end; ++t) {
      message += sent_task_text(tasks_[t].method_index, grid_.cases[tasks_[t].case_index].problem);
    }
  }
  return message;
}

void WorkerPool::restart() {
  if (finished_ != next_ || !suspects_.empty() || !returned_.empty()) {
    throw std::logic_error("WorkerPool::restart with tasks unrecorded");
  }
  next_ = finished_ = 0;
  for (auto& w : workers_) w.text_case = SIZE_MAX;  // the indices name other cases now
}

// A worker died or hung with tasks of its running batch unreported. With one, that task is the
// culprit: recorded with the status and reason. With several, the culprit may be any of them
// (the lines of those before it may have been unwritten): each runs again alone, and the
// culprit then fails alone, exactly attributed; a hang costs its case_timeout_s twice. The
// batch waiting behind it never started (a worker writes a batch's last line before it reads
// the next): it goes out again whole.
void WorkerPool::lose(const Worker& w, Status status, const std::string& why) {
  const Batch& running = w.batches.front();
  if (running.end - running.next == 1) {
    record_lost(running.next, status, why);
  } else {
    for (std::size_t t = running.next; t < running.end; ++t) suspects_.push_back(t);
  }
  returned_.insert(returned_.end(), w.batches.begin() + 1, w.batches.end());
}

void WorkerPool::read_from(Worker& w) {
  const ssize_t r = ::read(w.from, read_buffer_.data(), read_buffer_.size());
  if (r < 0 && errno == EINTR) return;  // a signal, not a dead worker
  if (r <= 0) {
    replace_dead(w);
    return;
  }
  w.buffer.append(read_buffer_.data(), static_cast<std::size_t>(r));
  std::size_t start = 0, newline;
  while ((newline = w.buffer.find('\n', start)) != std::string::npos) {
    const std::size_t case_index = tasks_[w.batches.front().next].case_index;
    if (case_index != w.text_case) {  // a case's methods come one after another
      const GridCase& c = grid_.cases[case_index];
      w.case_text.clear();
      append_case_text(w.case_text, c.id(), c.problem);
      w.text_case = case_index;
    }
    record_(w.batches.front().next, w.case_text,
            std::string_view(w.buffer).substr(start + 1, newline - start - 1),
            w.buffer[start] == '1');
    start = newline + 1;
    ++finished_;
    if (++w.batches.front().next == w.batches.front().end) w.batches.pop_front();
  }
  if (start > 0) w.started = Clock::now();  // the next task's time starts now
  w.buffer.erase(0, start);
  flush_();
}

// End of file: the worker died. What it was doing is lost (lose), and another starts.
void WorkerPool::replace_dead(Worker& w) {
  int status = 0;
  close(w.to);
  close(w.from);
  w.to = w.from = -1;  // or the replacement's child would close its own new pipes
  while (waitpid(w.pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (w.busy()) {
    const std::string why = WIFSIGNALED(status)
                                ? fmt::format("worker died on signal {} ({})", WTERMSIG(status),
                                              strsignal(WTERMSIG(status)))
                                : fmt::format("worker exited with code {}", WEXITSTATUS(status));
    lose(w, Status::crashed, why);
  }
  w = spawn();
}

void WorkerPool::replace_hung(Worker& w) {
  stop_worker(w, true);
  lose(w, Status::timeout,
       fmt::format("no result within case_timeout_s = {} s; worker killed", grid_.case_timeout_s));
  w = spawn();
}

void WorkerPool::run(const volatile std::sig_atomic_t& stop) {
  const auto timeout = std::chrono::duration<double>(grid_.case_timeout_s);
  while (finished_ < tasks_.size() && !stop) {
    dispatch();
    std::vector<pollfd> fds;
    for (auto& w : workers_) fds.push_back({w.from, POLLIN, 0});
    const int ready = poll(fds.data(), fds.size(), 100);
    if (ready < 0 && errno != EINTR) throw std::runtime_error("poll failed");
    for (std::size_t i = 0; i < workers_.size(); ++i) {
      Worker& w = workers_[i];
      if (ready > 0 && (fds[i].revents & (POLLIN | POLLHUP | POLLERR))) {
        read_from(w);
      } else if (w.busy() && Clock::now() - w.started > timeout) {
        replace_hung(w);
      }
    }
  }
}

}  // namespace arcverify::detail
