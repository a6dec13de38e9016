#pragma once
/// @file python/state_batch.hpp
/// One C++ loop for every per-state function of the bindings: its state
/// arguments (q, q̇, ...) are each one state (n,) or each a batch (N, n) of
/// the same N, and its results are one array each of shape `shape` or
/// (N, *shape). Each state is checked (finite) just before it is computed;
/// a batch runs on a Data<M> of its own with the GIL released.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <array>
#include <cmath>
#include <string>
#include <type_traits>

#include <Eigen/Core>

#include "tripodyn/python/array_arguments.hpp"
#include "tripodyn/python/errors.hpp"
#include "tripodyn/python/model_state.hpp"
#include "tripodyn/types.hpp"

namespace tripodyn::python {

/// The shape of one state's result: () a number, (a,) a vector, (a, b) a matrix.
struct ResultShape {
  int nd = 1;
  std::array<py::ssize_t, 2> dims{1, 1};
  py::ssize_t size() const noexcept { return nd == 0 ? 1 : nd == 1 ? dims[0] : dims[0] * dims[1]; }
};
inline ResultShape scalar_shape() { return {0, {1, 1}}; }
inline ResultShape vector_shape(py::ssize_t a) { return {1, {a, 1}}; }
inline ResultShape matrix_shape(py::ssize_t a, py::ssize_t b) { return {2, {a, b}}; }

/// K checked state arguments of one batch size.
template <std::size_t K>
struct StateArguments {
  std::array<ArrayArgument, K> args;
  std::array<const char*, K> names{};
  py::ssize_t rows = -1;  ///< N, or -1 for one state
  py::ssize_t count() const noexcept { return rows < 0 ? 1 : rows; }
};

template <GeneratedModel M, std::size_t K>
StateArguments<K> state_arguments(const std::array<py::handle, K>& given, const std::array<const char*, K>& names) {
  StateArguments<K> in;
  in.names = names;
  for (std::size_t k = 0; k < K; ++k) {
    in.args[k] = vector_argument(given[k], names[k], M::nq);
    if (k == 0) {
      in.rows = in.args[0].rows;
    } else if (in.args[k].rows != in.rows) {
      const auto what = [](py::ssize_t r) { return r < 0 ? std::string("one state") : std::to_string(r) + " states"; };
      throw_value_error(std::string(names[k]) + ": " + what(in.args[k].rows) + ", but " + names[0] + " is " +
                        what(in.rows) + " (give every state argument as (" + std::to_string(M::nq) + ",) or all as (N, " +
                        std::to_string(M::nq) + ") with the same N)");
    }
  }
  return in;
}

/// An uninitialised result array: `shape`, or (rows, *shape). Made by numpy's
/// C API directly: this is most of a call's overhead on one state.
inline py::array_t<double> result_array(py::ssize_t rows, const ResultShape& shape) {
  std::array<Py_intptr_t, 3> dims{};
  int nd = 0;
  if (rows >= 0) dims[static_cast<std::size_t>(nd++)] = rows;
  for (int i = 0; i < shape.nd; ++i) dims[static_cast<std::size_t>(nd++)] = shape.dims[static_cast<std::size_t>(i)];
  const auto& api = py::detail::npy_api::get();
  PyObject* descr = api.PyArray_DescrFromType_(py::detail::npy_api::NPY_DOUBLE_);  // a new reference, stolen below
  PyObject* a = api.PyArray_NewFromDescr_(api.PyArray_Type_, descr, nd, dims.data(), nullptr, nullptr, 0, nullptr);
  if (!a) throw py::error_already_set();
  return py::reinterpret_steal<py::array_t<double>>(a);
}

/// The C++ column-major matrix m into `out` in numpy's row-major order (a
/// vector as it is).
template <class Matrix>
void store_row_major(const Matrix& m, double* out) {
  using Plain = typename Matrix::PlainObject;
  constexpr int rows = Plain::RowsAtCompileTime, cols = Plain::ColsAtCompileTime;
  if constexpr (rows == 1 || cols == 1) {
    Eigen::Map<Plain>(out, m.rows(), m.cols()) = m;
  } else {
    Eigen::Map<Eigen::Matrix<double, rows, cols, Eigen::RowMajor>>(out, m.rows(), m.cols()) = m;
  }
}

/// Where a batch stopped: a state that is not finite, or a non-ok Outcome.
struct BatchStop {
  py::ssize_t row = -1;  ///< -1: it did not stop
  int argument = -1;     ///< the argument that is not finite, -1 for an Outcome
  int entry = -1;
  Outcome outcome{};
};

template <GeneratedModel M, std::size_t K>
[[noreturn]] void raise_non_finite(const StateArguments<K>& in, const BatchStop& stop) {
  const auto& a = in.args[static_cast<std::size_t>(stop.argument)];
  const double x = a.data[stop.row * M::nq + stop.entry];
  std::string message = std::string(in.names[static_cast<std::size_t>(stop.argument)]) + ": ";
  if (in.rows >= 0) message += "state " + std::to_string(stop.row) + ", ";
  message += "entry " + std::to_string(stop.entry) + " (" + M::coordinate_names[static_cast<std::size_t>(stop.entry)] +
             ") is " + py::str(py::float_(x)).cast<std::string>() + "; every value must be finite";
  throw_value_error(message);
}

/// The loop over the states of `in` (see the file comment). kernel(data, x, out)
/// computes one state, x its K arguments, out its R results; it returns an
/// Outcome (a non-ok one raises DynamicsError) or nothing.
template <GeneratedModel M, std::size_t K, std::size_t R, class Kernel>
BatchStop run_loop(Data<M>& data, const StateArguments<K>& in, const std::array<double*, R>& out,
                   const std::array<ResultShape, R>& shapes, Kernel& kernel) {
  std::array<Vector<M>, K> x;
  std::array<double*, R> row_out{};
  for (py::ssize_t i = 0; i < in.count(); ++i) {
    for (std::size_t k = 0; k < K; ++k) {
      const double* xk = in.args[k].data + i * M::nq;
      x[k] = Eigen::Map<const Vector<M>>(xk);
      if (!x[k].allFinite()) return {i, static_cast<int>(k), first_non_finite(xk, M::nq), {}};
    }
    for (std::size_t r = 0; r < R; ++r) row_out[r] = out[r] + i * shapes[r].size();
    if constexpr (std::is_void_v<decltype(kernel(data, x, row_out))>) {
      kernel(data, x, row_out);
    } else {
      const Outcome o = kernel(data, x, row_out);
      if (!o.ok()) return {i, -1, -1, o};
    }
  }
  return {};
}

/// Every state of `in` through `kernel`; the R results as arrays (one, or a tuple).
template <GeneratedModel M, std::size_t K, std::size_t R, class Kernel>
py::object run_states(ModelState<M>& model, const char* function, const StateArguments<K>& in,
                      const std::array<ResultShape, R>& shapes, Kernel&& kernel) {
  std::array<py::array_t<double>, R> results;
  std::array<double*, R> out{};
  for (std::size_t r = 0; r < R; ++r) {
    results[r] = result_array(in.rows, shapes[r]);
    out[r] = reinterpret_cast<double*>(py::detail::array_proxy(results[r].ptr())->data);
  }
  BatchStop stop;
  if (in.rows < 0) {
    stop = run_loop(model.data(), in, out, shapes, kernel);
  } else {
    const auto data = model.new_data();
    py::gil_scoped_release unlocked;
    stop = run_loop(*data, in, out, shapes, kernel);
  }
  if (stop.row >= 0 && stop.argument >= 0) raise_non_finite<M>(in, stop);
  if (stop.row >= 0) raise_dynamics_error<M>(function, stop.outcome, in.rows < 0 ? -1 : stop.row);
  const auto value = [&](std::size_t r) -> py::object {
    if (in.rows < 0 && shapes[r].nd == 0) return py::float_(out[r][0]);
    return std::move(results[r]);
  };
  if constexpr (R == 1) {
    return value(0);
  } else {
    py::tuple t(R);
    for (std::size_t r = 0; r < R; ++r) t[r] = value(r);
    return t;
  }
}

}  // namespace tripodyn::python
