#pragma once
/// @file python/bind_solvers.hpp
/// Forward dynamics, its linearisation (A, B) and the impact map with the
/// contact-set resolution of thesis Table 3.8, as methods of a Python
/// model. A non-ok Outcome raises tripodyn.DynamicsError (errors.hpp).

#include <pybind11/pybind11.h>

#include <array>
#include <memory>
#include <string>

#include "tripodyn/python/bind_contacts.hpp"
#include "tripodyn/python/model_state.hpp"
#include "tripodyn/python/results.hpp"
#include "tripodyn/python/state_batch.hpp"
#include "tripodyn/tripodyn.hpp"

namespace tripodyn::python {

template <GeneratedModel M>
void bind_forward_dynamics(py::class_<ModelState<M>>& cls) {
  constexpr py::ssize_t n = M::nq;
  using X3 = std::array<Vector<M>, 3>;
  cls.def("forward_dynamics", [](ModelState<M>& m, py::handle q, py::handle qd, py::handle tau) {
        return run_states(m, "forward_dynamics", state_arguments<M, 3>({q, qd, tau}, {"q", "qd", "tau"}),
                          std::array{vector_shape(n)}, [](Data<M>& d, const X3& x, const std::array<double*, 1>& out) {
                            const Outcome r = forward_dynamics(d, x[0], x[1], x[2]);
                            store_row_major(d.qdd, out[0]);
                            return r;
                          });
      }, py::arg("q"), py::arg("qd"), py::arg("tau"),
      "qdd = D(q)^-1 (tau - C qd - g), (nq,); DynamicsError at a singular mass matrix.");
  if constexpr (DifferentiableModel<M>) {
    cls.def("linearized_forward_dynamics", [](ModelState<M>& m, py::handle q, py::handle qd, py::handle tau) {
          const auto lin = std::make_unique<LinearizationData<M>>();
          return run_states(m, "linearized_forward_dynamics", state_arguments<M, 3>({q, qd, tau}, {"q", "qd", "tau"}),
                            std::array{matrix_shape(2 * n, 2 * n), matrix_shape(2 * n, n)},
                            [&lin](Data<M>& d, const X3& x, const std::array<double*, 2>& out) {
                              const Outcome r = linearized_forward_dynamics(d, x[0], x[1], x[2], *lin);
                              store_row_major(lin->A, out[0]);
                              store_row_major(lin->B, out[1]);
                              return r;
                            });
        }, py::arg("q"), py::arg("qd"), py::arg("tau"),
        "(A, B) of d/dt (q, qd) = A (q, qd) + B tau about the state: A (2nq, 2nq), B (2nq, nq).");
  }
}

/// The candidate feet of an impact: a name or a sequence of names.
template <GeneratedModel M>
ContactSet<M> contact_set(py::handle names) {
  ContactSet<M> s;
  if (py::isinstance<py::str>(names)) return ContactSet<M>::of({contact_index<M>(names.cast<std::string>(), "contacts")});
  if (!py::isinstance<py::iterable>(names))
    throw_value_error("contacts: expected a list of contact names (" + contact_list<M>() + "), got " + given_text(names));
  for (py::handle c : names) {
    if (!py::isinstance<py::str>(c))
      throw_value_error("contacts: expected contact names (" + contact_list<M>() + "), got " + given_text(c));
    s.insert(contact_index<M>(c.cast<std::string>(), "contacts"));
  }
  return s;
}

/// A ContactSet as a mask over M::contact_names (1.0 where in the set).
template <GeneratedModel M>
void store_mask(ContactSet<M> s, double* out) {
  for (int k = 0; k < M::n_contacts; ++k) out[k] = s.contains(k) ? 1.0 : 0.0;
}

/// One impact's results into the 12 outputs of impact (names in bind_impact).
template <GeneratedModel M>
Outcome impact_kernel(Data<M>& d, const std::array<Vector<M>, 2>& x, const std::array<double*, 12>& out,
                      ContactSet<M> candidates, const ImpactOptions& opt, ImpactResult<M>& r) {
  r = resolve_impact(d, x[0], x[1], candidates, opt);
  store_row_major(r.qd_plus, out[0]);
  for (int k = 0; k < M::n_contacts; ++k) {
    const auto ku = static_cast<std::size_t>(k);
    for (int a = 0; a < 3; ++a) {
      out[1][3 * k + a] = r.impulse[ku][a];
      out[2][3 * k + a] = r.velocity_before[ku][a];
      out[3][3 * k + a] = r.velocity_after[ku][a];
    }
  }
  out[4][0] = r.kinetic_energy_before;
  out[5][0] = r.kinetic_energy_after;
  store_mask(r.active, out[6]);
  store_mask(r.contacts_after, out[7]);
  store_mask(r.impacting, out[8]);
  store_mask(r.stance_before, out[9]);
  out[10][0] = r.outcome.row;
  out[11][0] = r.consistent_sets;
  return r;
}

template <GeneratedModel M>
void bind_impact(py::class_<ModelState<M>>& cls) {
  cls.def("impact", [](ModelState<M>& m, py::handle q, py::handle qd, py::handle contacts, double e) {
        ImpactOptions opt;
        opt.restitution = finite_number(e, "e");
        if (!(e >= 0.0 && e <= 1.0)) throw_value_error("e: the restitution must be in [0, 1], got " + std::to_string(e));
        const ContactSet<M> candidates = contact_set<M>(contacts);
        const auto r = std::make_unique<ImpactResult<M>>();
        const ResultShape feet = matrix_shape(M::n_contacts, 3), one = scalar_shape(), mask = vector_shape(M::n_contacts);
        const py::tuple t = run_states(m, "impact", state_arguments<M, 2>({q, qd}, {"q", "qd"}),
                                       std::array{vector_shape(M::nq), feet, feet, feet, one, one, mask, mask, mask, mask, one, one},
                                       [&](Data<M>& d, const std::array<Vector<M>, 2>& x, const std::array<double*, 12>& out) {
                                         return impact_kernel(d, x, out, candidates, opt, *r);
                                       });
        static constexpr const char* names[] = {"qd_plus", "impulse", "velocity_before", "velocity_after",
                                                "kinetic_energy_before", "kinetic_energy_after", "active",
                                                "contacts_after", "impacting", "stance_before", "table_row",
                                                "consistent_sets"};
        py::dict result;
        const py::module_ np = py::module_::import("numpy");
        for (std::size_t i = 0; i < 12; ++i) {
          py::object v = t[i];
          if (i >= 6 && i <= 9) v = np.attr("asarray")(v, py::arg("dtype") = np.attr("bool_"));
          if (i >= 10) v = py::isinstance<py::float_>(v) ? py::object(py::int_(static_cast<long>(v.cast<double>()))) : py::object(v.attr("astype")(np.attr("int64")));
          result[names[i]] = v;
        }
        if (t[0].attr("ndim").cast<int>() == 1) result["table_description"] = r->outcome.description;
        return namespace_of(result);
      }, py::arg("q"), py::arg("qd"), py::arg("contacts"), py::arg("e") = 0.0,
      "The impact with the feet `contacts` touching the ground (thesis eq. 2.22, Table 3.8): qd_plus, the impulse "
      "and the velocities before and after per contact (n_contacts, 3), the kinetic energies, the sets as masks over "
      "contact_names (active: the feet that take an impulse), table_row; restitution e in [0, 1].");
}

}  // namespace tripodyn::python
