#include "json_to_python.hpp"

namespace py = pybind11;

namespace arcverify::python {

py::object to_python(const Json& j) {
  switch (j.type()) {
    case Json::value_t::null:
      return py::none();
    case Json::value_t::boolean:
      return py::bool_(j.get<bool>());
    case Json::value_t::number_integer:
      return py::int_(j.get<long long>());
    case Json::value_t::number_unsigned:
      return py::int_(j.get<unsigned long long>());
    case Json::value_t::number_float:
      return py::float_(j.get<double>());
    case Json::value_t::string:
      return py::str(j.get_ref<const std::string&>());
    case Json::value_t::array: {
      py::list list(j.size());
      std::size_t i = 0;
      for (const auto& v : j) list[i++] = to_python(v);
      return list;
    }
    case Json::value_t::object: {
      py::dict dict;
      for (const auto& [key, value] : j.items()) dict[py::str(key)] = to_python(value);
      return dict;
    }
    default:  // binary and discarded: never in the contract
      return py::none();
  }
}

void Columns::add_field(const std::string& name, const Json& value) {
  if (value.is_object()) {
    for (const auto& [key, inner] : value.items()) add_field(name + "." + key, inner);
    return;
  }
  auto found = columns_.find(name);
  if (found == columns_.end()) {
    order_.push_back(name);
    found = columns_.emplace(name, std::vector<py::object>(rows_, py::none())).first;
  }
  found->second.push_back(python::to_python(value));
}

void Columns::add_row(const Json& row) {
  for (const auto& [key, value] : row.items()) add_field(key, value);
  ++rows_;
  for (auto& [name, values] : columns_) {
    if (values.size() < rows_) values.push_back(py::none());
  }
}

py::dict Columns::as_dict() const {
  py::dict out;
  for (const auto& name : order_) {
    const auto& values = columns_.at(name);
    py::list list(values.size());
    for (std::size_t i = 0; i < values.size(); ++i) list[i] = values[i];
    out[py::str(name)] = std::move(list);
  }
  return out;
}

}  // namespace arcverify::python
