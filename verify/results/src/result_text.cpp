#include "arcverify/results/result_text.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <cstring>
#include <string_view>
#include <variant>

#include "arcverify/results/result_json.hpp"

namespace arcverify {
namespace {

using namespace std::string_view_literals;

// A finite, non-zero double as nlohmann's dump writes it: the shortest digits that round-trip,
// laid out as its format_buffer does (plain with ".0" for 1e-4 < |v| < 1e15 integers and
// decimals, else d.ddde+XX). The digits are std::to_chars's (Ryu) in scientific form,
// "-d.ddde+XX", read off in one pass. Writes at most 24 characters to text and returns how many.
std::size_t format_number(char* const text, double v) {
  char scientific[40];  // the longest is 24 characters ("-2.2250738585072014e-308")
  const char* const end =
      std::to_chars(scientific, scientific + sizeof scientific, v, std::chars_format::scientific)
          .ptr;
  const char* p = scientific;
  char* t = text;
  if (*p == '-') *t++ = *p++;
  // The digits d1..dk and the position n of the decimal point: v = 0.d1..dk x 10^n.
  char digits[20];
  std::size_t k = 0;
  digits[k++] = *p++;
  if (*p == '.') {
    for (++p; *p != 'e'; ++p) digits[k++] = *p;
  }
  ++p;  // the 'e'
  const bool negative = *p++ == '-';
  long exponent = 0;
  for (; p < end; ++p) exponent = 10 * exponent + (*p - '0');
  const long n = (negative ? -exponent : exponent) + 1;
  while (k > 1 && digits[k - 1] == '0') --k;
  const auto put = [&t](const char* from, std::size_t count) {
    std::memcpy(t, from, count);
    t += count;
  };
  const auto zeros = [&t](long count) {
    for (long i = 0; i < count; ++i) *t++ = '0';
  };
  const long digit_count = static_cast<long>(k);
  if (digit_count <= n && n <= 15) {
    put(digits, k);
    zeros(n - digit_count);
    put(".0", 2);
  } else if (0 < n && n <= 15) {
    put(digits, static_cast<std::size_t>(n));
    *t++ = '.';
    put(digits + n, k - static_cast<std::size_t>(n));
  } else if (-4 < n && n <= 0) {
    put("0.", 2);
    zeros(-n);
    put(digits, k);
  } else {
    *t++ = digits[0];
    if (k > 1) {
      *t++ = '.';
      put(digits + 1, k - 1);
    }
    const long e = n - 1;
    *t++ = 'e';
    *t++ = e < 0 ? '-' : '+';
    const long magnitude = e < 0 ? -e : e;
    if (magnitude < 10) *t++ = '0';
    t = std::to_chars(t, text + NumberText::longest, magnitude).ptr;
  }
  return static_cast<std::size_t>(t - text);
}

// Any double as nlohmann's dump writes it: null for NaN and infinities, signed zeros as "0.0"
// and "-0.0", and the rest by format_number.
void append_number(std::string& out, double v) {
  if (!std::isfinite(v)) {
    out += "null"sv;
    return;
  }
  if (v == 0.0) {
    out += std::signbit(v) ? "-0.0"sv : "0.0"sv;
    return;
  }
  char text[NumberText::longest];
  out.append(text, format_number(text, v));
}

void append_integer(std::string& out, long long v) {
  char text[24];
  out.append(text, static_cast<std::size_t>(std::to_chars(text, text + sizeof text, v).ptr - text));
}

// A string as nlohmann's dump escapes it. Text with bytes past ASCII goes through nlohmann
// itself, which checks that it is UTF-8 (and throws where it is not, as result_line would).
void append_escaped(std::string& out, std::string_view s);
void append_string(std::string& out, std::string_view s) {
  // One pass without an early exit, which the compiler vectorizes: bytes past ASCII, and bytes
  // to escape (none: the common case, copied whole).
  unsigned high = 0, special = 0;
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    high |= u & 0x80U;
    special |= static_cast<unsigned>(u < 0x20 || u == '"' || u == '\\');
  }
  if (high != 0) {
    out += Json(std::string(s)).dump();
    return;
  }
  const bool plain = special == 0;
  out += '"';
  if (plain) {
    out += s;
  } else {
    append_escaped(out, s);
  }
  out += '"';
}

void append_escaped(std::string& out, std::string_view s) {
  for (const char c : s) {
    switch (c) {
      case '"':
        out += "\\\""sv;
        break;
      case '\\':
        out += "\\\\"sv;
        break;
      case '\b':
        out += "\\b"sv;
        break;
      case '\f':
        out += "\\f"sv;
        break;
      case '\n':
        out += "\\n"sv;
        break;
      case '\r':
        out += "\\r"sv;
        break;
      case '\t':
        out += "\\t"sv;
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          fmt::format_to(std::back_inserter(out), "\\u{:04x}", static_cast<unsigned>(c));
        } else {
          out += c;
        }
    }
  }
}

