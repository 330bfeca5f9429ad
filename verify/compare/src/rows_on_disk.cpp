#include "arcverify/compare/rows_on_disk.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <type_traits>

#include "arcverify/solver/problem.hpp"

namespace arcverify {
namespace {

// Records are [u32 length][fields], little-endian as the machine that wrote them: the file never
// outlives the process.
class Encoder {
 public:
  explicit Encoder(std::string& out) : out_(out) {}

  template <typename T>
  void pod(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out_.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void pod(const std::pair<double, double>& v) {
    pod(v.first);
    pod(v.second);
  }
  void text(const std::string& s) {
    pod(static_cast<std::uint32_t>(s.size()));
    out_.append(s);
  }
  template <typename T>
  void optional(const std::optional<T>& v) {
    pod(static_cast<std::uint8_t>(v.has_value()));
    if (v) pod(*v);
  }
  void options(const Options& options) {
    pod(static_cast<std::uint32_t>(options.size()));
    for (const auto& [key, value] : options) {
      text(key);
      pod(static_cast<std::uint8_t>(value.index()));
      if (const auto* i = std::get_if<long long>(&value)) pod(*i);
      if (const auto* d = std::get_if<double>(&value)) pod(*d);
      if (const auto* s = std::get_if<std::string>(&value)) text(*s);
    }
  }

 private:
  std::string& out_;
};

class Decoder {
 public:
  Decoder(const char* at, std::size_t size) : at_(at), end_(at + size) {}

  template <typename T>
  void pod(T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    take(sizeof v);
    std::memcpy(&v, at_ - sizeof v, sizeof v);
  }
  void pod(std::pair<double, double>& v) {
    pod(v.first);
    pod(v.second);
  }
  void text(std::string& s) {
    std::uint32_t size = 0;
    pod(size);
    take(size);
    s.assign(at_ - size, size);
  }
  template <typename T>
  void optional(std::optional<T>& v) {
    std::uint8_t present = 0;
    pod(present);
    v.reset();
    if (present) pod(v.emplace());
  }
  void options(Options& options) {
    std::uint32_t count = 0;
    pod(count);
    options.resize(count);
    for (auto& [key, value] : options) {
      text(key);
      std::uint8_t index = 0;
      pod(index);
      if (index == 0) pod(value.emplace<long long>());
      if (index == 1) pod(value.emplace<double>());
      if (index == 2) text(value.emplace<std::string>());
    }
  }

