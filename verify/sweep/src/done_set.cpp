#include "done_set.hpp"

#include <filesystem>

#include "arcverify/results/jsonl.hpp"
#include "arcverify/results/result_line.hpp"

namespace arcverify::detail {

std::uint64_t task_key(const std::string& id, const std::string& method) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char ch : id + '\x1f' + method) {
    h ^= ch;
    h *= 1099511628211ull;
  }
  return h;
}

DoneSet load_done(const std::string& path) {
  DoneSet done;
  if (!std::filesystem::exists(path)) return done;
  const JsonlScan scan = scan_jsonl(path, [&](const std::string&, const Json& j, long long) {
    const ResultKey key = key_of_line(j);
    done.keys.insert(task_key(key.case_id, key.method));
  });
  done.lines = scan.lines;
  if (scan.torn_tail) std::filesystem::resize_file(path, scan.complete_bytes);
  return done;
}

}  // namespace arcverify::detail
