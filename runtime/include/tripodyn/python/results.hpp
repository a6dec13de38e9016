#pragma once
/// @file python/results.hpp
/// The bindings' results that are more than one array (impact, simulate,
/// the analyses): a types.SimpleNamespace of numpy arrays and numbers,
/// made from C++ vectors.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <algorithm>
#include <vector>

namespace tripodyn::python {

namespace py = pybind11;

/// types.SimpleNamespace(**fields): results read as attributes (r.qd_plus).
inline py::object namespace_of(const py::dict& fields) {
  return py::module_::import("types").attr("SimpleNamespace")(**fields);
}

/// A new numpy array of shape (size / width, width), or (size,) for width 0.
inline py::array_t<double> to_array(const std::vector<double>& v, py::ssize_t width = 0) {
  const auto size = static_cast<py::ssize_t>(v.size());
  py::array_t<double> a = width > 0 ? py::array_t<double>({size / width, width}) : py::array_t<double>(size);
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

/// One field of every element of `items` as an array: column(samples, [](auto& x) { return x.t; }).
template <class Items, class Field>
py::array_t<double> column(const Items& items, Field field) {
  std::vector<double> v;
  v.reserve(items.size());
  for (const auto& x : items) v.push_back(field(x));
  return to_array(v);
}

}  // namespace tripodyn::python