 private:
  void take(std::size_t n) {
    if (static_cast<std::size_t>(end_ - at_) < n) {
      throw std::logic_error("rows on disk: a record shorter than its fields");
    }
    at_ += n;
  }
  const char* at_;
  const char* end_;
};

// The one field list, for both directions.
template <typename Codec, typename Row>
void fields(Codec& c, Row& row, RowErrors& e) {
  c.text(row.case_id);
  c.pod(row.problem);
  auto& r = row.result;
  c.text(r.method);
  c.pod(r.status);
  c.text(r.message);
  for (auto* v : {&r.lambda1, &r.lambda2, &r.s_max}) c.pod(*v);
  c.pod(r.active_bound);
  for (auto* v : {&r.max_accel_ratio, &r.max_accel_at, &r.end_velocity}) c.pod(*v);
  c.pod(r.iterations);
  c.pod(r.evaluations);
  c.pod(r.wall_time_s);
  c.options(r.options);
  c.optional(r.lambda2_interval);
  c.optional(r.proved);
  c.optional(r.example_s_max);
  c.optional(r.exchange_rounds);
  c.optional(r.node_count);
  c.optional(r.s_bracket);
  c.optional(r.claimed_s_max);
  c.pod(e);
}

constexpr std::size_t write_chunk = 1 << 20;

}  // namespace

RowsOnDisk::RowsOnDisk() {
  std::error_code error;
  directory_ = std::filesystem::temp_directory_path(error).string();
  if (error) {
    const char* tmpdir = std::getenv("TMPDIR");
    throw InvalidInput(fmt::format(
        "no temporary directory for the report's rows: TMPDIR = {} is not a directory (set "
        "TMPDIR to a writable directory)",
        tmpdir ? tmpdir : "(unset)"));
  }
  std::string name = directory_ + "/arcverify-rows-XXXXXX";
  fd_ = mkstemp(name.data());
  if (fd_ < 0) {
    throw std::runtime_error(
        fmt::format("cannot make a temporary file in {} for the report's "
                    "rows: {} (set TMPDIR to a writable directory)",
                    directory_, std::strerror(errno)));
  }
  unlink(name.c_str());
}

RowsOnDisk::~RowsOnDisk() {
  if (fd_ >= 0) close(fd_);
}

void RowsOnDisk::append(const ResultRow& row, const RowErrors& errors) {
  const std::size_t start = pending_.size();
  pending_.append(sizeof(std::uint32_t), '\0');
  Encoder encoder(pending_);
  RowErrors e = errors;
  fields(encoder, row, e);
  const auto length = static_cast<std::uint32_t>(pending_.size() - start - sizeof(std::uint32_t));
  std::memcpy(pending_.data() + start, &length, sizeof length);
  ++rows_;
  if (pending_.size() >= write_chunk) write_out();
}

void RowsOnDisk::flush() {
  write_out();
}

void RowsOnDisk::write_at(const char* data, std::size_t size, std::uint64_t offset) const {
  for (std::size_t done = 0; done < size;) {
    const ssize_t n = pwrite(fd_, data + done, size - done, static_cast<off_t>(offset + done));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      throw std::runtime_error(
          fmt::format("cannot write the report's rows to a temporary file in {}: {} (free "
                      "space there, or set TMPDIR)",
                      directory_, n < 0 ? std::strerror(errno) : "no space written"));
    }
    done += static_cast<std::size_t>(n);
  }
}

void RowsOnDisk::write_out() {
  write_at(pending_.data(), pending_.size(), written_);
  written_ += pending_.size();
  pending_.clear();
}

void RowsOnDisk::rewrite_errors(std::uint64_t record_end, const RowErrors& errors) {
  // The errors are each record's last field (fields()), stored as their bytes.
  write_at(reinterpret_cast<const char*>(&errors), sizeof errors, record_end - sizeof errors);
}

RowsOnDisk::Reader::Reader(const RowsOnDisk& rows) : on_disk_(&rows) {}

// At least `need` bytes from at_ in the buffer, or false at the end of the written file.
bool RowsOnDisk::Reader::fill(std::size_t need) {
  if (buffer_.size() - at_ >= need) return true;
  buffer_.erase(0, at_);
  offset_ += at_;
  at_ = 0;
  const std::size_t keep = buffer_.size();
  const std::size_t want = std::max(need, write_chunk);
  buffer_.resize(keep + want);
  std::size_t got = 0;
  while (got < want) {
    const ssize_t n = pread(on_disk_->fd_, buffer_.data() + keep + got, want - got,
                            static_cast<off_t>(offset_ + keep + got));
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      throw std::runtime_error(
          fmt::format("cannot read the report's temporary rows back: {}", std::strerror(errno)));
    }
    if (n == 0) break;
    got += static_cast<std::size_t>(n);
  }
  buffer_.resize(keep + got);
  return buffer_.size() >= need;
}

bool RowsOnDisk::Reader::next(ComparedRow& out) {
  std::uint32_t length = 0;
  if (!fill(sizeof length)) return false;
  std::memcpy(&length, buffer_.data() + at_, sizeof length);
  if (!fill(sizeof length + length)) {
    throw std::logic_error("rows on disk: a record cut short");
  }
  Decoder decoder(buffer_.data() + at_ + sizeof length, length);
  fields(decoder, static_cast<ResultRow&>(out), out.errors);
  at_ += sizeof length + length;
  return true;
}

}  // namespace arcverify
