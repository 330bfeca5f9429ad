#include "arcverify/sweep/merge.hpp"
#include "arcverify/results/output_directory.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <map>
#include <unordered_map>

#include "arcverify/results/atomic_file.hpp"
#include "arcverify/results/jsonl.hpp"
#include "arcverify/results/result_line.hpp"
#include "arcverify/sweep/grid.hpp"
#include "arcverify/sweep/manifest.hpp"

namespace arcverify {
namespace {

// Every shard of one grid, once, each complete: shard number -> directory.
std::map<int, std::string> check_shards(const std::vector<std::string>& dirs,
                                        const std::vector<Manifest>& manifests) {
  const std::string hash = manifests[0].grid.hash;
  const int n = manifests[0].shard.n;
  std::map<int, std::string> shard_dirs;
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    const Manifest& m = manifests[i];
    if (m.grid.hash != hash) {
      throw InvalidInput(fmt::format("mismatched grids: {} holds grid {}, {} holds grid {}",
                                     dirs[0], hash, dirs[i], m.grid.hash));
    }
    const int k = m.shard.k;
    const int this_n = m.shard.n;
    if (this_n != n) {
      throw InvalidInput(fmt::format("mismatched shard counts: {} is shard {}/{}, {} is of {}",
                                     dirs[i], k, this_n, dirs[0], n));
    }
    if (!m.complete) {
      throw InvalidInput(
          fmt::format("{} (shard {}/{}) is incomplete: run it again with --resume", dirs[i], k, n));
    }
    if (!shard_dirs.emplace(k, dirs[i]).second) {
      throw InvalidInput(
          fmt::format("shard {}/{} given twice: {} and {}", k, n, shard_dirs[k], dirs[i]));
    }
  }
  std::string missing;
  for (int k = 1; k <= n; ++k) {
    if (!shard_dirs.count(k)) missing += (missing.empty() ? "" : ", ") + std::to_string(k);
  }
  if (!missing.empty()) throw InvalidInput(fmt::format("missing shards of {}: {}", n, missing));
  return shard_dirs;
}

// (case id, method) -> position in expansion order, in the grid every manifest records.
std::unordered_map<std::string, std::size_t> expected_results(const Grid& grid) {
  std::unordered_map<std::string, std::size_t> order;
  for (std::size_t c = 0; c < grid.cases.size(); ++c) {
    for (std::size_t m = 0; m < grid.methods.size(); ++m) {
      order[grid.cases[c].id() + '\x1f' + grid.methods[m]] = c * grid.methods.size() + m;
    }
  }
  return order;
}

// Every shard's lines in expansion order; refuses a result outside the grid, a duplicate or a
// gap.
std::vector<std::string> collect_lines(const std::vector<std::string>& dirs,
                                       const std::unordered_map<std::string, std::size_t>& order) {
  std::vector<std::string> lines(order.size());
  std::vector<bool> seen(order.size(), false);
  for (const auto& d : dirs) {
    scan_jsonl(d + "/results.jsonl", [&](const std::string& text, const Json& j, long long) {
      const auto [case_id, method] = key_of_line(j);
      const auto it = order.find(case_id + '\x1f' + method);
      if (it == order.end()) {
        throw InvalidInput(fmt::format("case {} method {} is not in the grid", case_id, method));
      }
      if (seen[it->second]) {
        throw InvalidInput(fmt::format("duplicate result for case {} method {}", case_id, method));
      }
      seen[it->second] = true;
      lines[it->second] = text;
    });
  }
  long long missing = 0;
  std::string example;
  for (const auto& [key, index] : order) {
    if (!seen[index] && missing++ == 0) {
      example = key.substr(0, key.find('\x1f')) + " " + key.substr(key.find('\x1f') + 1);
    }
  }
  if (missing > 0) {
    throw InvalidInput(fmt::format("missing {} results (for example case {})", missing, example));
  }
  return lines;
}

Manifest merged_manifest(const std::vector<std::string>& dirs,
                         const std::vector<Manifest>& manifests,
                         const std::map<int, std::string>& shard_dirs, std::size_t lines) {
  const int n = manifests[0].shard.n;
  Manifest merged = manifests[0];
  merged.shard = {1, 1};
  std::vector<Manifest::MergedShard> from;
  for (const auto& [k, d] : shard_dirs) {
    for (std::size_t i = 0; i < dirs.size(); ++i) {
      if (dirs[i] != d) continue;
      from.push_back(
          {fmt::format("{}/{}", k, n), d, manifests[i].host, manifests[i].start, manifests[i].end});
      break;
    }
  }
  merged.merged_from = from;
  const auto count = static_cast<long long>(lines);
  merged.results = Manifest::ResultCount{count, count};
  return merged;
}

}  // namespace

MergeSummary merge_sweeps(const std::vector<std::string>& dirs, const std::string& out_dir) {
  if (dirs.empty()) throw InvalidInput("merge needs at least one sweep directory");
  std::vector<Manifest> manifests;
  for (const auto& d : dirs) manifests.push_back(read_manifest(d + "/manifest.json"));
  const auto shard_dirs = check_shards(dirs, manifests);
  const auto lines = collect_lines(dirs, expected_results(recorded_grid(manifests[0], dirs[0])));

  make_output_directory(out_dir);
  std::string text;
  for (const auto& l : lines) text += l + '\n';
  write_text_atomically(out_dir + "/results.jsonl", text);
  write_manifest(out_dir + "/manifest.json",
                 merged_manifest(dirs, manifests, shard_dirs, lines.size()));
  return {manifests[0].shard.n, static_cast<long long>(lines.size())};
}

}  // namespace arcverify
