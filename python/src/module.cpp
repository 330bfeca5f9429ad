// arcverify._core: the suite's C++ behind the Python package (python/arcverify). Bad input is
// InvalidInput (a std::invalid_argument), which pybind11 raises as ValueError with its message:
// the message the command line prints after "arcverify: ".
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <fmt/format.h>
#include <cmath>

#include "arcverify/solver/certified_max.hpp"
#include "arcverify/solver/physical_limit.hpp"
#include "arcverify/solver/problem.hpp"
#include "json_to_python.hpp"
#include "run_frames.hpp"
#include "solve_case.hpp"

namespace py = pybind11;

namespace arcverify::python {
namespace {

void check_kappa(double k) {
  if (!(k >= limits::kappa_min && k <= limits::kappa_max)) {
    throw InvalidInput(fmt::format("kappa = {}: must be in [{:g}, {:g}]", k, limits::kappa_min,
                                   limits::kappa_max));
  }
}

// `arcverify solve --format json`'s "results", through the command's own function.
py::object solve(double n, double tf, double phi, double c, const std::string& methods,
                 const std::vector<std::string>& options,
                 const std::vector<std::string>& candidates) {
  cli::SolveRequest request{n, tf, phi, c, methods, options, candidates};
  return to_python(cli::solve_json(request)["results"]);
}

double physical_limit(double k) {
  check_kappa(k);
  return physical_limit_normalized(k);
}

py::tuple certified_max(double n, double k, double theta1, double theta2) {
  const int degree = checked_degree(n);
  check_kappa(k);
  if (!std::isfinite(theta1) || !std::isfinite(theta2)) {
    throw InvalidInput(
        fmt::format("theta1 = {}, theta2 = {}: must be finite numbers", theta1, theta2));
  }
  const AccelMax m = certified_max_accel_ratio(degree, k, ScaledCoefficients{theta1, theta2});
  return py::make_tuple(m.ratio, m.tau, m.error_bound);
}

}  // namespace
}  // namespace arcverify::python

PYBIND11_MODULE(_core, m) {
  using namespace arcverify::python;
  m.doc() = "The compiled core of the arcverify package: see arcverify's docstrings.";
  m.def("solve", &solve, py::arg("n"), py::arg("tf"), py::arg("phi"), py::arg("c"),
        py::arg("methods"), py::arg("options"), py::arg("candidates"));
  m.def("physical_limit", &physical_limit, py::arg("kappa"));
  m.def("certified_max", &certified_max, py::arg("n"), py::arg("kappa"), py::arg("theta1"),
        py::arg("theta2"));
  m.def("result_columns", &result_columns, py::arg("run"));
  m.def("summary_columns", &summary_columns, py::arg("run"));
  m.def("history_columns", &history_columns, py::arg("db"));
}
