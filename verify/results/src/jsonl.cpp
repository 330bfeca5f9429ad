#include "arcverify/results/jsonl.hpp"

#include <fmt/format.h>

#include <fstream>

#include "arcverify/solver/problem.hpp"

namespace arcverify {

JsonlScan scan_jsonl(const std::string& path, const JsonlLine& on_line) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InvalidInput(path + ": cannot be read");
  JsonlScan scan;
  std::string line;
  while (std::getline(in, line)) {
    if (in.eof()) {  // no newline after it: torn by a kill, or cut by a full disk
      scan.torn_tail = true;
      break;
    }
    const long long number = scan.lines + 1;
    try {
      if (line.empty()) throw std::invalid_argument("empty line");
      on_line(line, Json::parse(line), number);
    } catch (const std::exception& e) {
      throw InvalidInput(fmt::format("{}:{}: not a result line: {}", path, number, e.what()));
    }
    scan.lines = number;
    scan.complete_bytes += line.size() + 1;
  }
  return scan;
}

}  // namespace arcverify
