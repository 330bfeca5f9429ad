#include "arcverify/results/result_text.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string_view>
#include <variant>

#include "arcverify/results/result_json.hpp"

namespace arcverify {
namespace {

// At most 17 significant digits, without the heap.
class Digits {
 public:
  std::size_t size() const { return size_; }
  char back() const { return text_[size_ - 1]; }
  char operator[](std::size_t i) const { return text_[i]; }
  void pop_back() { --size_; }
  Digits& operator+=(char c) {
    text_[size_++] = c;
    return *this;
  }
  std::string_view view(std::size_t from = 0, std::size_t count = std::string_view::npos) const {
    return std::string_view(text_, size_).substr(from, count);
  }

 private:
  char text_[32] = {};
  std::size_t size_ = 0;
};

// A double as nlohmann's dump writes it: the shortest digits that round-trip, laid out as its
// format_buffer does (plain with ".0" for 1e-4 < |v| < 1e15 integers and decimals, else
// d.ddde+XX), null for NaN and infinities.
void append_number(std::string& out, double v) {
  if (!std::isfinite(v)) {
    out += "null";
    return;
  }
  if (v == 0.0) {
    out += std::signbit(v) ? "-0.0" : "0.0";
    return;
  }
  // The shortest round-trip digits d1..dk in scientific form ("-1.2345e+03"; std::to_chars,
  // Ryu), and the position n of the decimal point: v = 0.d1..dk x 10^n.
  char buffer[40];  // the longest is 24 characters ("-2.2250738585072014e-308")
  const auto [end, error] =
      std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::scientific);
  (void)error;  // 40 characters always suffice
  *end = '\0';
  const char* p = buffer;
  if (*p == '-') out += *p++;
  Digits digits;
  for (; *p != 'e'; ++p) {
    if (*p != '.') digits += *p;
  }
  const long n = std::strtol(p + 1, nullptr, 10) + 1;
  while (digits.size() > 1 && digits.back() == '0') digits.pop_back();
  const long k = static_cast<long>(digits.size());
  if (k <= n && n <= 15) {
    out += digits.view();
    out.append(static_cast<std::size_t>(n - k), '0');
    out += ".0";
  } else if (0 < n && n <= 15) {
    out += digits.view(0, static_cast<std::size_t>(n));
    out += '.';
    out += digits.view(static_cast<std::size_t>(n));
  } else if (-4 < n && n <= 0) {
    out += "0.";
    out.append(static_cast<std::size_t>(-n), '0');
    out += digits.view();
  } else {
    out += digits[0];
    if (k > 1) {
      out += '.';
      out += digits.view(1);
    }
    fmt::format_to(std::back_inserter(out), "e{}{:02}", n - 1 < 0 ? '-' : '+', std::abs(n - 1));
  }
}

// A string as nlohmann's dump escapes it. Text with bytes past ASCII goes through nlohmann
// itself, which checks that it is UTF-8 (and throws where it is not, as result_line would).
void append_string(std::string& out, const std::string& s) {
  bool plain = true;  // nothing to escape: the common case, copied whole
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x80) {
      out += Json(s).dump();
      return;
    }
    plain = plain && u >= 0x20 && c != '"' && c != '\\';
  }
  out += '"';
  if (plain) {
    out += s;
    out += '"';
    return;
  }
  for (const char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\b':
        out += "\\b";
        break;
      case '\f':
        out += "\\f";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          fmt::format_to(std::back_inserter(out), "\\u{:04x}", static_cast<unsigned>(c));
        } else {
          out += c;
        }
    }
  }
  out += '"';
}

void append_key(std::string& out, const char* key) {
  out += ",\"";
  out += key;
  out += "\":";
}

void append_pair(std::string& out, const std::pair<double, double>& p) {
  out += '[';
  append_number(out, p.first);
  out += ',';
  append_number(out, p.second);
  out += ']';
}

