#pragma once
// tests/data/general_poly_reference.csv (scripts/reference-general-poly: the general family's
// optimum to 50 digits, each with a verified KKT residual and global feasibility), and an exact
// comparison of its decimals with doubles.
#include <boost/multiprecision/cpp_int.hpp>
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace arcverify::test {

struct GeneralReference {
  int degree = 0;
  double kappa = 0.0;       // the double the reference was computed for, exactly
  std::string s_over_c;     // the optimum s/c, 50 digits
  Eigen::VectorXd optimum;  // its coefficients, rounded to doubles
};

inline std::vector<GeneralReference> general_references() {
  std::ifstream in(ARCVERIFY_SOURCE_DIR "/tests/data/general_poly_reference.csv");
  BOOST_TEST_REQUIRE(in.good());
  std::vector<GeneralReference> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("degree,", 0) == 0) continue;
    std::istringstream fields(line);
    std::vector<std::string> f;
    for (std::string field; std::getline(fields, field, ',');) f.push_back(field);
    BOOST_TEST_REQUIRE(f.size() == 5u, line);
    GeneralReference r{std::stoi(f[0]), std::strtod(f[1].c_str(), nullptr), f[2], {}};
    std::istringstream values(f[4]);
    std::vector<double> c;
    for (std::string v; values >> v;) c.push_back(std::strtod(v.c_str(), nullptr));
    r.optimum = Eigen::Map<const Eigen::VectorXd>(c.data(), static_cast<Eigen::Index>(c.size()));
    BOOST_TEST_REQUIRE(r.optimum.size() == r.degree - 2, line);
    out.push_back(r);
  }
  return out;
}

// The sign of d - x for a positive decimal d (d.ddd...e+-X) and a positive double x, exactly:
// both scaled to integers.
inline int compare_decimal(const std::string& text, double x) {
  using boost::multiprecision::cpp_int;
  cpp_int digits = 0;
  long exponent = 0;
  std::size_t i = 0;
  for (; i < text.size() && text[i] != 'e' && text[i] != 'E'; ++i) {
    if (text[i] == '.') continue;
    BOOST_TEST_REQUIRE((text[i] >= '0' && text[i] <= '9'), text);
    digits = digits * 10 + (text[i] - '0');
  }
  const std::size_t point = text.find('.');
  if (point != std::string::npos && point < i) exponent -= static_cast<long>(i - point - 1);
  if (i < text.size()) exponent += std::stol(text.substr(i + 1));
  int e2 = 0;
  const double fraction = std::frexp(x, &e2);
  cpp_int left = digits, right(static_cast<long long>(std::ldexp(fraction, 53)));
  const long power2 = e2 - 53;
  if (exponent >= 0) {
    left *= boost::multiprecision::pow(cpp_int(10), static_cast<unsigned>(exponent));
  } else {
    right *= boost::multiprecision::pow(cpp_int(10), static_cast<unsigned>(-exponent));
  }
  if (power2 >= 0) {
    right <<= static_cast<unsigned>(power2);
  } else {
    left <<= static_cast<unsigned>(-power2);
  }
  return left < right ? -1 : left > right ? 1 : 0;
}

}  // namespace arcverify::test
