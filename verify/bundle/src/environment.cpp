#include "arcverify/bundle/environment.hpp"

#include <dlfcn.h>
#include <fmt/format.h>
#include <gnu/libc-version.h>
#include <sys/utsname.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace arcverify::bundle {
namespace {

// The first "key : value" of /proc/cpuinfo for each key asked.
std::map<std::string, std::string> cpuinfo(const std::set<std::string>& keys) {
  std::map<std::string, std::string> found;
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line) && found.size() < keys.size()) {
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    std::string key = line.substr(0, colon);
    key.erase(key.find_last_not_of(" \t") + 1);
    if (!keys.count(key) || found.count(key)) continue;
    const auto start = line.find_first_not_of(' ', colon + 1);
    found[key] = start == std::string::npos ? "" : line.substr(start);
  }
  return found;
}

Json cpu_json() {
  auto info = cpuinfo({"model name", "flags", "vendor_id"});
  return {{"model", info.count("model name") ? info["model name"] : "unknown"},
          {"vendor", info.count("vendor_id") ? info["vendor_id"] : "unknown"},
          {"cores_online", sysconf(_SC_NPROCESSORS_ONLN)},
          {"flags", info.count("flags") ? info["flags"] : ""}};
}

// What this translation unit was compiled for; every target of the tree gets the same global
// flags (CMAKE_CXX_FLAGS and the house options), so these are the features of every result.
Json vector_features_json() {
  Json f = Json::object();
#ifdef __SSE2__
  f["sse2"] = true;
#else
  f["sse2"] = false;
#endif
#ifdef __SSE4_2__
  f["sse4_2"] = true;
#else
  f["sse4_2"] = false;
#endif
#ifdef __AVX__
  f["avx"] = true;
#else
  f["avx"] = false;
#endif
#ifdef __AVX2__
  f["avx2"] = true;
#else
  f["avx2"] = false;
#endif
#ifdef __AVX512F__
  f["avx512f"] = true;
#else
  f["avx512f"] = false;
#endif
#ifdef __FMA__
  f["fma"] = true;
#else
  f["fma"] = false;
#endif
#ifdef __FAST_MATH__
  f["fast_math"] = true;
#else
  f["fast_math"] = false;
#endif
  const std::string house = ARCVERIFY_HOUSE_OPTIONS;
  f["fp_contract"] = house.find("-ffp-contract=off") != std::string::npos ? "off" : "default";
  return f;
}

Json build_json() {
  return {{"type", ARCVERIFY_BUILD_TYPE},
          {"compiler", ARCVERIFY_CXX_COMPILER},
          {"cxx_flags", ARCVERIFY_CXX_FLAGS},
          {"cxx_flags_of_type", ARCVERIFY_CXX_FLAGS_OF_TYPE},
          {"house_options", ARCVERIFY_HOUSE_OPTIONS},
          {"vector_features", vector_features_json()}};
}

// libm is glibc's: its version is glibc's, its file the one `exp` resolves to here.
Json libc_json() {
  Dl_info info{};
  double (*exp_function)(double) = &::exp;
  const bool found = dladdr(reinterpret_cast<void*>(exp_function), &info) != 0 && info.dli_fname;
  std::error_code error;
  const std::string libm =
      found ? std::filesystem::canonical(info.dli_fname, error).string() : "unknown";
  return {{"glibc", gnu_get_libc_version()},
          {"glibc_release", gnu_get_libc_release()},
          {"libm", error ? std::string(info.dli_fname) : libm}};
}

Json kernel_json() {
  struct utsname u {};
  if (uname(&u) != 0) return {{"sysname", "unknown"}};
  return {{"sysname", u.sysname},
          {"release", u.release},
          {"version", u.version},
          {"machine", u.machine}};
}

std::string unquoted(std::string v) {
  if (v.size() >= 2 && (v.front() == '"' || v.front() == '\'') && v.back() == v.front()) {
    v = v.substr(1, v.size() - 2);
  }
  return v;
}

Json os_json() {
  Json os = Json::object();
  std::ifstream in("/etc/os-release");
  std::string line;
  while (std::getline(in, line)) {
    const auto eq = line.find('=');
    if (eq == std::string::npos) continue;
    const std::string key = line.substr(0, eq);
    if (key == "PRETTY_NAME" || key == "ID" || key == "VERSION_ID") {
      os[key == "PRETTY_NAME" ? "name"
         : key == "ID"        ? "id"
                              : "version_id"] = unquoted(line.substr(eq + 1));
    }
  }
  if (os.empty()) os["name"] = "unknown (no /etc/os-release)";
  return os;
}

std::string host_name() {
  char buffer[256] = {};
  gethostname(buffer, sizeof buffer - 1);
  return buffer;
}

std::string leaf_text(const Json& j) {
  return j.is_string() ? j.get<std::string>() : j.dump();
}

void flatten(const Json& j, const std::string& prefix,
             std::vector<std::pair<std::string, Json>>& out) {
  if (j.is_object() && !j.empty()) {
    for (const auto& [key, value] : j.items()) {
      flatten(value, prefix.empty() ? key : prefix + "." + key, out);
    }
  } else {
    out.emplace_back(prefix, j);
  }
}

std::set<std::string> words(const std::string& text) {
  std::istringstream in(text);
  std::set<std::string> out;
  for (std::string w; in >> w;) out.insert(w);
  return out;
}

// Each side's flags that the other lacks.
std::pair<std::string, std::string> flag_difference(const std::string& recorded,
                                                    const std::string& here) {
  const auto a = words(recorded), b = words(here);
  std::string only_a, only_b;
  for (const auto& w : a) {
    if (!b.count(w)) only_a += (only_a.empty() ? "" : " ") + w;
  }
  for (const auto& w : b) {
    if (!a.count(w)) only_b += (only_b.empty() ? "" : " ") + w;
  }
  return {only_a.empty() ? "(no flag of its own)" : "only recorded: " + only_a,
          only_b.empty() ? "(no flag of its own)" : "only here: " + only_b};
}

}  // namespace

Json environment_json(const std::vector<std::pair<std::string, std::string>>& versions) {
  Json recorded = Json::object();
  for (const auto& [library, version] : versions) recorded[library] = version;
  return {{"host", host_name()},   {"versions", recorded}, {"cpu", cpu_json()},
          {"build", build_json()}, {"libc", libc_json()},  {"kernel", kernel_json()},
          {"os", os_json()}};
}

std::vector<EnvironmentDifference> environment_differences(const Json& recorded, const Json& here) {
  std::vector<std::pair<std::string, Json>> a, b;
  flatten(recorded, "", a);
  flatten(here, "", b);
  std::map<std::string, Json> b_by_key(b.begin(), b.end());
  std::vector<EnvironmentDifference> out;
  for (const auto& [key, value] : a) {
    const auto it = b_by_key.find(key);
    if (it == b_by_key.end()) {
      out.push_back({key, leaf_text(value), "-"});
      continue;
    }
    if (it->second != value) {
      if (key == "cpu.flags" && value.is_string() && it->second.is_string()) {
        const auto [r, h] =
            flag_difference(value.get<std::string>(), it->second.get<std::string>());
        out.push_back({key, r, h});
      } else {
        out.push_back({key, leaf_text(value), leaf_text(it->second)});
      }
    }
    b_by_key.erase(it);
  }
  for (const auto& [key, value] : b) {
    if (b_by_key.count(key)) out.push_back({key, "-", leaf_text(value)});
  }
  return out;
}

}  // namespace arcverify::bundle