void append_pair(std::string& out, const std::pair<double, double>& p, NumberText& numbers) {
  out += '[';
  numbers.append(out, p.first);
  out += ',';
  numbers.append(out, p.second);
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
            append_integer(out, v);
          }
        },
        value);
  }
  out += '}';
}

// The optional fields, in result_to_json's order.
void append_optional_fields(std::string& out, const MethodResult& r, NumberText& numbers) {
  if (r.lambda2_interval) {
    out += R"(,"lambda2_interval":)"sv;
    append_pair(out, *r.lambda2_interval, numbers);
  }
  if (r.s_bracket) {
    out += R"(,"s_bracket":)"sv;
    append_pair(out, *r.s_bracket, numbers);
  }
  if (r.proved) {
    out += R"(,"proved":)"sv;
    out += *r.proved ? "true"sv : "false"sv;
  }
  if (r.example_s_max) {
    out += R"(,"example_s_max":)"sv;
    numbers.append(out, *r.example_s_max);
  }
  if (r.claimed_s_max) {
    out += R"(,"claimed_s_max":)"sv;
    numbers.append(out, *r.claimed_s_max);
  }
  if (r.exchange_rounds) {
    out += R"(,"exchange_rounds":)"sv;
    append_integer(out, *r.exchange_rounds);
  }
  if (r.node_count) {
    out += R"(,"nodes":)"sv;
    append_integer(out, *r.node_count);
  }
}

}  // namespace

void append_case_text(std::string& out, const std::string& case_id, const Problem& p) {
  out += "{\"case_id\":"sv;
  append_string(out, case_id);
  out += ",\"case\":{\"n\":"sv;
  append_integer(out, p.n);
  out += R"(,"tf":)"sv;
  append_number(out, p.tf);
  out += R"(,"phi":)"sv;
  append_number(out, p.phi);
  out += R"(,"c":)"sv;
  append_number(out, p.c);
  out += R"(,"kappa":)"sv;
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

void NumberText::append(std::string& out, double v) {
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  if (v == 0.0 || !std::isfinite(v)) {  // their own texts, and +0.0 would be an empty slot
    append_number(out, v);
    return;
  }
  Slot& slot = slots_[(bits * 0x9E3779B97F4A7C15ULL) >> 58];
  if (slot.bits != bits) {
    slot.bits = bits;
    slot.size = static_cast<std::uint8_t>(format_number(slot.text, v));
  }
  out.append(slot.text, slot.size);
}

void append_method_text(std::string& out, const MethodResult& r, OptionsText& options_text,
                        NumberText& numbers) {
  out += ",\"method\":"sv;
  append_string(out, r.method);
  out += R"(,"status":)"sv;
  append_string(out, to_string(r.status));
  out += R"(,"message":)"sv;
  append_string(out, r.message);
  for (const auto& [key, value] : {std::pair{R"(,"lambda1":)"sv, r.lambda1},
                                   {R"(,"lambda2":)"sv, r.lambda2},
                                   {R"(,"s_max":)"sv, r.s_max}}) {
    out += key;
    numbers.append(out, value);
  }
  out += R"(,"active_bound":)"sv;
  if (r.active_bound == ActiveBound::unknown) {
    out += "null"sv;
  } else {
    append_string(out, to_string(r.active_bound));
  }
  for (const auto& [key, value] : {std::pair{R"(,"max_accel_ratio":)"sv, r.max_accel_ratio},
                                   {R"(,"max_accel_at":)"sv, r.max_accel_at},
                                   {R"(,"end_velocity":)"sv, r.end_velocity}}) {
    out += key;
    numbers.append(out, value);
  }
  out += R"(,"iterations":)"sv;
  append_integer(out, r.iterations);
  out += R"(,"evaluations":)"sv;
  append_integer(out, r.evaluations);
  out += R"(,"wall_time_s":)"sv;
  append_number(out, r.wall_time_s);  // never the same twice: not worth a slot
  out += R"(,"options":)"sv;
  out += options_text.of(r.options);
  append_optional_fields(out, r, numbers);
  out += '}';
}

void append_result_text(std::string& out, const std::string& case_id, const Problem& p,
                        const MethodResult& r) {
  OptionsText options;
  NumberText numbers;
  append_case_text(out, case_id, p);
  append_method_text(out, r, options, numbers);
}

}  // namespace arcverify
