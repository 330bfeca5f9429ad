#include "arcverify/results/result_line_writer.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <cstring>
#include <string_view>
#include <variant>

#include "arcverify/results/result_fields.hpp"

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
// and "-0.0", and the rest by format_number. Returns the end of what it wrote.
char* write_number(char* to, double v) {
  const auto put = [to](std::string_view s) {
    std::memcpy(to, s.data(), s.size());
    return to + s.size();
  };
  if (!std::isfinite(v)) return put("null"sv);
  if (v == 0.0) return put(std::signbit(v) ? "-0.0"sv : "0.0"sv);
  return to + format_number(to, v);
}

// Text laid out in place: room for the longest text the values can make is made first, then
// the text is written through a pointer, without the call and the length check per piece that
// std::string's appends have (a worker's hot path: BM_sweep_overhead); the string is cut to
// what was written at the end.
class Cursor {
 public:
  Cursor(std::string& out, std::size_t room) : out_(out) {
    const std::size_t at = out.size();
    out.resize(at + room);
    p_ = out.data() + at;
    end_ = out.data() + out.size();
  }
  Cursor(const Cursor&) = delete;
  Cursor& operator=(const Cursor&) = delete;
  ~Cursor() {
    if (p_ > end_) std::abort();  // a room made too small: memory already overwritten
    out_.resize(static_cast<std::size_t>(p_ - out_.data()));
  }
  void put(std::string_view s) {
    std::memcpy(p_, s.data(), s.size());
    p_ += s.size();
  }
  void put(char c) { *p_++ = c; }
  char*& at() { return p_; }

 private:
  std::string& out_;
  char* p_;
  char* end_;
};

// The most text a string's value can make: every byte escaped as \u00XX, and the quotes.
std::size_t string_room(std::string_view s) {
  return 6 * s.size() + 2;
}
constexpr std::size_t integer_room = 20;  // "-9223372036854775808"

void put_number(Cursor& out, double v) {
  out.at() = write_number(out.at(), v);
}

void put_integer(Cursor& out, long long v) {
  out.at() = std::to_chars(out.at(), out.at() + integer_room, v).ptr;
}

// A string as nlohmann's dump escapes it. Text with bytes past ASCII goes through nlohmann
// itself, which checks that it is UTF-8 (and throws where it is not, as result_line would).
void put_escaped(Cursor& out, std::string_view s);
void put_string(Cursor& out, std::string_view s) {
  // One pass without an early exit, which the compiler vectorizes: bytes past ASCII, and bytes
  // to escape (none: the common case, copied whole).
  unsigned high = 0, special = 0;
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    high |= u & 0x80U;
    special |= static_cast<unsigned>(u < 0x20 || u == '"' || u == '\\');
  }
  if (high != 0) {
    out.put(Json(std::string(s)).dump());
    return;
  }
  out.put('"');
  if (special == 0) {
    out.put(s);
  } else {
    put_escaped(out, s);
  }
  out.put('"');
}

void put_escaped(Cursor& out, std::string_view s) {
  for (const char c : s) {
    switch (c) {
      case '"':
        out.put("\\\""sv);
        break;
      case '\\':
        out.put("\\\\"sv);
        break;
      case '\b':
        out.put("\\b"sv);
        break;
      case '\f':
        out.put("\\f"sv);
        break;
      case '\n':
        out.put("\\n"sv);
        break;
      case '\r':
        out.put("\\r"sv);
        break;
      case '\t':
        out.put("\\t"sv);
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          out.at() = fmt::format_to(out.at(), "\\u{:04x}", static_cast<unsigned>(c));
        } else {
          out.put(c);
        }
    }
  }
}

void put_pair(Cursor& out, const std::pair<double, double>& p, NumberText& numbers) {
  out.put('[');
  out.at() = numbers.write(out.at(), p.first);
  out.put(',');
  out.at() = numbers.write(out.at(), p.second);
  out.put(']');
}

std::size_t options_room(const Options& options) {
  std::size_t room = 2;
  for (const auto& [key, value] : options) {
    const auto* text = std::get_if<std::string>(&value);
    room += string_room(key) + 2 + (text ? string_room(*text) : NumberText::longest);
  }
  return room;
}

void put_options(Cursor& out, const Options& options) {
  out.put('{');
  bool first = true;
  for (const auto& [key, value] : options) {
    if (!first) out.put(',');
    first = false;
    put_string(out, key);
    out.put(':');
    std::visit(
        [&](const auto& v) {
          using T = std::decay_t<decltype(v)>;
          if constexpr (std::is_same_v<T, std::string>) {
            put_string(out, v);
          } else if constexpr (std::is_same_v<T, double>) {
            put_number(out, v);
          } else {
            put_integer(out, v);
          }
        },
        value);
  }
  out.put('}');
}

