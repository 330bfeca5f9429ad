#pragma once
// tests/data/general_poly_reference.csv (scripts/reference-general-poly: the general family's
// optimum to 50 digits, each with a verified KKT residual and global feasibility); its decimals
// are compared with doubles by reference_values.hpp's compare_decimal.
#include <boost/test/unit_test.hpp>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "reference_values.hpp"

namespace arcverify::test {

struct GeneralReference {
  int degree = 0;
  double kappa = 0.0;       // the double the reference was computed for, exactly
  std::string s_over_c;     // the optimum s/c, 50 digits
  Eigen::VectorXd optimum;  // its coefficients, rounded to doubles
};

inline std::vector<GeneralReference> general_references() {
  std::vector<GeneralReference> out;
  for (const auto& f :
       csv_records(ARCVERIFY_SOURCE_DIR "/tests/data/general_poly_reference.csv", "degree,", 5)) {
    GeneralReference r{std::stoi(f[0]), std::strtod(f[1].c_str(), nullptr), f[2], {}};
    std::istringstream values(f[4]);
    std::vector<double> c;
    for (std::string v; values >> v;) c.push_back(std::strtod(v.c_str(), nullptr));
    r.optimum = Eigen::Map<const Eigen::VectorXd>(c.data(), static_cast<Eigen::Index>(c.size()));
    BOOST_TEST_REQUIRE(r.optimum.size() == r.degree - 2, f[0] + "," + f[1]);
    out.push_back(r);
  }
  return out;
}

}  // namespace arcverify::test
