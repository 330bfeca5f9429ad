#pragma once
// A method's option table (docs/design.md §2), as Ceres's Solver::Options: one row per option
// with its key, type, default, allowed range or values and meaning. The defaults a method echoes,
// the one validation every method's options pass (as Ceres's Solver::Options::IsValid), and
// `arcverify options` (docs/reference.md's option table) are all made from it, so that a range
// cannot drift from its check. An adapter binds its rows to the fields of a typed struct
// (OptionField) and reads a complete option set into that struct once (read_options).
#include <algorithm>
#include <climits>
#include <cmath>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "arcverify/results/method_result.hpp"

namespace arcverify {

struct OptionRow {
  std::string key;    // as after "method." in -o method.key=value
  OptionValue value;  // the default; its alternative is the option's type
  // A number's allowed range (an integer compared as a number), both ends included unless
  // min_open; the whole line when not given.
  double min = -HUGE_VAL;
  double max = HUGE_VAL;
  bool min_open = false;             // min itself refused: (min, max]
  std::optional<double> or_value;    // also allowed outside the range (the meaning says why)
  std::vector<std::string> allowed;  // a string's allowed values; empty: any string
  std::string meaning;               // one line
};
using OptionTable = std::vector<OptionRow>;

const OptionRow* find_row(const OptionTable& table, std::string_view key);
// The defaults, in the table's order (the order every result echoes them in).
Options default_options(const OptionTable& table);
// The table with `values` as its defaults (a named variant's); keys not in the table are ignored.
OptionTable with_defaults(OptionTable table, const Options& values);
// The one validation: every row's value in `options` (a complete set, the table's keys) inside
// its allowed range or values, else InvalidInput "METHOD.KEY must be ..., got VALUE".
void check_options(const OptionTable& table, const Options& options, std::string_view method);
// "integer", "number" or "string".
std::string_view type_name(const OptionValue& value);
// The allowed range or values as the check and the docs say them: "[1, 10000]", "(0, 1]",
// "0 or [3, 24]", "monotone, adaptive", "any".
std::string allowed_text(const OptionRow& row);
// A value as the command line writes it.
std::string value_text(const OptionValue& value);

// A field of a typed options struct as an option value and back: int, long long and bool are
// integers (bool in [0, 1]); an integer past int's range is clamped to it (the check refuses it
// before any run). from_option_value is false for a value of another type.
template <class T>
OptionValue to_option_value(const T& v) {
  if constexpr (std::is_same_v<T, std::string> || std::is_same_v<T, double>) {
    return v;
  } else {
    return static_cast<long long>(v);
  }
}
template <class T>
bool from_option_value(T& out, const OptionValue& v) {
  if constexpr (std::is_same_v<T, std::string> || std::is_same_v<T, double>) {
    if (!std::holds_alternative<T>(v)) return false;
    out = std::get<T>(v);
  } else {
    if (!std::holds_alternative<long long>(v)) return false;
    const long long i = std::get<long long>(v);
    if constexpr (std::is_same_v<T, bool>) {
      out = i != 0;
    } else if constexpr (std::is_same_v<T, int>) {
      out = static_cast<int>(std::clamp<long long>(i, INT_MIN, INT_MAX));
    } else {
      out = i;
    }
  }
  return true;
}

// A row bound to a field of a typed options struct S.
template <class S>
struct OptionField {
  OptionRow row;  // everything but its value, which is the struct's default
  std::function<OptionValue(const S&)> get;
  std::function<bool(S&, const OptionValue&)> set;
};

template <class S, class T>
OptionField<S> bound_option(const char* key, T S::*member, const char* meaning) {
  OptionField<S> f;
  f.row.key = key;
  f.row.meaning = meaning;
  f.get = [member](const S& s) { return to_option_value(s.*member); };
  f.set = [member](S& s, const OptionValue& v) { return from_option_value(s.*member, v); };
  return f;
}
// A number's row: [min, max].
template <class S, class T>
OptionField<S> number_option(const char* key, T S::*member, double min, double max,
                             const char* meaning) {
  OptionField<S> f = bound_option(key, member, meaning);
  f.row.min = min;
  f.row.max = max;
  return f;
}
// A string's row: one of `allowed`.
template <class S>
OptionField<S> choice_option(const char* key, std::string S::*member,
                             std::vector<std::string> allowed, const char* meaning) {
  OptionField<S> f = bound_option(key, member, meaning);
  f.row.allowed = std::move(allowed);
  return f;
}

// The rows of `fields` with the values of `defaults`.
template <class S>
OptionTable option_table(const std::vector<OptionField<S>>& fields, const S& defaults) {
  OptionTable table;
  for (const auto& f : fields) {
    table.push_back(f.row);
    table.back().value = f.get(defaults);
  }
  return table;
}

// The struct read from a complete option set. A key the set lacks, or of another type, is a
// defect of the method's own code: std::logic_error.
template <class S>
S read_options(const std::vector<OptionField<S>>& fields, const Options& options) {
  S s{};
  for (const auto& f : fields) {
    const auto it = std::find_if(options.begin(), options.end(),
                                 [&](const auto& kv) { return kv.first == f.row.key; });
    if (it == options.end() || !f.set(s, it->second)) {
      throw std::logic_error("method option '" + f.row.key + "' missing or of another type");
    }
  }
  return s;
}

}  // namespace arcverify
