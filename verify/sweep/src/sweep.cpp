#include "arcverify/sweep/sweep.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string_view>

#include "arcverify/results/atomic_file.hpp"
#include "arcverify/results/output_directory.hpp"
#include "arcverify/sweep/manifest.hpp"
#include "directory_lock.hpp"
#include "done_set.hpp"
#include "progress.hpp"
#include "worker_pool.hpp"

namespace arcverify {
namespace {

namespace fs = std::filesystem;
using detail::Task;

volatile std::sig_atomic_t interrupted = 0;
void on_interrupt(int) {
  interrupted = 1;
}

// SIGINT and SIGTERM stop the sweep between results; SIGPIPE is ignored (a worker's pipe may
// close under a write), and so is SIGXFSZ (past a file size limit a write then fails with EFBIG,
// and the sweep stops naming the file, as on a full disk). The previous dispositions come back
// however the sweep ends.
class SignalScope {
 public:
  SignalScope() {
    interrupted = 0;
    struct sigaction action {};
    action.sa_handler = on_interrupt;
    sigaction(SIGINT, &action, &old_int_);
    sigaction(SIGTERM, &action, &old_term_);
    struct sigaction ignore {};
    ignore.sa_handler = SIG_IGN;
    sigaction(SIGPIPE, &ignore, &old_pipe_);
    sigaction(SIGXFSZ, &ignore, &old_xfsz_);
  }
  ~SignalScope() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
    sigaction(SIGPIPE, &old_pipe_, nullptr);
    sigaction(SIGXFSZ, &old_xfsz_, nullptr);
  }
  SignalScope(const SignalScope&) = delete;
  SignalScope& operator=(const SignalScope&) = delete;

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
  struct sigaction old_pipe_ {};
  struct sigaction old_xfsz_ {};
};

// results.jsonl, appended whole lines at a time: the lines of each read from a worker are
// gathered and written with one system call after it, so that a kill loses only what is in
// flight (stdio's 4 KiB buffer would cost a write every few lines, a system call each). Every
// write is checked: the first failure (a full disk) stops the sweep. On an
// exception's path the lines gathered are still written, as far as they go.
class ResultsFile {
 public:
  explicit ResultsFile(const std::string& path) : path_(path) {
    fd_ = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0666);
    if (fd_ < 0) throw std::runtime_error("cannot open " + path + ": " + std::strerror(errno));
  }
  ~ResultsFile() {
    if (fd_ < 0) return;
    (void)write_pending();
    ::close(fd_);
  }
  ResultsFile(const ResultsFile&) = delete;
  ResultsFile& operator=(const ResultsFile&) = delete;

  // A line, given in parts.
  void append(std::string_view first, std::string_view rest) {
    pending_ += first;
    pending_ += rest;
    pending_ += '\n';
  }
  // After each batch of lines from one read.
  void flush() {
    if (const int error = write_pending(); error != 0) {
      throw std::runtime_error("cannot write " + path_ + ": " + std::strerror(error));
    }
  }
  void close() {
    flush();
    const int failed = ::close(fd_);
    fd_ = -1;
    if (failed != 0)
      throw std::runtime_error("cannot close " + path_ + ": " + std::strerror(errno));
  }

 private:
  // 0, or the errno of the write that failed (what it wrote stays: a torn last line, which
  // a resume drops and runs again).
  int write_pending() {
    const int error = detail::write_all(fd_, pending_);
    pending_.clear();
    return error;
  }

  std::string path_;
  int fd_ = -1;
  std::string pending_;
};

// The manifest of this run: a new one, or the one being resumed (checked to be the same grid
// and shard), with the results already on disk in `done`.
Manifest open_run(const Grid& grid, const SweepOptions& options, detail::DoneSet& done) {
  const std::string results_path = options.out_dir + "/results.jsonl";
  const std::string manifest_path = options.out_dir + "/manifest.json";
  Manifest manifest;
  if (fs::exists(manifest_path) || fs::exists(results_path)) {
    if (!options.resume) {
      throw InvalidInput(options.out_dir +
                         " already holds a sweep: use --resume to complete it, or another --out");
    }
    if (!fs::exists(manifest_path)) {
      throw InvalidInput(options.out_dir + ": results.jsonl without manifest.json; cannot resume");
    }
    manifest = read_manifest(manifest_path);
    check_resumable(manifest, grid, options);
    done = detail::load_done(results_path);
    manifest.resumed.push_back(utc_now());
  } else {
    manifest = new_manifest(grid, options);
  }
  manifest.jobs = options.jobs;
  return manifest;
}

