#include "candidate_process.hpp"

#include "arcverify/methods/candidate_protocol.hpp"

#include <fcntl.h>
#include <poll.h>
#include <pthread.h>
#include <signal.h>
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

[[noreturn]] void exec_child(const ProcessSetup& s, ExecPlan& plan, int in, int out, int err,
                             int report) {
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
  pid_ = fork();
  if (pid_ == 0) exec_child(s, plan, in[0], out[1], err[1], report[1]);
  const int fork_errno = errno;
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
    const int ready = poll(fds, 2, static_cast<int>(left.count()) + 1);
    if (ready < 0 && errno == EINTR) continue;
    if (fds[1].revents) drain_stderr();
    if (fds[0].revents & (POLLIN | POLLHUP)) {
      char buf[65536];
      const ssize_t n = read(out_, buf, sizeof buf);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        drain_stderr();
        line = out_buffer_;
        return Read::eof;
      }
      out_buffer_.append(buf, static_cast<std::size_t>(n));
    }
  }
}

void CandidateProcess::reap(bool block) {
  if (reaped_ || pid_ <= 0) return;
  for (;;) {
    const pid_t r = waitpid(pid_, &wait_status_, block ? 0 : WNOHANG);
    if (r < 0 && errno == EINTR) continue;
    reaped_ = r == pid_ || r < 0;
    return;
  }
}

std::string CandidateProcess::exit_description() {
  reap(false);
  if (!reaped_) {
    // Its stdout is closed; give it a moment to exit before calling it running.
    for (int i = 0; i < 50 && !reaped_; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      reap(false);
    }
  }
  if (!reaped_) return "running, with its stdout closed";
  if (WIFEXITED(wait_status_))
    return "exited with code " + std::to_string(WEXITSTATUS(wait_status_));
  if (WIFSIGNALED(wait_status_)) {
    const int sig = WTERMSIG(wait_status_);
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
    reap(false);
    while (!reaped_ && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      reap(false);
    }
    if (!reaped_) {
      kill(pid_, SIGKILL);
      reap(true);
    }
  }
  close_fd(out_);
  close_fd(err_);
}

}  // namespace arcverify
