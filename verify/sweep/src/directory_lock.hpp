#pragma once
// Internal to the sweep: one writer per output directory. Two sweeps into one --out (a nightly
// cron overlapping a manual --resume) would append beside each other; the second is refused,
// naming the first's pid. flock: the kernel releases it when the holder dies, even by kill -9.
#include <string>

namespace arcverify::detail {

class DirectoryLock {
 public:
  // Takes DIR/.arcverify.lock; throws InvalidInput naming the holder's pid when another process
  // holds it, std::runtime_error when the file cannot be opened.
  explicit DirectoryLock(const std::string& dir);
  ~DirectoryLock();
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace arcverify::detail
