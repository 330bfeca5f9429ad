#include "candidate_process.hpp"

#include "arcverify/candidates/candidate_protocol.hpp"

#include <fcntl.h>
#include <poll.h>
#include <pthread.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>
#include <string_view>
#include <thread>

namespace arcverify {
namespace {

constexpr std::size_t stderr_lines_kept = 5;

void close_fd(int& fd) {
  if (fd >= 0) close(fd);
  fd = -1;
}

// A pipe whose both ends close on exec: the child gets only what it dup2s onto 0-2.
void make_pipe(int fds[2]) {
  if (pipe2(fds, O_CLOEXEC) != 0)
    throw std::runtime_error(std::string("cannot create a pipe: ") + std::strerror(errno));
}

// What the child needs, made before fork(): after it, a child of a process with other threads
// may call only async-signal-safe functions (no allocation, no setenv), since another thread
// may have held the allocator's lock at the fork.
struct ExecPlan {
  explicit ExecPlan(const ProcessSetup& s) {
    for (const auto& a : s.argv) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    // The inherited environment with s.env set over it, as setenv would have left it.
    for (char** e = environ; *e; ++e) {
      const std::string_view entry(*e);
      const std::string_view key = entry.substr(0, entry.find('='));
      const bool replaced =
          std::any_of(s.env.begin(), s.env.end(), [&](const auto& kv) { return kv.first == key; });
      if (!replaced) env_text.emplace_back(entry);
    }
    for (const auto& [key, value] : s.env) env_text.push_back(key + "=" + value);
    for (auto& e : env_text) envp.push_back(e.data());
    envp.push_back(nullptr);
  }
  std::vector<char*> argv;
  std::vector<std::string> env_text;
  std::vector<char*> envp;
};

[[noreturn]] void exec_child(const ProcessSetup& s, ExecPlan& plan, pid_t parent, int in, int out,
                             int err, int report) {
  // A group of its own, so that stop() ends whatever it starts with it; and killed if the
  // process that started it dies first (a worker killed past its case timeout).
  setpgid(0, 0);
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != parent) _exit(127);
  dup2(in, 0);
  dup2(out, 1);
  dup2(err, 2);
  signal(SIGPIPE, SIG_DFL);
  sigset_t none;
  sigemptyset(&none);
  sigprocmask(SIG_SETMASK, &none, nullptr);
  if (!s.cwd.empty() && chdir(s.cwd.c_str()) != 0) {
    const int e = errno;
    (void)!write(report, &e, sizeof e);
    _exit(127);
  }
  environ = plan.envp.data();  // so that execvp looks argv[0] up on the candidate's PATH
  execvp(plan.argv[0], plan.argv.data());
  const int e = errno;
  (void)!write(report, &e, sizeof e);
  _exit(127);
}

}  // namespace

CandidateProcess::CandidateProcess(const ProcessSetup& s) {
  if (s.argv.empty()) throw std::runtime_error("an empty command");
  ExecPlan plan(s);
  int in[2], out[2], err[2], report[2];
  make_pipe(in);
  make_pipe(out);
  make_pipe(err);
  make_pipe(report);
  const pid_t parent = getpid();
  pid_ = fork();
  if (pid_ == 0) exec_child(s, plan, parent, in[0], out[1], err[1], report[1]);
  const int fork_errno = errno;
  if (pid_ > 0) setpgid(pid_, pid_);  // as the child does: whichever runs first, before any kill
  for (int fd : {in[0], out[1], err[1], report[1]}) close(fd);
  in_ = in[1];
  out_ = out[0];
  err_ = err[0];
  int child_errno = 0;
  const bool failed_exec =
      pid_ > 0 && read(report[0], &child_errno, sizeof child_errno) == sizeof child_errno;
  close(report[0]);
  if (pid_ < 0 || failed_exec) {
    const std::string why = std::strerror(pid_ < 0 ? fork_errno : child_errno);
    stop(0);
    throw std::runtime_error("cannot start '" + s.argv[0] + "'" +
                             (s.cwd.empty() ? "" : " in " + s.cwd) + ": " + why);
  }
  fcntl(err_, F_SETFL, fcntl(err_, F_GETFL) | O_NONBLOCK);
}

CandidateProcess::~CandidateProcess() {
  stop(0.2);  // EOF first: a well-behaved candidate exits by itself
}

bool CandidateProcess::write_line(const std::string& line) {
  const std::string text = line + "\n";
  // A candidate that has exited makes the write raise SIGPIPE, which would kill this process:
  // blocked for the write, and a pending one consumed, so that it is an EPIPE and nothing else
  // (the process's handlers stay as they were).
  sigset_t pipe_only, old;
  sigemptyset(&pipe_only);
  sigaddset(&pipe_only, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_only, &old);
  std::size_t done = 0;
  bool ok = true;
  while (done < text.size()) {
    const ssize_t n = write(in_, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      ok = false;
      break;
    }
    done += static_cast<std::size_t>(n);
  }
  if (!ok) {
    const timespec zero{0, 0};
    while (sigtimedwait(&pipe_only, nullptr, &zero) == SIGPIPE) {
    }
  }
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
  return ok;
}

