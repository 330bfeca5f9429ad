#pragma once
// JSON values as Python objects: objects as dicts (in their order), arrays as lists, numbers as
// int or float (the same double, bit for bit), null as None.
#include <pybind11/pybind11.h>

#include <map>
#include <string>
#include <vector>

#include "arcverify/results/result_fields.hpp"

namespace arcverify::python {

pybind11::object to_python(const Json& j);

// Columns for a DataFrame, filled row by row: a nested object's fields flattened to
// "outer.inner"; a column absent from a row is None there. Columns in first-seen order.
class Columns {
 public:
  void add_row(const Json& row);
  // {name: [values...]} in column order.
  pybind11::dict as_dict() const;
  std::size_t rows() const { return rows_; }

 private:
  void add_field(const std::string& name, const Json& value);
  std::vector<std::string> order_;
  std::map<std::string, std::vector<pybind11::object>> columns_;
  std::size_t rows_ = 0;
};

}  // namespace arcverify::python
