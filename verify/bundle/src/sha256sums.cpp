#include "arcverify/bundle/sha256sums.hpp"

#include <fmt/format.h>
#include <openssl/evp.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <sstream>

#include "arcverify/solver/problem.hpp"

namespace arcverify::bundle {
namespace {

namespace fs = std::filesystem;

using DigestContext = std::unique_ptr<EVP_MD_CTX, decltype(&EVP_MD_CTX_free)>;

bool is_hex_digest(const std::string& text) {
  return text.size() == 64 && text.find_first_not_of("0123456789abcdef") == std::string::npos;
}

}  // namespace

std::string sha256_of_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InvalidInput(path + ": cannot be read");
  DigestContext ctx(EVP_MD_CTX_new(), &EVP_MD_CTX_free);
  if (!ctx || EVP_DigestInit_ex(ctx.get(), EVP_sha256(), nullptr) != 1) {
    throw std::runtime_error("OpenSSL: cannot start a SHA-256 digest");
  }
  std::array<char, 1 << 16> buffer{};
  while (in) {
    in.read(buffer.data(), buffer.size());
    if (in.gcount() > 0 &&
        EVP_DigestUpdate(ctx.get(), buffer.data(), static_cast<std::size_t>(in.gcount())) != 1) {
      throw std::runtime_error("OpenSSL: SHA-256 digest failed");
    }
  }
  if (in.bad()) throw InvalidInput(path + ": read failed");
  std::array<unsigned char, EVP_MAX_MD_SIZE> digest{};
  unsigned int size = 0;
  if (EVP_DigestFinal_ex(ctx.get(), digest.data(), &size) != 1) {
    throw std::runtime_error("OpenSSL: SHA-256 digest failed");
  }
  std::string hex;
  for (unsigned int i = 0; i < size; ++i) hex += fmt::format("{:02x}", digest[i]);
  return hex;
}

std::string sha256sum_line(const std::string& path, const std::string& name) {
  return sha256_of_file(path) + "  " + name + "\n";
}

void check_sha256sums(const std::string& dir) {
  const std::string sums_path = dir + "/SHA256SUMS";
  std::ifstream in(sums_path);
  if (!in) throw InvalidInput("SHA256SUMS: missing from the bundle");
  std::set<std::string> listed{"SHA256SUMS"};
  std::string line;
  for (long long number = 1; std::getline(in, line); ++number) {
    // sha256sum writes "DIGEST  NAME" (text mode) or "DIGEST *NAME" (binary mode).
    const std::string digest = line.substr(0, 64);
    if (!is_hex_digest(digest) || line.size() < 67 || line[64] != ' ' ||
        (line[65] != ' ' && line[65] != '*')) {
      throw InvalidInput(fmt::format("SHA256SUMS:{}: not \"<64 hex digits>  <file>\"", number));
    }
    const std::string name = line.substr(66);
    if (name.find("..") != std::string::npos || name.front() == '/') {
      throw InvalidInput(fmt::format("SHA256SUMS:{}: {}: a path outside the bundle", number, name));
    }
    if (!fs::is_regular_file(dir + "/" + name)) {
      throw InvalidInput(name + ": listed in SHA256SUMS but missing from the bundle");
    }
    if (sha256_of_file(dir + "/" + name) != digest) {
      throw InvalidInput(name + ": its SHA-256 differs from SHA256SUMS (the file was changed)");
    }
    listed.insert(name);
  }
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (entry.is_directory()) continue;
    const std::string name = fs::relative(entry.path(), dir).generic_string();
    if (!listed.count(name)) {
      throw InvalidInput(name + ": in the bundle but not in SHA256SUMS (a file was added)");
    }
  }
}

}  // namespace arcverify::bundle
