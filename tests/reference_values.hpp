#pragma once
// Independent reference values as the tests read them (tests/data/*.csv, written by
// scripts/reference-*): the records of a CSV file, and a decimal of many digits compared with a
// double exactly (both sides scaled to integers: no tolerance, no rounding).
#include <boost/multiprecision/cpp_int.hpp>
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace arcverify::test {

// The records of a reference CSV, each split at its commas into exactly `width` fields; blank
// lines, # comments and the header (the line starting with `header`) left out.
inline std::vector<std::vector<std::string>> csv_records(const std::string& path,
                                                         const std::string& header,
                                                         std::size_t width) {
  std::ifstream in(path);
  BOOST_TEST_REQUIRE(in.good(), path);
  std::vector<std::vector<std::string>> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind(header, 0) == 0) continue;
    std::istringstream fields(line);
    std::vector<std::string> f;
    for (std::string field; std::getline(fields, field, ',');) f.push_back(field);
    BOOST_TEST_REQUIRE(f.size() == width, line);
    out.push_back(std::move(f));
  }
  return out;
}

// A positive decimal d.ddd...e+-X as digits * 10^exponent, exactly.
struct Decimal {
  boost::multiprecision::cpp_int digits;
  long exponent = 0;
};

inline Decimal parse_decimal(const std::string& text) {
  Decimal d;
  std::size_t i = 0;
  for (; i < text.size() && text[i] != 'e' && text[i] != 'E'; ++i) {
    if (text[i] == '.') continue;
    BOOST_TEST_REQUIRE((text[i] >= '0' && text[i] <= '9'), text);
    d.digits = d.digits * 10 + (text[i] - '0');
  }
  const std::size_t point = text.find('.');
  if (point != std::string::npos && point < i) d.exponent -= static_cast<long>(i - point - 1);
  if (i < text.size()) d.exponent += std::stol(text.substr(i + 1));
  return d;
}

// The sign of d - x for a positive double x, exactly: both sides scaled to integers.
inline int compare(const Decimal& d, double x) {
  using boost::multiprecision::cpp_int;
  int e2 = 0;
  const double fraction = std::frexp(x, &e2);
  cpp_int left = d.digits;
  cpp_int right(static_cast<long long>(std::ldexp(fraction, 53)));  // x = right * 2^(e2 - 53)
  const long power2 = e2 - 53;
  if (d.exponent >= 0) {
    left *= boost::multiprecision::pow(cpp_int(10), static_cast<unsigned>(d.exponent));
  } else {
    right *= boost::multiprecision::pow(cpp_int(10), static_cast<unsigned>(-d.exponent));
  }
  if (power2 >= 0) {
    right <<= static_cast<unsigned>(power2);
  } else {
    left <<= static_cast<unsigned>(-power2);
  }
  return left < right ? -1 : left > right ? 1 : 0;
}

// The same for a decimal given as text.
inline int compare_decimal(const std::string& text, double x) {
  return compare(parse_decimal(text), x);
}

}  // namespace arcverify::test
