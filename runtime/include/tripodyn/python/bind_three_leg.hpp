#pragma once
/// @file python/bind_three_leg.hpp
/// model.three_leg_stance(**options) on a tripod15-family model: the joint
/// torques while the back leg moves the platform in three-leg stance
/// (analysis/three_leg_stance.hpp, thesis §3.2.2-3.2.3; what `tripodyn
/// torques three-leg` computes), by the thesis' method and by the whole
/// robot's inverse dynamics with the feet pinned, static and dynamic.

#include <pybind11/pybind11.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "tripodyn/analysis/three_leg_stance.hpp"
#include "tripodyn/python/analysis_options.hpp"
#include "tripodyn/python/model_state.hpp"
#include "tripodyn/python/results.hpp"

namespace tripodyn::python {

inline void set_stance_option(analysis::ThreeLegStanceSetup& s, const std::string& k, py::handle v) {
  const char* f = "three_leg_stance";
  const auto number = [&] { return option_value<double>(v, f, k, "a number"); };
  const auto flag = [&] { return option_value<bool>(v, f, k, "True or False"); };
  if (k == "theta2_0") s.theta2_0 = number();
  else if (k == "theta3_0") s.theta3_0 = number();
  else if (k == "theta3_1") s.theta3_1 = number();
  else if (k == "duration") s.duration = number();
  else if (k == "steps") s.steps = option_value<int>(v, f, k, "an integer");
  else if (k == "hc") s.hc = number();
  else if (k == "ab_width") s.ab_width = number();
  else if (k == "push") s.push = number();
  else if (k == "back_leg_only") s.back_leg_only = flag();
  else if (k == "allow_pull") s.allow_pull = flag();
  else if (k == "knee_ab") {
    const auto knee = option_value<std::string>(v, f, k, "'up' or 'down'");
    if (knee != "up" && knee != "down") throw_value_error("three_leg_stance: knee_ab: expected 'up' or 'down', got '" + knee + "'");
    s.knee_ab = knee == "up" ? analysis::KneeBranch::up : analysis::KneeBranch::down;
  } else {
    unknown_option(f, k, "theta2_0, theta3_0, theta3_1, duration, steps, hc, ab_width, push, knee_ab, back_leg_only, allow_pull");
  }
}

/// One method's forces and torques along the samples: valid, forces (K, 9), tau (K, 9), cop (K, 2), friction, residual.
template <class Samples, class Method>
py::object stance_method(const Samples& samples, Method method) {
  std::vector<double> forces, tau, cop;
  for (const auto& smp : samples) {
    const analysis::StanceForces& s = method(smp);
    forces.insert(forces.end(), s.lambda.data(), s.lambda.data() + 9);
    tau.insert(tau.end(), s.tau.data(), s.tau.data() + 9);
    cop.insert(cop.end(), s.cop.data(), s.cop.data() + 2);
  }
  py::dict d;
  d["valid"] = column(samples, [&](const auto& x) { return method(x).valid ? 1.0 : 0.0; }).attr("astype")("bool");
  d["forces"] = to_array(forces, 9);
  d["tau"] = to_array(tau, 9);
  d["cop"] = to_array(cop, 2);
  d["friction"] = column(samples, [&](const auto& x) { return method(x).friction; });
  d["residual"] = column(samples, [&](const auto& x) { return method(x).residual; });
  return namespace_of(d);
}

template <GeneratedModel M>
py::object stance_result(const analysis::ThreeLegStanceResult<M>& r) {
  py::dict d;
  d["depth"] = r.depth;
  d["hc"] = r.hc;
  d["ab_width"] = r.ab_width;
  std::vector<double> feet;
  for (const auto& p : r.feet) feet.insert(feet.end(), p.data(), p.data() + 3);
  d["feet"] = to_array(feet, 3);
  d["platform_mass"] = r.platform_mass;
  d["gravity"] = r.gravity;
  d["total_mass"] = r.total_mass;
  d["t"] = column(r.samples, [](const auto& x) { return x.leg.t; });
  for (const char* name : {"q", "qd", "qdd"}) {
    std::vector<double> v;
    for (const auto& x : r.samples) {
      const Vector<M>& y = name[2] == 'd' ? x.qdd : name[1] == 'd' ? x.qd : x.q;
      v.insert(v.end(), y.data(), y.data() + M::nq);
    }
    d[name] = to_array(v, M::nq);
  }
  d["regular"] = column(r.samples, [](const auto& x) { return x.regular ? 1.0 : 0.0; }).attr("astype")("bool");
  d["thesis"] = stance_method(r.samples, [](const auto& x) -> const analysis::StanceForces& { return x.thesis; });
  d["full_static"] = stance_method(r.samples, [](const auto& x) -> const analysis::StanceForces& { return x.full_static; });
  d["full_dynamic"] = stance_method(r.samples, [](const auto& x) -> const analysis::StanceForces& { return x.full_dynamic; });
  return namespace_of(d);
}

template <GeneratedModel M>
void bind_three_leg(py::class_<ModelState<M>>& cls) {
  static_assert(analysis::TripodModel<M>, "three_leg: the model needs the coordinates and feet of tripod15");
  cls.def("three_leg_stance", [](ModelState<M>& m, const py::kwargs& options) {
        analysis::ThreeLegStanceSetup s;
        for (const auto& [key, value] : options)
          if (!value.is_none()) set_stance_option(s, py::str(key), value);
        if (s.steps > 100000) throw_value_error("three_leg_stance: steps: at most 10^5");
        const auto r = std::make_unique<analysis::ThreeLegStanceResult<M>>();
        {
          const typename M::Constants k = M::constants(m.params());
          py::gil_scoped_release unlocked;
          *r = analysis::three_leg_stance<M>(m.params(), k, s);
        }
        if (r->error == analysis::StanceError::bad_setup) throw_value_error("three_leg_stance: " + r->message);
        if (!r->ok()) raise_analysis_failure("three_leg_stance", r->message);
        return stance_result(*r);
      },
      "Torques of three-leg stance while leg C moves the platform (options of `tripodyn torques three-leg`: theta2_0, "
      "theta3_0, theta3_1, duration, steps, hc, ab_width, push, knee_ab='up' | 'down', back_leg_only, allow_pull): t, "
      "q, qd, qdd, feet, and per method (thesis, full_static, full_dynamic) valid, forces (K, 9: ground on feet A, B, "
      "C), tau (K, 9: legs A, B, C), cop, friction, residual.");
}

}  // namespace tripodyn::python
