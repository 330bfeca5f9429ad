#include "candidate_verdicts.hpp"

#include <fmt/format.h>

#include <map>

namespace arcverify::reports {

std::vector<CandidateVerdict> candidate_verdicts(const Comparison& cmp, const Manifest& manifest) {
  std::vector<CandidateVerdict> out;
  for (const auto& c : manifest.candidates) {
    CandidateVerdict v;
    v.name = c.name;
    const auto hello = c.hello.value_or(Manifest::RecordedCandidate::Hello{});
    v.says = hello.name + " " + hello.version;
    for (const auto& word : c.command) {
      if (!v.command.empty()) v.command += ' ';
      v.command += word;
    }
    const auto summary = cmp.methods.find(v.name);
    v.results = summary == cmp.methods.end() ? 0 : summary->second.results;
    std::map<std::string, long long> by_kind;
    for (const auto& f : cmp.flags) {
      if (f.method != v.name || f.known()) continue;
      ++by_kind[std::string(check_name(f.kind))];
      ++v.new_flags;
    }
    if (v.new_flags == 0) {
      v.verdict = fmt::format("PASS: {} results, no new flags", v.results);
    } else {
      std::string kinds;
      for (const auto& [kind, n] : by_kind) {
        if (!kinds.empty()) kinds += ", ";
        kinds += fmt::format("{} {}", kind, n);
      }
      v.verdict =
          fmt::format("FAIL: {} new flags in {} results ({})", v.new_flags, v.results, kinds);
    }
    out.push_back(std::move(v));
  }
  return out;
}

}  // namespace arcverify::reports
