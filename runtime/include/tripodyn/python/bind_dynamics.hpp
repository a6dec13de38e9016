#pragma once
/// @file python/bind_dynamics.hpp
/// The equations of motion as methods of a Python model: D, g, C, C q̇,
/// h = C q̇ + g, τ, the derivatives of τ and g, the energies. Each takes one
/// state or a batch (state_batch.hpp) and calls the runtime algorithm of
/// the same name on Data<M> (tripodyn.hpp), so its bits are the runtime's.

#include <pybind11/pybind11.h>

#include <array>

#include "tripodyn/python/model_state.hpp"
#include "tripodyn/python/state_batch.hpp"
#include "tripodyn/tripodyn.hpp"

namespace tripodyn::python {

template <GeneratedModel M>
void bind_dynamics_terms(py::class_<ModelState<M>>& cls) {
  constexpr py::ssize_t n = M::nq;
  using X1 = std::array<Vector<M>, 1>;
  using X2 = std::array<Vector<M>, 2>;
  using X3 = std::array<Vector<M>, 3>;
  using Out = std::array<double*, 1>;
  cls.def("mass_matrix", [](ModelState<M>& m, py::handle q) {
        return run_states(m, "mass_matrix", state_arguments<M, 1>({q}, {"q"}), std::array{matrix_shape(n, n)},
                          [](Data<M>& d, const X1& x, const Out& out) { store_row_major(mass_matrix(d, x[0]), out[0]); });
      }, py::arg("q"), "D(q), (nq, nq), symmetric; (N, nq, nq) for a batch q of shape (N, nq).");
  cls.def("gravity", [](ModelState<M>& m, py::handle q) {
        return run_states(m, "gravity", state_arguments<M, 1>({q}, {"q"}), std::array{vector_shape(n)},
                          [](Data<M>& d, const X1& x, const Out& out) { store_row_major(gravity(d, x[0]), out[0]); });
      }, py::arg("q"), "g(q) = dP/dq, (nq,).");
  cls.def("coriolis", [](ModelState<M>& m, py::handle q, py::handle qd) {
        return run_states(m, "coriolis", state_arguments<M, 2>({q, qd}, {"q", "qd"}), std::array{matrix_shape(n, n)},
                          [](Data<M>& d, const X2& x, const Out& out) {
                            store_row_major(coriolis_matrix(d, x[0], x[1]), out[0]);
                          });
      }, py::arg("q"), py::arg("qd"), "C(q, qd), (nq, nq), from the Christoffel symbols (Ddot - 2C is skew).");
  cls.def("coriolis_times_velocity", [](ModelState<M>& m, py::handle q, py::handle qd) {
        return run_states(m, "coriolis_times_velocity", state_arguments<M, 2>({q, qd}, {"q", "qd"}),
                          std::array{vector_shape(n)}, [](Data<M>& d, const X2& x, const Out& out) {
                            store_row_major(coriolis_times_velocity(d, x[0], x[1]), out[0]);
                          });
      }, py::arg("q"), py::arg("qd"), "C(q, qd) qd, (nq,).");
  cls.def("nonlinear_effects", [](ModelState<M>& m, py::handle q, py::handle qd) {
        return run_states(m, "nonlinear_effects", state_arguments<M, 2>({q, qd}, {"q", "qd"}),
                          std::array{vector_shape(n)}, [](Data<M>& d, const X2& x, const Out& out) {
                            store_row_major(nonlinear_effects(d, x[0], x[1]), out[0]);
                          });
      }, py::arg("q"), py::arg("qd"), "h = C(q, qd) qd + g(q), (nq,).");
  cls.def("inverse_dynamics", [](ModelState<M>& m, py::handle q, py::handle qd, py::handle qdd) {
        return run_states(m, "inverse_dynamics", state_arguments<M, 3>({q, qd, qdd}, {"q", "qd", "qdd"}),
                          std::array{vector_shape(n)}, [](Data<M>& d, const X3& x, const Out& out) {
                            store_row_major(inverse_dynamics(d, x[0], x[1], x[2]), out[0]);
                          });
      }, py::arg("q"), py::arg("qd"), py::arg("qdd"), "tau = D(q) qdd + C(q, qd) qd + g(q), (nq,).");
}

template <GeneratedModel M>
void bind_energies(py::class_<ModelState<M>>& cls) {
  using X2 = std::array<Vector<M>, 2>;
  cls.def("energies", [](ModelState<M>& m, py::handle q, py::handle qd) {
        return run_states(m, "energies", state_arguments<M, 2>({q, qd}, {"q", "qd"}),
                          std::array{scalar_shape(), scalar_shape()},
                          [](Data<M>& d, const X2& x, const std::array<double*, 2>& out) {
                            out[0][0] = kinetic_energy(d, x[0], x[1]);
                            out[1][0] = potential_energy(d, x[0]);
                          });
      }, py::arg("q"), py::arg("qd"),
      "(K, P): kinetic energy 1/2 qd^T D qd and potential energy; two floats, or two (N,) arrays for a batch.");
}

/// ∂τ/∂q, ∂τ/∂q̇ and ∂g/∂q, where the model emits them.
template <GeneratedModel M>
void bind_derivatives(py::class_<ModelState<M>>& cls) {
  if constexpr (DifferentiableModel<M>) {
    constexpr py::ssize_t n = M::nq;
    using X1 = std::array<Vector<M>, 1>;
    using X3 = std::array<Vector<M>, 3>;
    cls.def("inverse_dynamics_derivatives", [](ModelState<M>& m, py::handle q, py::handle qd, py::handle qdd) {
          return run_states(m, "inverse_dynamics_derivatives", state_arguments<M, 3>({q, qd, qdd}, {"q", "qd", "qdd"}),
                            std::array{matrix_shape(n, n), matrix_shape(n, n)},
                            [](Data<M>& d, const X3& x, const std::array<double*, 2>& out) {
                              inverse_dynamics_derivatives(d, x[0], x[1], x[2]);
                              store_row_major(d.dtau_dq, out[0]);
                              store_row_major(d.dtau_dqd, out[1]);
                            });
        }, py::arg("q"), py::arg("qd"), py::arg("qdd"),
        "(dtau/dq, dtau/dqd) of inverse dynamics, (nq, nq) each, the emitted derivatives (row i: tau_i).");
    cls.def("gravity_derivative", [](ModelState<M>& m, py::handle q) {
          return run_states(m, "gravity_derivative", state_arguments<M, 1>({q}, {"q"}), std::array{matrix_shape(n, n)},
                            [](Data<M>& d, const X1& x, const std::array<double*, 1>& out) {
                              store_row_major(gravity_derivative(d, x[0]), out[0]);
                            });
        }, py::arg("q"), "dg/dq, (nq, nq), symmetric.");
  }
}

}  // namespace tripodyn::python
