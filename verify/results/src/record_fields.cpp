#include "record_fields.hpp"

#include <fmt/format.h>

#include <climits>
#include <cmath>
#include <limits>

namespace arcverify::record {
namespace {

bool is_kind(const Json& j, Kind kind) {
  switch (kind) {
    case Kind::object:
      return j.is_object();
    case Kind::array:
      return j.is_array();
    case Kind::string:
      return j.is_string();
    case Kind::boolean:
      return j.is_boolean();
    case Kind::integer:
      return j.is_number_integer() &&
             (!j.is_number_unsigned() ||
              j.get<unsigned long long>() <= static_cast<unsigned long long>(LLONG_MAX));
    case Kind::number:
      return j.is_number();
    case Kind::number_or_null:
      return j.is_number() || j.is_null();
    case Kind::string_or_null:
      return j.is_string() || j.is_null();
  }
  return false;
}

const char* kind_name(Kind kind) {
  switch (kind) {
    case Kind::object:
      return "an object";
    case Kind::array:
      return "an array";
    case Kind::string:
      return "a string";
    case Kind::boolean:
      return "true or false";
    case Kind::integer:
      return "an integer";
    case Kind::number:
      return "a number";
    case Kind::number_or_null:
      return "a number or null";
    case Kind::string_or_null:
      return "null or a string";
  }
  return "?";
}

}  // namespace

void Fields::refuse(const std::string& key, const std::string& message) const {
  throw InvalidInput(fmt::format("{}: key '{}{}' {}", where_, prefix_, key, message));
}

const Json* Fields::find(const std::string& key, Kind kind) const {
  const auto it = j_.find(key);
  if (it == j_.end()) return nullptr;
  if (!is_kind(*it, kind)) refuse(key, std::string("of another type: must be ") + kind_name(kind));
  return &*it;
}

const Json& Fields::at(const std::string& key, Kind kind) const {
  const Json* v = find(key, kind);
  if (!v) refuse(key, std::string("missing: must be ") + kind_name(kind));
  return *v;
}

long long Fields::integer(const std::string& key) const {
  return at(key, Kind::integer).get<long long>();
}

double Fields::number(const std::string& key) const {
  const Json& v = at(key, Kind::number_or_null);
  return v.is_null() ? std::numeric_limits<double>::quiet_NaN() : v.get<double>();
}

std::string Fields::text_or(const std::string& key, const std::string& fallback) const {
  const Json* v = find(key, Kind::string);
  return v ? v->get<std::string>() : fallback;
}

long long Fields::integer_or(const std::string& key, long long fallback) const {
  const Json* v = find(key, Kind::integer);
  return v ? v->get<long long>() : fallback;
}

std::optional<std::string> Fields::text_or_null(const std::string& key) const {
  const Json& v = at(key, Kind::string_or_null);
  if (v.is_null()) return std::nullopt;
  return v.get<std::string>();
}

Json number(double v) {
  return std::isfinite(v) ? Json(v) : Json(nullptr);
}

}  // namespace arcverify::record
