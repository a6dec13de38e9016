#pragma once
/// @file python/array_arguments.hpp
/// The numpy arguments of the Python bindings, checked before anything is
/// computed. A state argument (q, q̇, q̈, τ) is a C-contiguous float64 array
/// of shape (n,) (one state) or (N, n) (a batch of N); a list or a tuple is
/// converted to one. Anything else is a ValueError that names the argument,
/// the shape expected and what was given: never a crash, never a silent
/// conversion of another dtype.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cmath>
#include <string>

namespace tripodyn::python {

namespace py = pybind11;

/// A checked array argument; `owner` keeps `data` alive.
struct ArrayArgument {
  py::object owner;
  const double* data = nullptr;
  py::ssize_t rows = -1;  ///< N of an (N, n) batch; -1 for one (n,) vector
};

[[noreturn]] inline void throw_value_error(const std::string& message) { throw py::value_error(message); }

/// "(3, 15)": the shape of a numpy array.
inline std::string shape_text(const py::detail::PyArray_Proxy* a) {
  std::string s = "(";
  for (int i = 0; i < a->nd; ++i) s += (i ? ", " : "") + std::to_string(a->dimensions[i]);
  return s + (a->nd == 1 ? ",)" : ")");
}

/// What the caller gave, for a message: "an array of dtype int64 and shape (3,)", "a str".
inline std::string given_text(py::handle h) {
  if (py::detail::npy_api::get().PyArray_Check_(h.ptr())) {
    const auto* a = py::detail::array_proxy(h.ptr());
    return "an array of dtype " + py::str(py::reinterpret_borrow<py::object>(h).attr("dtype")).cast<std::string>() +
           " and shape " + shape_text(a);
  }
  return std::string("a ") + Py_TYPE(h.ptr())->tp_name;
}

/// float64 in the machine's byte order (what the C++ code reads directly).
inline bool is_native_float64(const py::detail::PyArray_Proxy* a) {
  const auto* d = py::detail::array_descriptor_proxy(a->descr);
  constexpr char native = __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__ ? '<' : '>';
  return d->type_num == py::detail::npy_api::NPY_DOUBLE_ && (d->byteorder == '=' || d->byteorder == native || d->byteorder == '|');
}

/// The array `h` is, or a list or tuple converted to float64; null otherwise.
inline py::object as_array(py::handle h) {
  if (py::detail::npy_api::get().PyArray_Check_(h.ptr())) return py::reinterpret_borrow<py::object>(h);
  if (PyList_Check(h.ptr()) || PyTuple_Check(h.ptr()))
    return py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(h);
  return {};
}

/// An argument of trailing shape (n,): one (n,) vector, or, where `batch`
/// is allowed, an (N, n) batch. `expected` is the shape in words for the
/// message, e.g. "(15,) or (N, 15)".
inline ArrayArgument vector_argument(py::handle h, const char* name, py::ssize_t n, bool batch = true) {
  const auto refuse = [&](const std::string& why) {  // the message is made only when it is needed
    const std::string expected =
        "(" + std::to_string(n) + ",)" + (batch ? " or (N, " + std::to_string(n) + ")" : std::string());
    throw_value_error(std::string(name) + ": expected a float64 array of shape " + expected + ", got " + why);
  };
  ArrayArgument out;
  out.owner = as_array(h);
  if (!out.owner) refuse(given_text(h));
  const auto* a = py::detail::array_proxy(out.owner.ptr());
  if (!is_native_float64(a)) refuse(given_text(out.owner) + " (convert it with numpy.asarray(" + name + ", dtype=float))");
  if (a->nd == 1 && a->dimensions[0] == n) {
    out.rows = -1;
  } else if (batch && a->nd == 2 && a->dimensions[1] == n) {
    out.rows = a->dimensions[0];
  } else {
    refuse(given_text(out.owner));
  }
  constexpr int needed = py::detail::npy_api::NPY_ARRAY_C_CONTIGUOUS_ | py::detail::npy_api::NPY_ARRAY_ALIGNED_;
  if ((a->flags & needed) != needed)
    refuse("a non-contiguous or unaligned array (copy it with numpy.ascontiguousarray(" + std::string(name) + "))");
  out.data = reinterpret_cast<const double*>(a->data);
  return out;
}

/// Index of the first non-finite value of x[0..n), or -1.
inline int first_non_finite(const double* x, int n) noexcept {
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(x[i])) return i;
  return -1;
}

/// A number argument: finite, else ValueError naming it.
inline double finite_number(double x, const char* name) {
  if (!std::isfinite(x)) throw_value_error(std::string(name) + ": expected a finite number, got " + std::to_string(x));
  return x;
}

}  // namespace tripodyn::python
