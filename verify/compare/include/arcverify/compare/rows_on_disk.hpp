#pragma once
// The comparison's rows, waiting on disk between its passes: a temporary binary file written
// once, its errors rewritten in place by the judging pass, and read as often as the report
// needs, so that memory does not grow with the number of results. Each
// record is one row and its errors, every field exactly (doubles bit for bit), about 0.5 KB;
// the file is unlinked as soon as it is made, so a killed report leaves nothing behind.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "arcverify/results/result_line.hpp"

namespace arcverify {

// Per (case, method): the errors against the reference (NaN where undefined).
struct RowErrors {
  double s_max_rel = 0.0;
  double lambda1_rel = 0.0;
  double lambda2_rel = 0.0;
  double violation = 0.0;         // certified max |a|/phi - 1
  double end_velocity_rel = 0.0;  // |v(t_f)| t_f / |s_max(reference)|
  int flags = 0;
  int new_flags = 0;
};

struct ComparedRow : ResultRow {
  RowErrors errors;
};

class RowsOnDisk {
 public:
  // In std::filesystem::temp_directory_path() (TMPDIR); throws InvalidInput naming the
  // directory when it cannot be made there.
  RowsOnDisk();
  ~RowsOnDisk();
  RowsOnDisk(const RowsOnDisk&) = delete;
  RowsOnDisk& operator=(const RowsOnDisk&) = delete;

  // Throws std::runtime_error when the disk refuses the write (full, quota).
  void append(const ResultRow& row, const RowErrors& errors = {});
  // Everything appended becomes readable; readers made before see it too.
  void flush();
  // Replaces the errors of the record that ends at `record_end` (Reader::record_end), in place:
  // the comparison judges the rows it stored without writing them again.
  void rewrite_errors(std::uint64_t record_end, const RowErrors& errors);
  std::size_t size() const { return rows_; }

  // Reads the rows in the order they were appended, independently of other readers.
  class Reader {
   public:
    explicit Reader(const RowsOnDisk& rows);
    // False at the end.
    bool next(ComparedRow& out);
    // Where the record last read ends in the file.
    std::uint64_t record_end() const { return offset_ + at_; }

   private:
    bool fill(std::size_t need);
    const RowsOnDisk* on_disk_;
    std::uint64_t offset_ = 0;  // of buffer_[0] in the file
    std::string buffer_;
    std::size_t at_ = 0;
  };

 private:
  // Throws std::runtime_error naming the directory when the disk refuses.
  void write_at(const char* data, std::size_t size, std::uint64_t offset) const;
  void write_out();
  int fd_ = -1;
  std::string directory_;
  std::string pending_;
  std::uint64_t written_ = 0;
  std::size_t rows_ = 0;
};

}  // namespace arcverify
