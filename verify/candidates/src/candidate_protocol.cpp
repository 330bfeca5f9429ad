#include "arcverify/candidates/candidate_protocol.hpp"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "arcverify/results/method_result.hpp"

namespace arcverify {
namespace {

using Json = nlohmann::json;

// The length of the valid UTF-8 sequence at text[i] (1 to 4), or 0 when it is not one: the
// ranges of the Unicode standard's table 3-7 (no overlong forms, no surrogates, nothing past
// U+10FFFF), which is what nlohmann's dump accepts.
std::size_t utf8_length(const std::string& text, std::size_t i) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char lead = b(i);
  if (lead < 0x80) return 1;
  std::size_t n = 0;
  unsigned char lo = 0x80, hi = 0xbf;  // the allowed range of the second byte
  if (lead >= 0xc2 && lead <= 0xdf) {
    n = 2;
  } else if (lead >= 0xe0 && lead <= 0xef) {
    n = 3;
    if (lead == 0xe0) lo = 0xa0;
    if (lead == 0xed) hi = 0x9f;
  } else if (lead >= 0xf0 && lead <= 0xf4) {
    n = 4;
    if (lead == 0xf0) lo = 0x90;
    if (lead == 0xf4) hi = 0x8f;
  } else {
    return 0;
  }
  if (i + n > text.size() || b(i + 1) < lo || b(i + 1) > hi) return 0;
  for (std::size_t k = 2; k < n; ++k)
    if ((b(i + k) & 0xc0) != 0x80) return 0;
  return n;
}

std::string text_of(const Json& j, const char* key) {
  if (!j.contains(key)) return "";
  return j[key].is_string() ? j[key].get<std::string>() : j[key].dump();
}

bool finite_number(const Json& j, const char* key) {
  return j.contains(key) && j[key].is_number() && std::isfinite(j[key].get<double>());
}

JudgedLine failure(Status status, const std::string& message, bool protocol_error) {
  JudgedLine out;
  out.result.status = status;
  out.result.message = message;
  clear_numbers(out.result);
  out.protocol_error = protocol_error;
  return out;
}

// A line parsed as a JSON object, or nothing (invalid UTF-8 or JSON is not an object either).
std::optional<Json> object_of(const std::string& line) {
  Json j = Json::parse(line, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return std::nullopt;
  return j;
}

}  // namespace

std::string quoted_excerpt(const std::string& text, std::size_t limit) {
  std::string out;
  std::size_t i = 0;
  for (std::size_t chars = 0; i < text.size() && chars < limit; ++chars) {
    const std::size_t n = utf8_length(text, i);
    const auto ch = static_cast<unsigned char>(text[i]);
    if (n == 0) {
      out += '?';
      ++i;
    } else if (n == 1) {
      out += ch < 0x20 || ch == 0x7f ? ' ' : text[i];
      ++i;
    } else {
      out.append(text, i, n);
      i += n;
    }
  }
  return i < text.size() ? out + "…" : out;
}

std::string candidate_request_id(const Problem& p) {
  return fmt::format("n{}_tf{}_phi{}_c{}", p.n, p.tf, p.phi, p.c);
}

std::string candidate_request(const Problem& p, const std::string& id) {
  return Json{{"id", id}, {"n", p.n}, {"tf", p.tf}, {"phi", p.phi}, {"c", p.c}}.dump();
}

std::string candidate_hello_request() {
  return Json{{"hello", candidate_protocol_version}}.dump();
}

JudgedHello judge_hello_line(const std::string& line) {
  JudgedHello h;
  const auto j = object_of(line);
  if (!j) {
    h.problem = "not a JSON object instead of its hello: '" + quoted_excerpt(line) + "'";
  } else if (!j->contains("name") || !(*j)["name"].is_string()) {
    h.problem = "a hello without a \"name\" string: '" + quoted_excerpt(line) + "'";
  } else {
    h.ok = true;
    h.name = quoted_excerpt((*j)["name"].get<std::string>());
    h.version = quoted_excerpt(text_of(*j, "version"));
  }
  return h;
}

JudgedLine judge_response_line(const std::string& line, const std::string& id,
                               const Problem& problem) {
  const auto j = object_of(line);
  std::string quoted = "'";  // built in steps: g++ 12 warns (-Wrestrict) on "'" + string + "'"
  quoted += quoted_excerpt(line);
  quoted += '\'';
  if (!j)
    return failure(Status::failed, "not a JSON object instead of its response: " + quoted, true);
  if (text_of(*j, "id") != id) {
    return failure(Status::failed,
                   "answered id '" + quoted_excerpt(text_of(*j, "id"), 80) + "' to request '" + id +
                       "': " + quoted,
                   true);
  }
  const std::string status = j->contains("status") ? text_of(*j, "status") : "ok";
  if (status == "failed")
    return failure(Status::failed,
                   "the candidate failed: " + quoted_excerpt(text_of(*j, "message")), false);
  if (status != "ok" || !finite_number(*j, "lambda1") || !finite_number(*j, "lambda2")) {
    return failure(Status::failed,
                   "not a response (status ok or failed, finite lambda1 and lambda2): " + quoted,
                   true);
  }
  JudgedLine out;
  MethodResult& r = out.result;
  r.status = Status::ok;
  r.lambda1 = (*j)["lambda1"].get<double>();
  r.lambda2 = (*j)["lambda2"].get<double>();
  fill_derived(problem, r);
  if (j->contains("s_max"))
    r.claimed_s_max = (*j)["s_max"].is_number() ? (*j)["s_max"].get<double>() : NAN;
  r.message = quoted_excerpt(text_of(*j, "message"));
  return out;
}

}  // namespace arcverify
