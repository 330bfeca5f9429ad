// A candidate's conversation: the hello, one request and response per case, and what each way
// of failing costs (docs/design.md §6). The messages themselves are candidate_protocol.hpp's.
#include <fmt/format.h>
#include <unistd.h>

#include <map>
#include <memory>

#include "arcverify/candidates/candidate_protocol.hpp"
#include "arcverify/candidates/candidate_session.hpp"
#include "candidate_process.hpp"

namespace arcverify {
namespace {

ProcessSetup setup_of(const CandidateSpec& spec) {
  return {spec.command, spec.env, spec.cwd};
}

// A message with the candidate's last stderr lines, if any.
std::string with_stderr(const std::string& message, CandidateProcess& p) {
  const std::string tail = p.stderr_tail();
  return tail.empty() ? message : message + "; stderr: " + tail;
}

struct Line {
  Status status = Status::ok;  // ok: `text` is a whole line
  std::string text;            // the line, or why there is none
};

// One line, or the way there was none.
Line read_one(CandidateProcess& p, double timeout_s, const std::string& waiting_for) {
  std::string line;
  const auto read = p.read_line(line, timeout_s);
  const std::string part = line.empty() ? "" : ": '" + quoted_excerpt(line) + "'";
  switch (read) {
    case CandidateProcess::Read::line:
      return {Status::ok, line};
    case CandidateProcess::Read::timeout:
      return {Status::timeout,
              with_stderr(fmt::format("no {} within {} s{}", waiting_for, timeout_s, part), p)};
    case CandidateProcess::Read::eof:
      return {Status::crashed,
              with_stderr("it " + p.exit_description() + " before its " + waiting_for + part, p)};
    case CandidateProcess::Read::too_long:
      return {Status::failed,
              with_stderr("a line past 1 MiB instead of its " + waiting_for + part, p)};
  }
  return {Status::failed, "unreadable"};
}

// The hello; throws std::runtime_error with the reason.
CandidateHello hello(CandidateProcess& p, const CandidateSpec& spec) {
  if (!p.write_line(candidate_hello_request()))
    throw std::runtime_error(with_stderr("it closed its stdin at once", p));
  const Line line = read_one(p, spec.hello_timeout_s, "hello");
  if (line.status != Status::ok) throw std::runtime_error(line.text);
  const JudgedHello h = judge_hello_line(line.text);
  if (!h.ok) throw std::runtime_error(with_stderr(h.problem, p));
  return {h.name, h.version};
}

// A process per candidate in this process. A worker forked from a process that had one must not
// use or kill its parent's: such an entry is dropped without touching it.
struct Session {
  pid_t owner = 0;
  std::unique_ptr<CandidateProcess> process;
};

std::map<std::string, Session>& sessions() {
  static std::map<std::string, Session> s;
  return s;
}

// Drops the entry of a process the parent of this forked process started, without touching it.
void drop_if_inherited(Session& s) {
  if (s.process && s.owner != getpid()) (void)s.process.release()->abandon();
}

CandidateProcess& running(const CandidateSpec& spec) {
  Session& s = sessions()[spec.name];
  drop_if_inherited(s);
  if (!s.process) {
    auto p = std::make_unique<CandidateProcess>(setup_of(spec));
    hello(*p, spec);
    s = {getpid(), std::move(p)};
  }
  return *s.process;
}

void restart_next_time(const CandidateSpec& spec) {
  sessions().erase(spec.name);  // stops it: stdin closed, then killed
}

MethodResult failed_case(Status status, const std::string& message) {
  MethodResult r;
  r.status = status;
  r.message = message;
  clear_numbers(r);
  return r;
}

}  // namespace

CandidateHello greet_candidate(const CandidateSpec& spec) {
  try {
    CandidateProcess p(setup_of(spec));
    const CandidateHello h = hello(p, spec);
    p.stop(spec.hello_timeout_s);
    return h;
  } catch (const std::runtime_error& e) {
    throw InvalidInput("candidate '" + spec.name + "' (" +
                       quoted_excerpt(spec.command.front(), 80) +
                       ") failed its hello: " + e.what());
  }
}

MethodResult run_candidate(const CandidateSpec& spec, const Problem& problem) {
  CandidateProcess* p = nullptr;
  try {
    p = &running(spec);
  } catch (const std::runtime_error& e) {
    restart_next_time(spec);
    return failed_case(Status::crashed, std::string("could not start or greet it: ") + e.what());
  }
  const std::string id = candidate_request_id(problem);
  if (!p->write_line(candidate_request(problem, id))) {
    const std::string m = with_stderr("it " + p->exit_description() + " before the request", *p);
    restart_next_time(spec);
    return failed_case(Status::crashed, m);
  }
  const Line line = read_one(*p, spec.case_timeout_s, "response");
  if (line.status != Status::ok) {
    restart_next_time(spec);
    return failed_case(line.status, line.text);
  }
  JudgedLine judged = judge_response_line(line.text, id, problem);
  if (judged.protocol_error) {
    judged.result.message = with_stderr(judged.result.message, *p);
    restart_next_time(spec);
  }
  return judged.result;
}

void stop_candidates() {
  for (auto& [name, s] : sessions()) drop_if_inherited(s);
  sessions().clear();  // each stopped: stdin closed, a short grace, its group killed
}

}  // namespace arcverify