void append_options(std::string& out, const Options& options) {
  out += '{';
  bool first = true;
  for (const auto& [key, value] : options) {
    if (!first) out += ',';
    first = false;
    append_string(out, key);
    out += ':';
    std::visit(
        [&](const auto& v) {
          using T = std::decay_t<decltype(v)>;
          if constexpr (std::is_same_v<T, std::string>) {
            append_string(out, v);
          } else if constexpr (std::is_same_v<T, double>) {
            append_number(out, v);
          } else {
            fmt::format_to(std::back_inserter(out), "{}", v);
          }
        },
        value);
  }
  out += '}';
}

// The optional fields, in result_to_json's order.
void append_optional_fields(std::string& out, const MethodResult& r) {
  if (r.lambda2_interval) {
    append_key(out, "lambda2_interval");
    append_pair(out, *r.lambda2_interval);
  }
  if (r.s_bracket) {
    append_key(out, "s_bracket");
    append_pair(out, *r.s_bracket);
  }
  if (r.proved) {
    append_key(out, "proved");
    out += *r.proved ? "true" : "false";
  }
  if (r.example_s_max) {
    append_key(out, "example_s_max");
    append_number(out, *r.example_s_max);
  }
  if (r.claimed_s_max) {
    append_key(out, "claimed_s_max");
    append_number(out, *r.claimed_s_max);
  }
  if (r.exchange_rounds)
    fmt::format_to(std::back_inserter(out), ",\"exchange_rounds\":{}", *r.exchange_rounds);
  if (r.node_count) fmt::format_to(std::back_inserter(out), ",\"nodes\":{}", *r.node_count);
}

}  // namespace

void append_case_text(std::string& out, const std::string& case_id, const Problem& p) {
  out += "{\"case_id\":";
  append_string(out, case_id);
  fmt::format_to(std::back_inserter(out), ",\"case\":{{\"n\":{},\"tf\":", p.n);
  append_number(out, p.tf);
  append_key(out, "phi");
  append_number(out, p.phi);
  append_key(out, "c");
  append_number(out, p.c);
  append_key(out, "kappa");
  append_number(out, kappa(p));
  out += '}';
}

const std::string& OptionsText::of(const Options& options) {
  if (!valid_ || options != options_) {
    options_ = options;
    text_.clear();
    append_options(text_, options);
    valid_ = true;
  }
  return text_;
}

void append_method_text(std::string& out, const MethodResult& r, OptionsText& options_text) {
  out += ",\"method\":";
  append_string(out, r.method);
  append_key(out, "status");
  append_string(out, std::string(to_string(r.status)));
  append_key(out, "message");
  append_string(out, r.message);
  for (const auto& [key, value] :
       {std::pair{"lambda1", r.lambda1}, {"lambda2", r.lambda2}, {"s_max", r.s_max}}) {
    append_key(out, key);
    append_number(out, value);
  }
  append_key(out, "active_bound");
  if (r.active_bound == ActiveBound::unknown) {
    out += "null";
  } else {
    append_string(out, std::string(to_string(r.active_bound)));
  }
  for (const auto& [key, value] : {std::pair{"max_accel_ratio", r.max_accel_ratio},
                                   {"max_accel_at", r.max_accel_at},
                                   {"end_velocity", r.end_velocity}}) {
    append_key(out, key);
    append_number(out, value);
  }
  fmt::format_to(std::back_inserter(out),
                 ",\"iterations\":{},\"evaluations\":{},\"wall_time_s\":", r.iterations,
                 r.evaluations);
  append_number(out, r.wall_time_s);
  append_key(out, "options");
  out += options_text.of(r.options);
  append_optional_fields(out, r);
  out += '}';
}

void append_result_text(std::string& out, const std::string& case_id, const Problem& p,
                        const MethodResult& r) {
  OptionsText options;
  append_case_text(out, case_id, p);
  append_method_text(out, r, options);
}

}  // namespace arcverify
