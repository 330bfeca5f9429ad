#pragma once
// A directory of the bundle room's own making, removed with everything in it when its holder
// goes (a refused bundle, a failed reproduction, the sorted runs of a comparison leave nothing),
// unless it was kept (renamed into place).
#include <stdlib.h>

#include <filesystem>
#include <optional>
#include <string>
#include <system_error>

namespace arcverify::bundle {

class ScratchDirectory {
 public:
  // A new directory PREFIX-XXXXXX (mkdtemp); none when it cannot be made (the caller says why).
  static std::optional<ScratchDirectory> beside(const std::string& prefix) {
    std::string pattern = prefix + "-XXXXXX";
    if (mkdtemp(pattern.data()) == nullptr) return std::nullopt;
    return ScratchDirectory(pattern);
  }
  // `path` itself, emptied first (an earlier holder killed before its removal left it).
  static ScratchDirectory fresh(const std::string& path) {
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
    return ScratchDirectory(path);
  }
  ~ScratchDirectory() {
    std::error_code ignored;
    if (!path_.empty()) std::filesystem::remove_all(path_, ignored);
  }
  ScratchDirectory(ScratchDirectory&& other) noexcept : path_(std::move(other.path_)) {
    other.path_.clear();
  }
  ScratchDirectory(const ScratchDirectory&) = delete;
  ScratchDirectory& operator=(const ScratchDirectory&) = delete;
  ScratchDirectory& operator=(ScratchDirectory&&) = delete;

  const std::string& path() const { return path_; }
  // Renamed to `to` and no longer removed.
  void keep_as(const std::string& to) {
    std::filesystem::rename(path_, to);
    path_.clear();
  }

 private:
  explicit ScratchDirectory(std::string path) : path_(std::move(path)) {}
  std::string path_;
};

}  // namespace arcverify::bundle
