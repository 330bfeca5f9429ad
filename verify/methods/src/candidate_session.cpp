// A candidate's conversation: the hello, one request and response per case, and what each way
// of failing costs (DESIGN §8).
#include <fmt/format.h>
#include <unistd.h>

#include <cmath>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>

#include "arcverify/methods/candidate.hpp"
#include "arcverify/solver/derived.hpp"
#include "candidate_process.hpp"

namespace arcverify {
namespace {

using Json = nlohmann::json;

ProcessSetup setup_of(const CandidateSpec& spec) {
  return {spec.command, spec.env, spec.cwd};
}

// What a message says of a failure: what happened, the line quoted, the stderr tail.
std::string failure(const std::string& what, const std::string& line, CandidateProcess& p) {
  std::string m = what;
  if (!line.empty()) m += ": '" + quoted_excerpt(line) + "'";
  const std::string tail = p.stderr_tail();
  if (!tail.empty()) m += "; stderr: " + tail;
  return m;
}

struct Outcome {
  Status status = Status::ok;
  std::string message;
  Json response;  // when status is ok
};

// Reads one JSON object line; anything else is the failure it is.
Outcome read_object(CandidateProcess& p, double timeout_s, const std::string& waiting_for) {
  std::string line;
  switch (p.read_line(line, timeout_s)) {
    case CandidateProcess::Read::timeout:
      return {Status::timeout,
              failure(fmt::format("no {} within {} s", waiting_for, timeout_s), line, p),
              {}};
    case CandidateProcess::Read::eof:
      return {Status::crashed,
              failure("it " + p.exit_description() + " before its " + waiting_for, line, p),
              {}};
    case CandidateProcess::Read::too_long:
      return {
          Status::failed, failure("a line past 1 MiB instead of its " + waiting_for, line, p), {}};
    case CandidateProcess::Read::line:
      break;
  }
  Json j = Json::parse(line, nullptr, false);
  if (j.is_discarded() || !j.is_object())
    return {
        Status::failed, failure("not a JSON object instead of its " + waiting_for, line, p), {}};
  return {Status::ok, "", std::move(j)};
}

std::string text_of(const Json& j, const char* key) {
  if (!j.contains(key)) return "";
  return j[key].is_string() ? j[key].get<std::string>() : j[key].dump();
}

// The hello; throws std::runtime_error with the reason.
CandidateHello hello(CandidateProcess& p, const CandidateSpec& spec) {
  if (!p.write_line(Json{{"hello", candidate_protocol_version}}.dump()))
    throw std::runtime_error(failure("it closed its stdin at once", "", p));
  const Outcome o = read_object(p, spec.case_timeout_s, "hello");
  if (o.status != Status::ok) throw std::runtime_error(o.message);
  if (!o.response.contains("name") || !o.response["name"].is_string())
    throw std::runtime_error(failure("a hello without a \"name\" string", o.response.dump(), p));
  return {quoted_excerpt(o.response["name"].get<std::string>()),
          quoted_excerpt(text_of(o.response, "version"))};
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

CandidateProcess& running(const CandidateSpec& spec) {
  Session& s = sessions()[spec.name];
  if (s.process && s.owner != getpid()) (void)s.process.release()->abandon();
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

std::string request_id(const Problem& p) {
  return fmt::format("n{}_tf{}_phi{}_c{}", p.n, p.tf, p.phi, p.c);
}

Json request(const Problem& p, const std::string& id) {
  return {{"id", id}, {"n", p.n}, {"tf", p.tf}, {"phi", p.phi}, {"c", p.c}};
}

bool finite_number(const Json& j, const char* key) {
  return j.contains(key) && j[key].is_number() && std::isfinite(j[key].get<double>());
}

// The response judged: ok with coefficients, the candidate's own failure, or a protocol error.
MethodResult judge(const Json& response, const std::string& id, const Problem& problem,
                   CandidateProcess& p, bool& protocol_error) {
  MethodResult r;
  const std::string line = response.dump();
  protocol_error = true;
  if (text_of(response, "id") != id) {
    r.message = failure(
        "answered id '" + quoted_excerpt(text_of(response, "id"), 80) + "' to request '" + id + "'",
        line, p);
    return r;
  }
  const std::string status = response.contains("status") ? text_of(response, "status") : "ok";
  if (status == "failed") {
    protocol_error = false;
    r.message = "the candidate failed: " + quoted_excerpt(text_of(response, "message"));
    return r;
  }
  if (status != "ok" || !finite_number(response, "lambda1") ||
      !finite_number(response, "lambda2")) {
    r.message =
        failure("not a response (status ok or failed, finite lambda1 and lambda2)", line, p);
    return r;
  }
  protocol_error = false;
  r.status = Status::ok;
  r.lambda1 = response["lambda1"].get<double>();
  r.lambda2 = response["lambda2"].get<double>();
  fill_derived(problem, r);
  if (response.contains("s_max")) {
    r.claimed_s_max = response["s_max"].is_number() ? response["s_max"].get<double>() : NAN;
  }
  r.message = quoted_excerpt(text_of(response, "message"));
  return r;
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
    p.stop(spec.case_timeout_s);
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
  const std::string id = request_id(problem);
  if (!p->write_line(request(problem, id).dump())) {
    const std::string m = failure("it " + p->exit_description() + " before the request", "", *p);
    restart_next_time(spec);
    return failed_case(Status::crashed, m);
  }
  const Outcome o = read_object(*p, spec.case_timeout_s, "response");
  if (o.status != Status::ok) {
    restart_next_time(spec);
    return failed_case(o.status, o.message);
  }
  bool protocol_error = false;
  MethodResult r = judge(o.response, id, problem, *p, protocol_error);
  if (protocol_error) restart_next_time(spec);
  if (r.status != Status::ok) clear_numbers(r);
  return r;
}

}  // namespace arcverify
