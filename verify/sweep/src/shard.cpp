#include "arcverify/sweep/shard.hpp"

#include <sstream>
#include <vector>

#include "arcverify/solver/problem.hpp"

namespace arcverify {

Shard parse_shard(const std::string& text) {
  Shard s;
  char slash = 0;
  std::istringstream in(text);
  if (!(in >> s.k >> slash >> s.n) || slash != '/' || !in.eof() || s.n < 1 || s.k < 1 ||
      s.k > s.n || s.n > limits::shards_max) {
    throw InvalidInput("--shard must be K/N with 1 <= K <= N <= " +
                       std::to_string(limits::shards_max) + ", got '" + text + "'");
  }
  return s;
}

namespace {

struct Engine {
  const char* variable;  // the index
  int base;              // the index of the first task
  const char* count;     // the variable with the count, or nullptr: --shard-count
};
constexpr Engine engines[] = {{"SLURM_ARRAY_TASK_ID", 1, "SLURM_ARRAY_TASK_COUNT"},
                              {"JOB_COMPLETION_INDEX", 0, nullptr},
                              {"HTCONDOR_PROCESS", 0, nullptr}};

int whole_number(const std::string& what, const std::string& text) {
  std::size_t used = 0;
  long long v = -1;
  try {
    v = std::stoll(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (text.empty() || used != text.size() || v < 0 || v > limits::shards_max)
    throw InvalidInput("--shard auto: " + what + "='" + text +
                       "': must be a whole number from 0 to " + std::to_string(limits::shards_max));
  return static_cast<int>(v);
}

}  // namespace

std::string shard_from_environment(int shard_count, const Environment& environment) {
  std::vector<const Engine*> set;
  for (const auto& e : engines)
    if (const char* v = environment(e.variable); v && *v) set.push_back(&e);
  if (set.empty())
    throw InvalidInput(
        "--shard auto: no job engine's index in the environment (SLURM_ARRAY_TASK_ID, "
        "JOB_COMPLETION_INDEX, HTCONDOR_PROCESS); give --shard K/N");
  if (set.size() > 1)
    throw InvalidInput(std::string("--shard auto: both ") + set[0]->variable + " and " +
                       set[1]->variable + " are set; give --shard K/N");
  const Engine& e = *set[0];
  const int k = whole_number(e.variable, environment(e.variable)) - e.base + 1;
  int n = shard_count;
  if (e.count) {
    const char* c = environment(e.count);
    if (!c || !*c)
      throw InvalidInput(std::string("--shard auto: ") + e.variable + " is set but " + e.count +
                         " is not");
    n = whole_number(e.count, c);
    if (shard_count > 0 && shard_count != n)
      throw InvalidInput("--shard-count " + std::to_string(shard_count) + ": " + e.count +
                         " says " + std::to_string(n));
  } else if (shard_count < 1) {
    throw InvalidInput(std::string("--shard auto: ") + e.variable +
                       " is set; --shard-count N (the number of tasks) is required with it");
  }
  const std::string shard = std::to_string(k) + "/" + std::to_string(n);
  if (k < 1 || k > n)
    throw InvalidInput(std::string("--shard auto: ") + e.variable + "=" + environment(e.variable) +
                       " gives shard " + shard + ", outside 1.." + std::to_string(n));
  return shard;
}

bool in_shard(std::size_t case_index, const Shard& shard) {
  return static_cast<int>(case_index % static_cast<std::size_t>(shard.n)) + 1 == shard.k;
}

}  // namespace arcverify
