#pragma once
/// @file python/bind_push.hpp
/// model.push(phi0, **options): the two-leg-stance push of thesis §3.2.4
/// (analysis/push.hpp; what `tripodyn push` computes): the actuated
/// coordinates frozen, a force perpendicular to the rod at a contact for
/// `duration` seconds; the critical push f* (the thesis' Euler and dopri5)
/// and, per force, the Euler and dopri5 trajectories.

#include <pybind11/pybind11.h>

#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tripodyn/analysis/push.hpp"
#include "tripodyn/python/analysis_options.hpp"
#include "tripodyn/python/bind_contacts.hpp"
#include "tripodyn/python/model_state.hpp"
#include "tripodyn/python/results.hpp"

namespace tripodyn::python {

/// What push() computes, and its bounds (those of the CLI).
struct PushOptions {
  std::optional<std::vector<double>> frozen;  ///< actuated values in model order (default: the posture's)
  analysis::PushSetup setup;
  std::optional<double> s_upright;  ///< default: the saddle nearest to phi0 within pi
  std::vector<double> forces;
  std::string contact;  ///< default: the first
  bool critical = true;
};

inline void set_push_option(PushOptions& o, const std::string& k, py::handle v) {
  const char* f = "push";
  const auto number = [&] { return finite_number(option_value<double>(v, f, k, "a number"), k.c_str()); };
  if (k == "frozen") o.frozen = option_value<std::vector<double>>(v, f, k, "a list of numbers");
  else if (k == "rate0") o.setup.sd0 = number();
  else if (k == "duration") o.setup.duration = number();
  else if (k == "h") o.setup.h = number();
  else if (k == "steps") o.setup.steps = option_value<int>(v, f, k, "an integer");
  else if (k == "s_upright") o.s_upright = number();
  else if (k == "forces") o.forces = option_value<std::vector<double>>(v, f, k, "a list of numbers");
  else if (k == "contact") o.contact = option_value<std::string>(v, f, k, "a contact name");
  else if (k == "critical") o.critical = option_value<bool>(v, f, k, "True or False");
  else unknown_option(f, k, "frozen, rate0, duration, h, steps, s_upright, forces, contact, critical");
}

template <GeneratedModel M>
Vector<M> push_posture(const PushOptions& o, int passive) {
  Vector<M> q;
  for (int i = 0; i < M::nq; ++i) q[i] = M::posture[static_cast<std::size_t>(i)];
  if (!o.frozen) return q;
  if (static_cast<int>(o.frozen->size()) != M::nq - 1)
    throw_value_error("push: frozen: expected " + std::to_string(M::nq - 1) + " values (the actuated coordinates)");
  for (int i = 0, j = 0; i < M::nq; ++i)
    if (i != passive) q[i] = (*o.frozen)[static_cast<std::size_t>(j++)];
  return q;
}

inline void check_push_options(const PushOptions& o) {
  if (!(o.setup.h > 0) || o.setup.steps < 1 || o.setup.steps > 1000000 || !(o.setup.duration >= 0))
    throw_value_error("push: need h > 0, steps in [1, 10^6] and duration >= 0");
  if (o.forces.size() > 64 || (o.setup.steps + 1.0) * static_cast<double>(o.forces.size()) > 4e6)
    throw_value_error("push: at most 64 forces and (steps + 1) x forces <= 4e6 samples");
}

/// The saddle nearest to s0 within pi (else the first equilibrium there): the upright to push toward.
template <GeneratedModel M>
double upright_near(const analysis::ReducedDynamics<M>& rd, double s0) {
  const analysis::EquilibriumScan scan = analysis::find_equilibria(rd, s0 - M_PI, s0 + M_PI, 4001);
  if (scan.equilibria.empty())
    throw_value_error("push: the frozen posture has no equilibrium within pi of phi0 (no upright to push toward)");
  double s_up = scan.equilibria.front().s;
  for (const auto& e : scan.equilibria)
    if (e.type == analysis::EquilibriumType::saddle && std::fabs(e.s - s0) < std::fabs(s_up - s0)) s_up = e.s;
  return s_up;
}

inline py::object critical_object(const analysis::CriticalPush& euler, const analysis::CriticalPush& dopri5) {
  py::dict d;
  d["f_star_euler"] = euler.f_star;
  d["f_star_dopri5"] = dopri5.f_star;
  d["bracket_euler"] = py::make_tuple(euler.bracket_lo, euler.bracket_hi);
  d["bracket_dopri5"] = py::make_tuple(dopri5.bracket_lo, dopri5.bracket_hi);
  d["energy_residual_at_f_star"] = dopri5.residual;
  return namespace_of(d);
}

template <GeneratedModel M>
py::object push_run_object(const analysis::PushedPendulum<M>& pp, double f, const analysis::EulerRun& e,
                           const analysis::Trajectory& a) {
  py::dict d;
  d["f"] = f;
  d["euler_t"] = to_array(e.t);
  d["euler_s"] = to_array(e.s);
  d["euler_rate"] = to_array(e.sd);
  d["euler_crosses"] = e.crosses;
  d["t"] = column(a.samples, [](const auto& x) { return x.t; });
  d["s"] = column(a.samples, [](const auto& x) { return x.s; });
  d["rate"] = column(a.samples, [](const auto& x) { return x.sd; });
  bool crosses = false;
  for (const auto& x : a.samples) crosses = crosses || pp.crossed(x.s);
  d["dopri5_crosses"] = crosses;
  d["dopri5_stop"] = analysis::to_string(a.stop);
  return namespace_of(d);
}

template <GeneratedModel M>
py::object run_push(ModelState<M>& m, double phi0, const PushOptions& o) {
  using namespace analysis;
  const int passive = M::passive_coordinates[0];
  const int contact = o.contact.empty() ? 0 : contact_index<M>(o.contact);
  const ReducedDynamics<M> rd(m.params(), VirtualConstraint<M>::frozen(passive, push_posture<M>(o, passive)));
  if (alpha_vanishes(rd, phi0, phi0))
    throw_value_error("push: at the frozen values the mass matrix is singular in the passive coordinate");
  PushSetup su = o.setup;
  su.s0 = phi0;
  su.s_upright = o.s_upright ? *o.s_upright : upright_near(rd, phi0);
  const PushedPendulum<M> pp(rd, contact, su);
  std::optional<CriticalPush> ce, ca;
  std::vector<EulerRun> eulers;
  std::vector<Trajectory> accurates;
  try {
    py::gil_scoped_release unlocked;
    if (o.critical) {
      ce = pp.critical_euler(1.0, 1e-9);
      ca = pp.critical_accurate(1.0, 1e-9);
    }
    for (double f : o.forces) {
      eulers.push_back(pp.euler(f));
      accurates.push_back(pp.accurate(f, su.h * su.steps, su.h));
    }
  } catch (const AnalysisFailure& e) {
    raise_analysis_failure("push", e.what());
  }
  py::dict d;
  d["passive"] = M::coordinate_names[static_cast<std::size_t>(passive)];
  d["s_upright"] = su.s_upright;
  d["critical"] = o.critical ? critical_object(*ce, *ca) : py::object(py::none());
  py::list runs;
  for (std::size_t i = 0; i < o.forces.size(); ++i) runs.append(push_run_object(pp, o.forces[i], eulers[i], accurates[i]));
  d["runs"] = runs;
  return namespace_of(d);
}

template <GeneratedModel M>
void bind_push(py::class_<ModelState<M>>& cls) {
  static_assert(SinglePassiveModel<M> && (M::n_contacts > 0), "push: the model needs one passive coordinate and a contact");
  cls.def("push", [](ModelState<M>& m, double phi0, const py::kwargs& options) {
        PushOptions o;
        for (const auto& [key, value] : options)
          if (!value.is_none()) set_push_option(o, py::str(key), value);
        check_push_options(o);
        return run_push(m, finite_number(phi0, "phi0"), o);
      }, py::arg("phi0"),
      "The push toward upright from the passive coordinate at phi0 (options: frozen=[actuated values], rate0, "
      "duration, h, steps (the thesis' Euler), s_upright, forces=[N...], contact, critical=True): s_upright, critical "
      "(f_star_euler, f_star_dopri5, brackets), runs (per force: euler_t/s/rate, t/s/rate of dopri5, whether each "
      "crosses upright).");
}

}  // namespace tripodyn::python
