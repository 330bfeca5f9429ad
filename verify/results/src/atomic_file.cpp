#include "arcverify/results/atomic_file.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "arcverify/solver/problem.hpp"

namespace arcverify {

void write_text_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  bool written = false;
  {
    std::ofstream out(tmp, std::ios::trunc | std::ios::binary);
    out << text;
    out.flush();
    written = static_cast<bool>(out);
  }
  std::error_code error;
  if (written) std::filesystem::rename(tmp, path, error);
  if (!written || error) {
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot write " + path + (error ? ": " + error.message() : ""));
  }
}

void write_json_atomically(const std::string& path, const Json& j) {
  write_text_atomically(path, j.dump(2) + "\n");
}

Json read_json_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InvalidInput(path + ": cannot be read");
  try {
    return Json::parse(in);
  } catch (const std::exception& e) {
    throw InvalidInput(path + ": not valid JSON: " + e.what());
  }
}

}  // namespace arcverify
