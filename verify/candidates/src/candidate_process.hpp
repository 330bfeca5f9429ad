#pragma once
// One external candidate's process (docs/design.md §6): started with pipes on stdin, stdout and
// stderr, no shell, in a process group of its own; lines written to it, lines read from it with
// a deadline (an exit ends the wait at once, even when a child it started holds its stdout); its
// last stderr lines kept for the message of a failure. When stopped or destroyed its whole group
// is killed and it is reaped: nothing it started outlives it.
#include <sys/types.h>
#include <sys/wait.h>

#include <deque>
#include <string>
#include <utility>
#include <vector>

namespace arcverify {

struct ProcessSetup {
  std::vector<std::string> argv;                         // argv[0] looked up on PATH
  std::vector<std::pair<std::string, std::string>> env;  // added to the inherited environment
  std::string cwd;                                       // empty: inherited
};

class CandidateProcess {
 public:
  enum class Read {
    line,     // a whole line (without its newline)
    eof,      // the process closed stdout or exited (or crashed)
    timeout,  // no whole line before the deadline
    too_long  // a line past max_line_bytes
  };
  static constexpr std::size_t max_line_bytes = 1 << 20;

  // Starts it; throws std::runtime_error when it cannot be started (no such program, bad cwd).
  explicit CandidateProcess(const ProcessSetup& setup);
  ~CandidateProcess();
  CandidateProcess(const CandidateProcess&) = delete;
  CandidateProcess& operator=(const CandidateProcess&) = delete;

  // False when the process has gone (its stdin is closed).
  bool write_line(const std::string& line);
  Read read_line(std::string& line, double timeout_s);
  // "exited with code 3", "killed by signal 11 (Segmentation fault)", or "running".
  std::string exit_description();
  // Its last stderr lines, each cut to 200 characters, joined by " | ".
  std::string stderr_tail();
  // Closes stdin (EOF: the protocol's "stop"), waits up to grace_s for it to exit, then kills its
  // process group (what it started, whether or not it has exited) and reaps it.
  void stop(double grace_s = 1.0);
  // In a forked child that inherited this object: closes its descriptors here, and neither
  // signals nor waits for the process (it is the parent's). The object may then be leaked.
  bool abandon();

 private:
  enum class Chunk { data, closed, interrupted };
  Chunk read_chunk();      // one read of stdout into the buffer
  Chunk read_available();  // every byte stdout holds now, without waiting: data if any came
  void drain_stderr();
  bool has_exited();  // without reaping it
  void reap();

  pid_t pid_ = -1;
  int in_ = -1, out_ = -1, err_ = -1;
  std::string out_buffer_, err_buffer_;
  std::deque<std::string> err_lines_;
  siginfo_t exit_info_{};
  bool exited_ = false, reaped_ = false;
};

}  // namespace arcverify
