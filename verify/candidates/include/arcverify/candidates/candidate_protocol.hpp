#pragma once
// The candidate protocol (docs/design.md §6), version 1: JSON lines on stdin and stdout,
//   arcverify -> {"hello": 1}                 candidate -> {"name": "...", "version": "..."}
//   arcverify -> {"id": "n4_tf5_phi1_c1", "n": 4, "tf": 5, "phi": 1, "c": 1}
//   candidate -> {"id": "...", "lambda1": ..., "lambda2": ...}  optional "s_max", "status"
//                ("ok" or "failed") and "message"
//   EOF on its stdin: it exits.
// A candidate is a method (role subject, closed_form's tolerance): arcverify judges its
// coefficients itself (certified max |a|/Phi, v(t_f), s_max recomputed; a claimed s_max that
// disagrees is a `claim` flag).
// Here its messages, with no process: the request for a case, and a line a candidate printed
// judged as a hello or as the response to a request. Pure functions of their input, so that every
// line a candidate can print is fuzzed (tests/fuzz/fuzz_candidate) without starting one.
#include <string>

#include "arcverify/results/method_result.hpp"
#include "arcverify/solver/problem.hpp"

namespace arcverify {

inline constexpr int candidate_protocol_version = 1;

// "n4_tf5_phi1_c1": the request's id, from the case's values (shortest round-trip digits).
std::string candidate_request_id(const Problem& problem);
// {"id": ..., "n": ..., "tf": ..., "phi": ..., "c": ...}
std::string candidate_request(const Problem& problem, const std::string& id);
std::string candidate_hello_request();

struct JudgedLine {
  MethodResult result;          // status ok with every derived number, or the failure
  bool protocol_error = false;  // not a response to this request: restart the candidate
};

// A response line to the request `id` for `problem`: ok (coefficients judged, a claimed s_max
// kept), the candidate's own failure, or a protocol error (not JSON, not an object, another id,
// no finite lambda1 and lambda2, a status other than ok or failed). Never throws; the message
// quotes at most 200 characters of the line, as valid UTF-8 without control characters.
JudgedLine judge_response_line(const std::string& line, const std::string& id,
                               const Problem& problem);

struct JudgedHello {
  bool ok = false;
  std::string name, version;  // cut and cleaned like messages
  std::string problem;        // why not ok
};
JudgedHello judge_hello_line(const std::string& line);

// The text cut to `limit` characters with "…" when cut, invalid UTF-8 as '?', control
// characters as spaces: what a message may quote of what a candidate printed.
std::string quoted_excerpt(const std::string& text, std::size_t limit = 200);

}  // namespace arcverify