// The optional fields, in result_to_json's order.
void put_optional_fields(Cursor& out, const MethodResult& r, NumberText& numbers) {
  if (r.lambda2_interval) {
    out.put(R"(,"lambda2_interval":)"sv);
    put_pair(out, *r.lambda2_interval, numbers);
  }
  if (r.s_bracket) {
    out.put(R"(,"s_bracket":)"sv);
    put_pair(out, *r.s_bracket, numbers);
  }
  if (r.proved) {
    out.put(R"(,"proved":)"sv);
    out.put(*r.proved ? "true"sv : "false"sv);
  }
  if (r.example_s_max) {
    out.put(R"(,"example_s_max":)"sv);
    out.at() = numbers.write(out.at(), *r.example_s_max);
  }
  if (r.claimed_s_max) {
    out.put(R"(,"claimed_s_max":)"sv);
    out.at() = numbers.write(out.at(), *r.claimed_s_max);
  }
  if (r.exchange_rounds) {
    out.put(R"(,"exchange_rounds":)"sv);
    put_integer(out, *r.exchange_rounds);
  }
  if (r.node_count) {
    out.put(R"(,"nodes":)"sv);
    put_integer(out, *r.node_count);
  }
}

}  // namespace

void append_case_text(std::string& out, const std::string& case_id, const Problem& p) {
  // The keys and punctuation (44 characters), n and four numbers.
  Cursor text(out, 64 + integer_room + 4 * NumberText::longest + string_room(case_id));
  text.put("{\"case_id\":"sv);
  put_string(text, case_id);
  text.put(",\"case\":{\"n\":"sv);
  put_integer(text, p.n);
  text.put(R"(,"tf":)"sv);
  put_number(text, p.tf);
  text.put(R"(,"phi":)"sv);
  put_number(text, p.phi);
  text.put(R"(,"c":)"sv);
  put_number(text, p.c);
  text.put(R"(,"kappa":)"sv);
  put_number(text, kappa(p));
  text.put('}');
}

const std::string& OptionsText::of(const Options& options) {
  if (!valid_ || options != options_) {
    options_ = options;
    text_.clear();
    Cursor text(text_, options_room(options));
    put_options(text, options);
    valid_ = true;
  }
  return text_;
}

char* NumberText::write(char* to, double v) {
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  if (v == 0.0 || !std::isfinite(v)) return write_number(to, v);  // +0.0: an empty slot's bits
  Slot& slot = slots_[(bits * 0x9E3779B97F4A7C15ULL) >> 58];
  if (slot.bits != bits) {
    slot.bits = bits;
    slot.size = static_cast<std::uint8_t>(format_number(slot.text, v));
  }
  std::memcpy(to, slot.text, slot.size);
  return to + slot.size;
}

void NumberText::append(std::string& out, double v) {
  Cursor text(out, longest);
  text.at() = write(text.at(), v);
}

void append_method_text(std::string& out, const MethodResult& r, OptionsText& options_text,
                        NumberText& numbers) {
  const std::string& options = options_text.of(r.options);
  const std::string_view status = to_string(r.status), bound = to_string(r.active_bound);
  // 1,024 is more than the keys and punctuation (about 310 characters), 13 numbers, 4 integers
  // and "null" take.
  Cursor text(out, 1024 + string_room(r.method) + string_room(status) + string_room(r.message) +
                       string_room(bound) + options.size());
  text.put(",\"method\":"sv);
  put_string(text, r.method);
  text.put(R"(,"status":)"sv);
  put_string(text, status);
  text.put(R"(,"message":)"sv);
  put_string(text, r.message);
  for (const auto& [key, value] : {std::pair{R"(,"lambda1":)"sv, r.lambda1},
                                   {R"(,"lambda2":)"sv, r.lambda2},
                                   {R"(,"s_max":)"sv, r.s_max}}) {
    text.put(key);
    text.at() = numbers.write(text.at(), value);
  }
  text.put(R"(,"active_bound":)"sv);
  if (r.active_bound == ActiveBound::unknown) {
    text.put("null"sv);
  } else {
    put_string(text, bound);
  }
  for (const auto& [key, value] : {std::pair{R"(,"max_accel_ratio":)"sv, r.max_accel_ratio},
                                   {R"(,"max_accel_at":)"sv, r.max_accel_at},
                                   {R"(,"end_velocity":)"sv, r.end_velocity}}) {
    text.put(key);
    text.at() = numbers.write(text.at(), value);
  }
  text.put(R"(,"iterations":)"sv);
  put_integer(text, r.iterations);
  text.put(R"(,"evaluations":)"sv);
  put_integer(text, r.evaluations);
  text.put(R"(,"wall_time_s":)"sv);
  put_number(text, r.wall_time_s);  // never the same twice: not worth a slot
  text.put(R"(,"options":)"sv);
  text.put(options);
  put_optional_fields(text, r, numbers);
  text.put('}');
}

void append_result_line(std::string& out, const std::string& case_id, const Problem& p,
                        const MethodResult& r) {
  OptionsText options;
  NumberText numbers;
  append_case_text(out, case_id, p);
  append_method_text(out, r, options, numbers);
}

}  // namespace arcverify
