#pragma once
/// @file python/bind_reference_loop.hpp
/// `model._cpp_inverse_dynamics_seconds(q, qd, qdd, repeats)`: the time of
/// the plain C++ loop over a batch of states, inverse_dynamics on one
/// Data<M> into a std::vector, as a C++ program writes it (no Python, no
/// checks): the reference that bench/bench_python.py compares the bindings
/// with, measured in the same process on the same states. The fastest of
/// `repeats` passes, in seconds.

#include <pybind11/pybind11.h>

#include <algorithm>
#include <chrono>
#include <limits>
#include <vector>

#include "tripodyn/python/model_state.hpp"
#include "tripodyn/python/state_batch.hpp"
#include "tripodyn/tripodyn.hpp"

namespace tripodyn::python {

template <GeneratedModel M>
double reference_loop_seconds(ModelState<M>& model, const StateArguments<3>& in, int repeats) {
  const auto n = static_cast<std::size_t>(in.count());
  std::vector<Vector<M>> q(n), qd(n), qdd(n), tau(n);
  for (std::size_t i = 0; i < n; ++i) {
    q[i] = Eigen::Map<const Vector<M>>(in.args[0].data + i * M::nq);
    qd[i] = Eigen::Map<const Vector<M>>(in.args[1].data + i * M::nq);
    qdd[i] = Eigen::Map<const Vector<M>>(in.args[2].data + i * M::nq);
  }
  const auto data = model.new_data();
  py::gil_scoped_release unlocked;
  double best = std::numeric_limits<double>::infinity();
  for (int r = 0; r < repeats; ++r) {
    const auto start = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < n; ++i) tau[i] = inverse_dynamics(*data, q[i], qd[i], qdd[i]);
    const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
    best = std::min(best, took.count());
  }
  asm volatile("" : : "r"(tau.data()) : "memory");  // the results are used
  return best;
}

template <GeneratedModel M>
void bind_reference_loop(py::class_<ModelState<M>>& cls) {
  cls.def("_cpp_inverse_dynamics_seconds", [](ModelState<M>& m, py::handle q, py::handle qd, py::handle qdd, int repeats) {
        return reference_loop_seconds(m, state_arguments<M, 3>({q, qd, qdd}, {"q", "qd", "qdd"}), std::max(1, repeats));
      }, py::arg("q"), py::arg("qd"), py::arg("qdd"), py::arg("repeats") = 5,
      "Benchmark reference: seconds of the plain C++ loop of inverse_dynamics over the states (fastest of repeats).");
}

}  // namespace tripodyn::python
