#pragma once
/// @file python/bind_contacts.hpp
/// The contact kinematics as methods of a Python model: a contact's world
/// position, its Jacobian and J̇ q̇, the contact named as in the model file
/// (M::contact_names).

#include <pybind11/pybind11.h>

#include <array>
#include <string>

#include "tripodyn/python/model_state.hpp"
#include "tripodyn/python/state_batch.hpp"
#include "tripodyn/tripodyn.hpp"

namespace tripodyn::python {

/// "foot_A, foot_B, foot_C", or "none".
template <GeneratedModel M>
std::string contact_list() {
  std::string s;
  for (const char* c : M::contact_names) s += (s.empty() ? "" : ", ") + std::string(c);
  return s.empty() ? "none" : s;
}

/// The index of contact `name`; ValueError naming the model's contacts otherwise.
template <GeneratedModel M>
int contact_index(const std::string& name, const char* argument = "contact") {
  for (int k = 0; k < M::n_contacts; ++k)
    if (name == M::contact_names[static_cast<std::size_t>(k)]) return k;
  throw_value_error(std::string(argument) + ": model " + M::name + " has no contact '" + name +
                    "' (contacts: " + contact_list<M>() + ")");
}

template <GeneratedModel M>
void bind_contacts(py::class_<ModelState<M>>& cls) {
  constexpr py::ssize_t n = M::nq;
  using X1 = std::array<Vector<M>, 1>;
  using X2 = std::array<Vector<M>, 2>;
  using Out = std::array<double*, 1>;
  cls.def("contact_position", [](ModelState<M>& m, const std::string& name, py::handle q) {
        const int k = contact_index<M>(name);
        return run_states(m, "contact_position", state_arguments<M, 1>({q}, {"q"}), std::array{vector_shape(3)},
                          [k](Data<M>& d, const X1& x, const Out& out) {
                            store_row_major(contact_position(d, x[0], k), out[0]);
                          });
      }, py::arg("contact"), py::arg("q"), "World position of the contact, (3,).");
  cls.def("contact_jacobian", [](ModelState<M>& m, const std::string& name, py::handle q) {
        const int k = contact_index<M>(name);
        return run_states(m, "contact_jacobian", state_arguments<M, 1>({q}, {"q"}), std::array{matrix_shape(3, n)},
                          [k](Data<M>& d, const X1& x, const Out& out) {
                            store_row_major(contact_jacobian(d, x[0], k), out[0]);
                          });
      }, py::arg("contact"), py::arg("q"), "dp/dq of the contact, (3, nq).");
  cls.def("contact_jdot_qd", [](ModelState<M>& m, const std::string& name, py::handle q, py::handle qd) {
        const int k = contact_index<M>(name);
        return run_states(m, "contact_jdot_qd", state_arguments<M, 2>({q, qd}, {"q", "qd"}), std::array{vector_shape(3)},
                          [k](Data<M>& d, const X2& x, const Out& out) {
                            store_row_major(contact_jdot_qd(d, x[0], x[1], k), out[0]);
                          });
      }, py::arg("contact"), py::arg("q"), py::arg("qd"), "Jdot qd of the contact, (3,).");
}

}  // namespace tripodyn::python
