#pragma once
// The checked reading of a run record's keys (manifest.json, summary.json), with one message:
// "WHERE: key 'PREFIXKEY' missing: must be an integer" (or "of another type").
#include <optional>
#include <string>

#include "arcverify/results/result_fields.hpp"

namespace arcverify::record {

enum class Kind { object, array, string, boolean, integer, number, number_or_null, string_or_null };

// An object of a record and where it sits: `where` names the file, `prefix` the object's path
// inside it ("" at the top, "grid." for the manifest's grid).
class Fields {
 public:
  Fields(const Json& j, std::string where, std::string prefix = "")
      : j_(j), where_(std::move(where)), prefix_(std::move(prefix)) {}

  // The value of `key`, which must be of `kind`; throws InvalidInput naming it.
  const Json& at(const std::string& key, Kind kind) const;
  // The value of `key` when present (then of `kind`), else nullptr.
  const Json* find(const std::string& key, Kind kind) const;
  // The object at `key` (required), as Fields of its own.
  Fields object(const std::string& key) const { return {at(key, Kind::object), where_, path(key)}; }

  std::string text(const std::string& key) const {
    return at(key, Kind::string).get<std::string>();
  }
  long long integer(const std::string& key) const;
  double number(const std::string& key) const;  // a number, or null for NaN
  std::string text_or(const std::string& key, const std::string& fallback) const;
  long long integer_or(const std::string& key, long long fallback) const;
  std::optional<std::string> text_or_null(const std::string& key) const;  // required key

  std::string path(const std::string& key) const { return prefix_ + key + "."; }
  const std::string& where() const { return where_; }
  const std::string& prefix() const { return prefix_; }
  const Json& json() const { return j_; }
  // "WHERE: key 'PREFIXKEY' MESSAGE" as InvalidInput.
  [[noreturn]] void refuse(const std::string& key, const std::string& message) const;

 private:
  const Json& j_;
  std::string where_, prefix_;
};

// A double as the records write it: NaN and infinities as null.
Json number(double v);

}  // namespace arcverify::record
