#include "directory_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "arcverify/solver/problem.hpp"

namespace arcverify::detail {

DirectoryLock::DirectoryLock(const std::string& dir) {
  const std::string path = dir + "/.arcverify.lock";
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error("cannot open " + path + ": " + std::strerror(errno));
  if (flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    char holder[32] = {};
    const ssize_t got = pread(fd_, holder, sizeof holder - 1, 0);
    ::close(fd_);
    fd_ = -1;
    throw InvalidInput(dir + " is being written by another sweep (pid " +
                       (got > 0 ? std::string(holder, static_cast<std::size_t>(got)) : "unknown") +
                       "): wait for it to finish, or use another --out");
  }
  const std::string pid = std::to_string(getpid());
  if (ftruncate(fd_, 0) != 0 || pwrite(fd_, pid.data(), pid.size(), 0) < 0) {
    // The lock holds without the pid in it; a refused sweep then says "pid unknown".
  }
}

DirectoryLock::~DirectoryLock() {
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace arcverify::detail
