#pragma once
/// @file python/bind_simulate.hpp
/// simulate() as a method of a Python model: the runtime's integration
/// (simulate.hpp) from one initial state, or from each of a batch, with the
/// GIL released. The samples come back as arrays; a run that stops at a
/// singular or non-finite state is a result with ok False and its reason
/// (the samples before the stop kept), as the CLI reports it; a request the
/// runtime refuses (a step budget, tolerances) is a ValueError.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "tripodyn/python/model_state.hpp"
#include "tripodyn/python/results.hpp"
#include "tripodyn/python/state_batch.hpp"
#include "tripodyn/simulate.hpp"

namespace tripodyn::python {

/// One run: the samples (t, q, q̇, K + P) and the runtime's result.
template <GeneratedModel M>
struct SimulationRecord {
  std::vector<double> t, q, qd, energy;
  SimulationResult<M> result;
};

/// The most samples a run may keep (about 1.3 GB for tripod15): a typo in dt must not exhaust memory.
inline constexpr double max_simulation_samples = 5e6;

inline SimulationOptions simulation_options(double t_end, double dt, const std::string& integrator, double abs_tol,
                                            double rel_tol, double max_step, std::size_t max_steps) {
  SimulationOptions o;
  const auto method = integrator_from_string(integrator);
  if (!method) throw_value_error("integrator: expected 'euler', 'rk4' or 'dopri5', got '" + integrator + "'");
  o.integrator = *method;
  o.dt = finite_number(dt, "dt");
  o.abs_tol = finite_number(abs_tol, "abs_tol");
  o.rel_tol = finite_number(rel_tol, "rel_tol");
  o.max_step = finite_number(max_step, "max_step");
  o.max_steps = max_steps;
  if (const char* why = detail::invalid_simulation(0.0, finite_number(t_end, "t_end"), o)) throw_value_error(why);
  if (t_end / dt > max_simulation_samples)
    throw_value_error("dt: t_end / dt = " + std::to_string(t_end / dt) + " samples, at most " +
                      std::to_string(max_simulation_samples) + " (give a larger dt)");
  return o;
}

template <GeneratedModel M>
void simulate_one(Data<M>& data, const double* x0, const double* xd0, const double* tau, double t_end,
                  const SimulationOptions& opt, SimulationRecord<M>& rec) {
  const Vector<M> q0 = Eigen::Map<const Vector<M>>(x0), qd0 = Eigen::Map<const Vector<M>>(xd0),
                  f = Eigen::Map<const Vector<M>>(tau);
  const auto observe = [&rec](double t, const Vector<M>& q, const Vector<M>& qd, double E) {
    rec.t.push_back(t);
    rec.q.insert(rec.q.end(), q.data(), q.data() + M::nq);
    rec.qd.insert(rec.qd.end(), qd.data(), qd.data() + M::nq);
    rec.energy.push_back(E);
  };
  rec.result = simulate<M>(data, q0, qd0, f, 0.0, t_end, observe, opt);
}

template <GeneratedModel M>
py::object record_object(const SimulationRecord<M>& rec) {
  const SimulationResult<M>& r = rec.result;
  py::dict d;
  d["t"] = to_array(rec.t, 0);
  d["q"] = to_array(rec.q, M::nq);
  d["qd"] = to_array(rec.qd, M::nq);
  d["energy"] = to_array(rec.energy, 0);
  d["ok"] = r.ok();
  d["status"] = to_string(r.status);
  d["reason"] = r.what();
  d["t_event"] = r.t_event;
  d["t_last_good"] = r.t;
  d["index"] = r.index;
  d["min_pivot_ratio"] = r.min_pivot_ratio;
  d["steps"] = r.steps;
  d["rhs_evaluations"] = r.rhs_evaluations;
  return namespace_of(d);
}

template <GeneratedModel M>
void bind_simulate(py::class_<ModelState<M>>& cls) {
  cls.def("simulate", [](ModelState<M>& m, py::handle q0, py::handle qd0, py::object tau, double t_end, double dt,
                         const std::string& integrator, double abs_tol, double rel_tol, double max_step,
                         std::size_t max_steps) {
        const SimulationOptions opt = simulation_options(t_end, dt, integrator, abs_tol, rel_tol, max_step, max_steps);
        if (tau.is_none()) tau = py::module_::import("numpy").attr("zeros")(M::nq);
        const auto in = state_arguments<M, 2>({q0, qd0}, {"q0", "qd0"});
        const ArrayArgument f = vector_argument(tau, "tau", M::nq, false);
        if (first_non_finite(f.data, M::nq) >= 0) throw_value_error("tau: every value must be finite");
        for (std::size_t k = 0; k < 2; ++k)
          for (py::ssize_t i = 0; i < in.count(); ++i)
            if (first_non_finite(in.args[k].data + i * M::nq, M::nq) >= 0)
              throw_value_error(std::string(in.names[k]) + ": every value must be finite" +
                                (in.rows >= 0 ? " (state " + std::to_string(i) + " is not)" : std::string()));
        std::vector<SimulationRecord<M>> records(static_cast<std::size_t>(in.count()));
        {
          const auto data = m.new_data();
          py::gil_scoped_release unlocked;
          for (py::ssize_t i = 0; i < in.count(); ++i)
            simulate_one(*data, in.args[0].data + i * M::nq, in.args[1].data + i * M::nq, f.data, t_end, opt,
                         records[static_cast<std::size_t>(i)]);
        }
        if (in.rows < 0) return record_object(records[0]);
        py::list runs;
        for (const auto& rec : records) runs.append(record_object(rec));
        return py::object(std::move(runs));
      }, py::arg("q0"), py::arg("qd0"), py::arg("tau") = py::none(), py::arg("t_end") = 1.0, py::arg("dt") = 1e-3,
      py::arg("integrator") = "dopri5", py::arg("abs_tol") = 1e-10, py::arg("rel_tol") = 1e-10,
      py::arg("max_step") = 0.0, py::arg("max_steps") = std::size_t{20'000'000},
      "Integrates the forward dynamics from (q0, qd0) with the constant force tau (default 0) to t_end: t, q, qd, "
      "energy (K + P) at every output time (dt), ok, status, reason, t_event, steps. A batch q0, qd0 (N, nq) gives a "
      "list of N such results.");
}

}  // namespace tripodyn::python