void CandidateProcess::drain_stderr() {
  char buf[4096];
  for (;;) {
    const ssize_t n = read(err_, buf, sizeof buf);
    if (n <= 0) break;
    err_buffer_.append(buf, static_cast<std::size_t>(n));
  }
  for (std::size_t nl; (nl = err_buffer_.find('\n')) != std::string::npos;) {
    err_lines_.push_back(quoted_excerpt(err_buffer_.substr(0, nl)));
    err_buffer_.erase(0, nl + 1);
    if (err_lines_.size() > stderr_lines_kept) err_lines_.pop_front();
  }
  if (err_buffer_.size() > max_line_bytes) err_buffer_.erase(0, err_buffer_.size() - 200);
}

CandidateProcess::Read CandidateProcess::read_line(std::string& line, double timeout_s) {
  // Past a slice with nothing to read, it asks whether the process has exited: one that started
  // a child which inherited its stdout (so that no EOF comes) is then "exited", not a timeout.
  constexpr int exit_check_ms = 50;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  for (;;) {
    if (const std::size_t nl = out_buffer_.find('\n'); nl != std::string::npos) {
      line = out_buffer_.substr(0, nl);
      out_buffer_.erase(0, nl + 1);
      return Read::line;
    }
    if (out_buffer_.size() > max_line_bytes) {
      line = out_buffer_.substr(0, 200);
      out_buffer_.clear();
      return Read::too_long;
    }
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return Read::timeout;
    pollfd fds[2] = {{out_, POLLIN, 0}, {err_, POLLIN, 0}};
    const int wait_ms = static_cast<int>(std::min<long long>(left.count() + 1, exit_check_ms));
    const int ready = poll(fds, 2, wait_ms);
    if (ready < 0 && errno == EINTR) continue;
    if (ready == 0 && has_exited()) {
      if (read_available() == Chunk::data) continue;  // what it wrote before it exited
      drain_stderr();
      line = out_buffer_;
      return Read::eof;
    }
    if (fds[1].revents) drain_stderr();
    if (fds[0].revents & (POLLIN | POLLHUP)) {
      const Chunk chunk = read_chunk();
      if (chunk == Chunk::interrupted) continue;
      if (chunk == Chunk::closed) {
        drain_stderr();
        line = out_buffer_;
        return Read::eof;
      }
    }
  }
}

CandidateProcess::Chunk CandidateProcess::read_chunk() {
  char buf[65536];
  const ssize_t n = read(out_, buf, sizeof buf);
  if (n < 0 && errno == EINTR) return Chunk::interrupted;
  if (n <= 0) return Chunk::closed;
  out_buffer_.append(buf, static_cast<std::size_t>(n));
  return Chunk::data;
}

CandidateProcess::Chunk CandidateProcess::read_available() {
  Chunk last = Chunk::closed;
  for (;;) {
    pollfd fd{out_, POLLIN, 0};
    if (poll(&fd, 1, 0) <= 0 || !(fd.revents & (POLLIN | POLLHUP))) return last;
    const Chunk chunk = read_chunk();
    if (chunk == Chunk::closed) return last;
    if (chunk == Chunk::data) last = Chunk::data;
  }
}

bool CandidateProcess::has_exited() {
  if (exited_ || pid_ <= 0) return exited_;
  // WNOWAIT: it stays a zombie, unreaped, so that its process group keeps its id until stop()
  // has killed the group.
  siginfo_t info{};
  for (;;) {
    const int r = waitid(P_PID, static_cast<id_t>(pid_), &info, WEXITED | WNOHANG | WNOWAIT);
    if (r < 0 && errno == EINTR) continue;
    if (r == 0 && info.si_pid == pid_) {
      exited_ = true;
      exit_info_ = info;
    }
    return exited_;
  }
}

void CandidateProcess::reap() {
  if (reaped_ || pid_ <= 0) return;
  for (;;) {
    int status = 0;
    const pid_t r = waitpid(pid_, &status, 0);
    if (r < 0 && errno == EINTR) continue;
    reaped_ = true;
    return;
  }
}

std::string CandidateProcess::exit_description() {
  // Its stdout is closed or it wrote nothing more; give it a moment to exit before calling it
  // running.
  for (int i = 0; i < 50 && !has_exited(); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  if (!exited_) return "running, with its stdout closed";
  if (exit_info_.si_code == CLD_EXITED)
    return "exited with code " + std::to_string(exit_info_.si_status);
  if (exit_info_.si_code == CLD_KILLED || exit_info_.si_code == CLD_DUMPED) {
    const int sig = exit_info_.si_status;
    return "killed by signal " + std::to_string(sig) + " (" + strsignal(sig) + ")";
  }
  return "ended";
}

std::string CandidateProcess::stderr_tail() {
  drain_stderr();
  std::string out;
  for (const auto& l : err_lines_) out += (out.empty() ? "" : " | ") + l;
  if (!err_buffer_.empty()) out += (out.empty() ? "" : " | ") + quoted_excerpt(err_buffer_);
  return out;
}

bool CandidateProcess::abandon() {
  close_fd(in_);
  close_fd(out_);
  close_fd(err_);
  pid_ = -1;
  return true;
}

void CandidateProcess::stop(double grace_s) {
  close_fd(in_);
  if (pid_ > 0 && !reaped_) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(grace_s);
    while (!has_exited() && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    // The whole group, whether or not it has exited: what it started ends with it. Its zombie,
    // not yet reaped, keeps the group's id from being reused until then.
    kill(-pid_, SIGKILL);
    kill(pid_, SIGKILL);  // in case it left its group
    reap();
  }
  close_fd(out_);
  close_fd(err_);
}

}  // namespace arcverify
