#include "arcverify/verify/merge.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <unordered_map>

#include "arcverify/verify/grid.hpp"
#include "arcverify/verify/sweep.hpp"

namespace arcverify {

MergeSummary merge_sweeps(const std::vector<std::string>& dirs, const std::string& out_dir) {
  namespace fs = std::filesystem;
  if (dirs.empty()) throw InvalidInput("merge needs at least one sweep directory");
  std::vector<Json> manifests;
  for (const auto& d : dirs) manifests.push_back(read_json_file(d + "/manifest.json"));

  const std::string hash = manifests[0].at("grid").at("hash").get<std::string>();
  const int n = manifests[0].at("shard").at("n").get<int>();
  std::map<int, std::string> shard_dirs;
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    const Json& m = manifests[i];
    if (m.at("grid").at("hash").get<std::string>() != hash) {
      throw InvalidInput(fmt::format("mismatched grids: {} holds grid {}, {} holds grid {}",
                                     dirs[0], hash, dirs[i],
                                     m.at("grid").at("hash").get<std::string>()));
    }
    const int k = m.at("shard").at("k").get<int>();
    const int this_n = m.at("shard").at("n").get<int>();
    if (this_n != n) {
      throw InvalidInput(fmt::format("mismatched shard counts: {} is shard {}/{}, {} is of {}",
                                     dirs[i], k, this_n, dirs[0], n));
    }
    if (!m.value("complete", false)) {
      throw InvalidInput(
          fmt::format("{} (shard {}/{}) is incomplete: run it again with --resume", dirs[i], k, n));
    }
    if (!shard_dirs.emplace(k, dirs[i]).second) {
      throw InvalidInput(
          fmt::format("shard {}/{} given twice: {} and {}", k, n, shard_dirs[k], dirs[i]));
    }
  }
  std::string missing_shards;
  for (int k = 1; k <= n; ++k) {
    if (!shard_dirs.count(k))
      missing_shards += (missing_shards.empty() ? "" : ", ") + std::to_string(k);
  }
  if (!missing_shards.empty()) {
    throw InvalidInput(fmt::format("missing shards of {}: {}", n, missing_shards));
  }

  // The expected results, from the grid text every manifest carries.
  Grid grid = parse_grid(manifests[0].at("grid").at("text").get<std::string>(),
                         manifests[0].at("grid").at("source").get<std::string>());
  set_methods(grid, manifests[0].at("methods").get<std::vector<std::string>>());
  if (grid.hash != hash) {
    throw InvalidInput(fmt::format("{}: the grid text expands to {}, not the recorded {}", dirs[0],
                                   grid.hash, hash));
  }
  std::unordered_map<std::string, std::size_t> order;
  for (std::size_t c = 0; c < grid.cases.size(); ++c) {
    for (std::size_t m = 0; m < grid.methods.size(); ++m) {
      order[grid.cases[c].id() + '\x1f' + grid.methods[m]] = c * grid.methods.size() + m;
    }
  }
  std::vector<std::string> lines(order.size());
  std::vector<bool> seen(order.size(), false);
  for (const auto& d : dirs) {
    std::ifstream in(d + "/results.jsonl");
    std::string line;
    long long number = 0;
    while (std::getline(in, line)) {
      ++number;
      Json j;
      try {
        j = Json::parse(line);
      } catch (const std::exception&) {
        throw InvalidInput(fmt::format("{}/results.jsonl:{}: not a JSON line", d, number));
      }
      const std::string case_id = j.at("case_id").get<std::string>();
      const std::string method = j.at("method").get<std::string>();
      const auto it = order.find(case_id + '\x1f' + method);
      if (it == order.end()) {
        throw InvalidInput(fmt::format("{}/results.jsonl:{}: case {} method {} is not in the grid",
                                       d, number, case_id, method));
      }
      if (seen[it->second]) {
        throw InvalidInput(
            fmt::format("{}/results.jsonl:{}: duplicate result for case {} method {}", d, number,
                        case_id, method));
      }
      seen[it->second] = true;
      lines[it->second] = line;
    }
  }
  long long missing = 0;
  std::string example;
  for (const auto& [key, index] : order) {
    if (!seen[index]) {
      if (missing++ == 0)
        example = key.substr(0, key.find('\x1f')) + " " + key.substr(key.find('\x1f') + 1);
    }
  }
  if (missing > 0) {
    throw InvalidInput(fmt::format("missing {} results (for example case {})", missing, example));
  }

  fs::create_directories(out_dir);
  {
    std::ofstream out(out_dir + "/results.jsonl", std::ios::trunc);
    for (const auto& l : lines) out << l << '\n';
    if (!out) throw std::runtime_error("cannot write " + out_dir + "/results.jsonl");
  }
  Json merged = manifests[0];
  merged["shard"] = {{"k", 1}, {"n", 1}};
  Json from = Json::array();
  for (const auto& [k, d] : shard_dirs) {
    from.push_back({{"shard", fmt::format("{}/{}", k, n)},
                    {"dir", d},
                    {"host", manifests[0].at("host")},
                    {"start", nullptr}});
  }
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    for (auto& f : from) {
      if (f["dir"] == dirs[i]) {
        f["host"] = manifests[i].at("host");
        f["start"] = manifests[i].at("start");
        f["end"] = manifests[i].at("end");
      }
    }
  }
  merged["merged_from"] = from;
  merged["results"] = {{"lines", lines.size()}, {"expected", lines.size()}};
  write_json_atomically(out_dir + "/manifest.json", merged);
  return {n, static_cast<long long>(lines.size())};
}

}  // namespace arcverify