std::vector<Task> plan_tasks(const Grid& grid, const Shard& shard, const detail::DoneSet& done,
                             SweepSummary& summary) {
  std::vector<Task> tasks;
  for (std::size_t i = 0; i < grid.cases.size(); ++i) {
    if (!in_shard(i, shard)) continue;
    // The case's id only to look it up for a resume: made for every task of a fresh sweep,
    // the ids had cost the fastest methods' sweep a twentieth of its wall.
    const std::string id = done.keys.empty() ? std::string() : grid.cases[i].id();
    for (std::size_t m = 0; m < grid.methods.size(); ++m) {
      ++summary.expected;
      if (!done.keys.empty() && done.keys.count(detail::task_key(id, grid.methods[m]))) {
        ++summary.skipped;
        continue;
      }
      tasks.push_back({static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(m)});
    }
  }
  return tasks;
}

void announce(const Grid& grid, const SweepOptions& options, std::size_t to_run,
              const SweepSummary& summary, int jobs) {
  std::fprintf(stderr,
               "sweep: grid %s (%s), %zu cases x %zu methods, shard %d/%d: %zu to run, %lld "
               "already done; jobs %d; out %s\n",
               grid.source.c_str(), grid.hash.c_str(), grid.cases.size(), grid.methods.size(),
               options.shard.k, options.shard.n, to_run, summary.skipped, jobs,
               options.out_dir.c_str());
}

}  // namespace

int default_jobs() {
  const long cores = sysconf(_SC_NPROCESSORS_ONLN);
  return cores > 0 ? static_cast<int>(cores) : 1;
}

void check_jobs(int jobs) {
  if (jobs < 1 || jobs > limits::jobs_max) {
    throw InvalidInput("--jobs must be in [1, " + std::to_string(limits::jobs_max) + "], got " +
                       std::to_string(jobs));
  }
}

SweepSummary run_sweep(const Grid& grid, const SweepOptions& options) {
  check_jobs(options.jobs);
  const auto start = std::chrono::steady_clock::now();
  const SignalScope signals;
  make_output_directory(options.out_dir);
  const detail::DirectoryLock lock(options.out_dir);
  const std::string manifest_path = options.out_dir + "/manifest.json";
  detail::DoneSet done;
  Manifest manifest = open_run(grid, options, done);
  SweepSummary summary;
  const std::vector<Task> tasks = plan_tasks(grid, options.shard, done, summary);
  write_manifest(manifest_path, manifest);

  ResultsFile results(options.out_dir + "/results.jsonl");
  const int jobs = std::min<int>(options.jobs, std::max<std::size_t>(tasks.size(), 1));
  Progress progress(static_cast<long long>(tasks.size()), options.progress);
  if (options.progress) announce(grid, options, tasks.size(), summary, jobs);
  {
    detail::WorkerPool pool(
        grid, tasks, jobs,
        [&](std::size_t, std::string_view case_part, std::string_view method_part, bool ok) {
          results.append(case_part, method_part);
          ++summary.written;
          if (!ok) ++summary.not_ok;
          progress.step(!ok);
        },
        [&] {
          results.flush();
          progress.tick();
        });
    pool.run(interrupted);
    pool.shutdown(interrupted != 0);
    results.close();
    progress.finish();
  }
  summary.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (interrupted) {
    throw Interrupted(fmt::format("interrupted after {} of {} results; `--resume` completes {}",
                                  summary.written, tasks.size(), options.out_dir));
  }
  manifest.end = utc_now();
  manifest.complete = true;
  manifest.results = Manifest::ResultCount{done.lines + summary.written, summary.expected};
  write_manifest(manifest_path, manifest);
  return summary;
}

}  // namespace arcverify
