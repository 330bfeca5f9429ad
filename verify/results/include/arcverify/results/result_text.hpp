#pragma once
// One line of results.jsonl written straight to text, for the sweep's workers: the same JSON as
// result_line(...).dump() (the same keys in the same order, the same values), without building
// a Json document first, which cost the fastest methods more than the methods themselves.
#include <string>

#include "arcverify/solver/problem.hpp"
#include "arcverify/solver/result.hpp"

namespace arcverify {

// Appends the line (no newline) to out.
void append_result_text(std::string& out, const std::string& case_id, const Problem& problem,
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
void append_method_text(std::string& out, const MethodResult& result, OptionsText& options_text);

}  // namespace arcverify
