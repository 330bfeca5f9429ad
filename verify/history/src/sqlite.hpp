#pragma once
// A thin value type over SQLite's C handles, in the manner of NLopt's C++ header: one owner per
// handle, every error code turned into an exception naming the file and SQLite's message.
#include <sqlite3.h>

#include <optional>
#include <string>

namespace arcverify::history {

class Database {
 public:
  // Opens or creates PATH; throws std::runtime_error when SQLite cannot.
  explicit Database(const std::string& path);
  ~Database();
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  sqlite3* handle() const { return db_; }
  const std::string& path() const { return path_; }
  // Runs one or more statements with no result rows.
  void exec(const std::string& sql);
  [[noreturn]] void fail(const std::string& what) const;

 private:
  sqlite3* db_ = nullptr;
  std::string path_;
};

class Statement {
 public:
  Statement(Database& db, const std::string& sql);
  ~Statement();
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  // Parameters are numbered from 1, as in SQLite.
  Statement& bind(int i, const std::string& v);
  Statement& bind(int i, long long v);
  Statement& bind(int i, std::optional<double> v);  // nullopt binds NULL
  // True while a row is available; false when done.
  bool step();
  void run() { step(); }
  std::string text(int column) const;
  long long integer(int column) const;
  std::optional<double> real(int column) const;  // NULL gives nullopt
  bool is_null(int column) const;

 private:
  Database& db_;
  sqlite3_stmt* stmt_ = nullptr;
};

// BEGIN IMMEDIATE ... COMMIT: the write lock is taken at the start (waiting up to the busy
// timeout), so two writers queue instead of failing on a lock upgrade; ROLLBACK unless commit()
// was called, so an exception leaves the store as it was.
class WriteTransaction {
 public:
  explicit WriteTransaction(Database& db);
  ~WriteTransaction();
  WriteTransaction(const WriteTransaction&) = delete;
  WriteTransaction& operator=(const WriteTransaction&) = delete;
  void commit();

 private:
  Database& db_;
  bool done_ = false;
};

}  // namespace arcverify::history
