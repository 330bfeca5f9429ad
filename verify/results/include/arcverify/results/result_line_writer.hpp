#pragma once
// The result line (result_line.hpp) written straight to text, for the sweep's workers: the same
// JSON as result_line(...).dump() (the same keys in the same order, the same values), without
// building a Json document first, which cost the fastest methods more than the methods themselves.
#include <array>
#include <cstdint>
#include <string>

#include "arcverify/results/method_result.hpp"
#include "arcverify/solver/problem.hpp"

namespace arcverify {

// Appends the line (no newline) to out.
void append_result_line(std::string& out, const std::string& case_id, const Problem& problem,
                        const MethodResult& result);

// The same line in two parts, for writers of several methods' lines of one case (the sweep's
// parent keeps and copies the case's part, {"case_id":...,"case":{...}; its workers write the
// method's, from ,"method": to the closing brace). A line's options object is the same for
// every result of a method in a sweep, so OptionsText keeps its text and renders it again
// only when the options differ from the last ones.
void append_case_text(std::string& out, const std::string& case_id, const Problem& problem);
class OptionsText {
 public:
  const std::string& of(const Options& options);

 private:
  Options options_;
  std::string text_;
  bool valid_ = false;
};
// The text of the numbers written lately, by their bits, for a writer of many lines: the
// methods of one case give many of the same numbers (closed_form's and certified's lambda1,
// lambda2 and s_max agree to the last bit; certified's interval ends at its lambda2; 1.0 is
// everywhere), and a number's shortest digits (Ryu) are a large share of a worker's own time.
// 64 slots, each number in the one its bits hash to (how many it finds, and the alternatives
// tried: docs/performance.md).
class NumberText {
 public:
  static constexpr std::size_t longest = 24;  // "-2.2250738585072014e-308"
  // Appends v as append_result_line writes it.
  void append(std::string& out, double v);
  // Writes it at `to`, at most `longest` characters, and returns the end of what it wrote.
  char* write(char* to, double v);

 private:
  struct Slot {
    std::uint64_t bits = 0;  // 0 (the number +0.0, which has its own text) marks an empty slot
    std::uint8_t size = 0;
    char text[longest];
  };
  std::array<Slot, 64> slots_{};
};
void append_method_text(std::string& out, const MethodResult& result, OptionsText& options_text,
                        NumberText& numbers);

}  // namespace arcverify
