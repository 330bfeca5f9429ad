// libFuzzer target: a line a candidate prints (docs/design.md §6), judged as the response to a
// request and as a hello. Nothing it prints may throw, and every message and name it leads to must
// be valid UTF-8 (the result is written as JSON: nlohmann's dump throws on anything else).
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "arcverify/candidates/candidate_protocol.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string line(reinterpret_cast<const char*>(data), size);
  const arcverify::Problem problem{4, 5.0, 1.0, 1.0};
  const auto id = arcverify::candidate_request_id(problem);
  const auto judged = arcverify::judge_response_line(line, id, problem);
  (void)nlohmann::json(judged.result.message).dump();
  const auto hello = arcverify::judge_hello_line(line);
  (void)nlohmann::json({hello.name, hello.version, hello.problem}).dump();
  return 0;
}
