#pragma once
/// @file python/bind_phase_portrait.hpp
/// model.phase_portrait(**options): the phase portrait of the model's one
/// passive coordinate s, the actuated ones frozen or on a virtual
/// constraint (analysis/phase_portrait_study.hpp, what `tripodyn
/// phase-portrait` computes): equilibria, α β γ along s, the vector field
/// s̈(s, ṡ), the level sets of the integral of motion and the trajectories
/// through the starts with the torques the constraint needs. The options
/// are the CLI's (constraint, frozen, coordinate, gain, ...).

#include <pybind11/complex.h>
#include <pybind11/pybind11.h>

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "tripodyn/analysis/phase_portrait_study.hpp"
#include "tripodyn/python/analysis_options.hpp"
#include "tripodyn/python/model_state.hpp"
#include "tripodyn/python/results.hpp"

namespace tripodyn::python {

inline constexpr const char* phase_options =
    "constraint, frozen, coordinate, gain, through_equilibrium, s_star, coefficients, s_ref, lagrange_from, "
    "lagrange_to, k3, solve_k3, range, rate_range, grid, starts, t_end";

inline analysis::ConstraintKind constraint_kind(const std::string& name) {
  using analysis::ConstraintKind;
  for (ConstraintKind k : {ConstraintKind::frozen, ConstraintKind::linear, ConstraintKind::polynomial,
                           ConstraintKind::lagrange, ConstraintKind::balance})
    if (name == to_string(k)) return k;
  throw_value_error("phase_portrait: constraint: expected frozen, linear, polynomial, lagrange or balance, got '" +
                    name + "'");
}

/// One keyword option into the request.
inline void set_phase_option(analysis::PhaseStudyRequest& r, const std::string& k, py::handle v) {
  const char* f = "phase_portrait";
  const auto number = [&] { return finite_number(option_value<double>(v, f, k, "a number"), k.c_str()); };
  const auto numbers = [&] { return option_value<std::vector<double>>(v, f, k, "a list of numbers"); };
  if (k == "constraint") r.kind = constraint_kind(option_value<std::string>(v, f, k, "a name"));
  else if (k == "frozen") r.frozen = numbers();
  else if (k == "coordinate") r.coordinate = option_value<std::string>(v, f, k, "a coordinate name");
  else if (k == "gain") r.gain = number();
  else if (k == "through_equilibrium") r.through_equilibrium = option_value<bool>(v, f, k, "True or False");
  else if (k == "s_star") r.s_star = number();
  else if (k == "coefficients") r.coefficients = numbers();
  else if (k == "s_ref") r.s_ref = number();
  else if (k == "lagrange_from") r.from = option_pair(v, f, k);
  else if (k == "lagrange_to") r.to = option_pair(v, f, k);
  else if (k == "k3") r.k3 = number();
  else if (k == "solve_k3") r.solve_k3 = option_value<bool>(v, f, k, "True or False");
  else if (k == "range") r.range = option_pair(v, f, k);
  else if (k == "rate_range") r.rate_range = option_pair(v, f, k);
  else if (k == "starts") r.starts = option_value<std::vector<std::array<double, 2>>>(v, f, k, "a list of (s, rate) pairs");
  else if (k == "t_end") r.t_end = number();
  else if (k == "grid") {
    const auto g = option_value<std::array<int, 2>>(v, f, k, "two integers (NS, NSD)");
    r.grid_s = g[0];
    r.grid_sd = g[1];
  } else {
    unknown_option(f, k, phase_options);
  }
}

/// Everything the portrait is drawn from, computed without the GIL.
template <GeneratedModel M>
struct PhaseComputation {
  std::optional<analysis::PhasePortraitStudy<M>> study;
  analysis::EquilibriumScan scan;
  std::vector<std::array<double, 2>> starts;
  analysis::LevelSets levels;
  std::array<double, 2> rate{};
  analysis::CoefficientTable table;
  analysis::VectorField field;
  std::vector<analysis::PortraitTrajectory<M>> trajectories;

  void run(const typename M::Params& p, const analysis::PhaseStudyRequest& req) {
    study.emplace(p, M::passive_coordinates[0], req);
    scan = study->equilibria();
    starts = study->starts(scan);
    levels = study->level_sets(starts, scan);
    // the rate axis as the CLI draws it: given, else 1.25 times the level sets' largest rate, else +-3
    rate = req.rate_range ? *req.rate_range
           : levels.rate_max > 0 ? std::array<double, 2>{-1.25 * levels.rate_max, 1.25 * levels.rate_max}
                                 : std::array<double, 2>{-3.0, 3.0};
    table = analysis::tabulate(study->reduced(), study->lower(), study->upper(), static_cast<std::size_t>(req.grid_s));
    analysis::vector_field(table, rate[0], rate[1], static_cast<std::size_t>(req.grid_sd), field);
    for (const auto& s : starts) trajectories.push_back(study->trajectory(s, rate[0], rate[1]));
  }
};

inline py::list equilibria_list(const analysis::EquilibriumScan& scan) {
  py::list out;
  for (const auto& e : scan.equilibria) {
    py::dict d;
    d["s"] = e.s;
    d["type"] = to_string(e.type);
    d["alpha"] = e.alpha;
    d["gamma_prime"] = e.gamma_prime;
    d["k"] = e.k;
    d["eigenvalues"] = py::make_tuple(e.eigenvalues[0], e.eigenvalues[1]);
    out.append(namespace_of(d));
  }
  return out;
}

template <GeneratedModel M>
py::object trajectory_object(const std::array<double, 2>& start, const analysis::PortraitTrajectory<M>& tr) {
  py::dict d;
  d["start"] = py::make_tuple(start[0], start[1]);
  for (const auto* run : {&tr.forward, &tr.backward}) {
    const std::string prefix = run == &tr.forward ? "" : "backward_";
    d[(prefix + "t").c_str()] = column(*run, [](const auto& x) { return x.t; });
    d[(prefix + "s").c_str()] = column(*run, [](const auto& x) { return x.s; });
    d[(prefix + "rate").c_str()] = column(*run, [](const auto& x) { return x.rate; });
    d[(prefix + "accel").c_str()] = column(*run, [](const auto& x) { return x.accel; });
  }
  std::vector<double> torques;
  for (const auto& tau : tr.torques) torques.insert(torques.end(), tau.data(), tau.data() + M::nq);
  d["torques"] = to_array(torques, M::nq);
  d["stop"] = analysis::to_string(tr.stop);
  d["t_stop"] = tr.t_stop;
  d["peak_actuated_torque"] = tr.peak_actuated_torque;
  return namespace_of(d);
}

/// Level sets in pieces (a curve is cut where it does not pass): start index, s, rate (>= 0; -rate is the other half).
inline py::list level_set_pieces(const analysis::LevelSets& levels) {
  py::list out;
  std::size_t first = 0;
  for (std::size_t end : levels.block_ends) {
    std::vector<double> s, rate;
    for (std::size_t i = first; i <= end; ++i) {
      s.push_back(levels.points[i].s);
      rate.push_back(levels.points[i].rate);
    }
    py::dict d;
    d["start"] = levels.points[first].level;
    d["s"] = to_array(s);
    d["rate"] = to_array(rate);
    out.append(namespace_of(d));
    first = end + 1;
  }
  return out;
}

template <GeneratedModel M>
py::object phase_result(const PhaseComputation<M>& c) {
  const auto& st = *c.study;
  py::dict d;
  d["passive"] = st.passive_name();
  d["range"] = py::make_tuple(st.lower(), st.upper());
  d["rate_range"] = py::make_tuple(c.rate[0], c.rate[1]);
  d["s_star"] = st.s_star() ? py::object(py::float_(*st.s_star())) : py::object(py::none());
  d["k3"] = st.k3() ? py::object(py::float_(*st.k3())) : py::object(py::none());
  d["equilibria"] = equilibria_list(c.scan);
  d["singular"] = to_array(c.scan.singular);
  py::dict coefficients;
  coefficients["s"] = to_array(c.table.s);
  coefficients["alpha"] = to_array(c.table.alpha);
  coefficients["beta"] = to_array(c.table.beta);
  coefficients["gamma"] = to_array(c.table.gamma);
  d["coefficients"] = namespace_of(coefficients);
  py::dict field;
  field["s"] = to_array(c.field.s);
  field["rate"] = to_array(c.field.sd);
  field["accel"] = to_array(c.field.sdd, static_cast<py::ssize_t>(c.field.sd.size()));
  d["field"] = namespace_of(field);
  d["level_sets"] = level_set_pieces(c.levels);
  py::list trajectories;
  for (std::size_t k = 0; k < c.starts.size(); ++k) trajectories.append(trajectory_object<M>(c.starts[k], c.trajectories[k]));
  d["trajectories"] = trajectories;
  return namespace_of(d);
}

template <GeneratedModel M>
void bind_phase_portrait(py::class_<ModelState<M>>& cls) {
  static_assert(SinglePassiveModel<M>, "phase_portrait: the model needs one passive coordinate");
  cls.def("phase_portrait", [](ModelState<M>& m, const py::kwargs& options) {
        analysis::PhaseStudyRequest req;
        for (const auto& [key, value] : options)
          if (!value.is_none()) set_phase_option(req, py::str(key), value);
        const auto c = std::make_unique<PhaseComputation<M>>();
        try {
          py::gil_scoped_release unlocked;
          c->run(m.params(), req);
        } catch (const analysis::PhaseStudyError& e) {
          throw_value_error(std::string("phase_portrait: ") + e.what());
        } catch (const analysis::AnalysisFailure& e) {
          raise_analysis_failure("phase_portrait", e.what());
        }
        return phase_result(*c);
      },
      "The phase portrait of the passive coordinate s (the options of `tripodyn phase-portrait`: constraint='frozen' "
      "| 'linear' | 'polynomial' | 'lagrange' | 'balance', frozen=[actuated values], coordinate, gain, "
      "through_equilibrium, s_star, coefficients, s_ref, lagrange_from=(s, q), lagrange_to, k3, solve_k3, "
      "range=(lo, hi), rate_range, grid=(NS, NSD), starts=[(s, rate)], t_end): equilibria, coefficients (alpha, beta, "
      "gamma along s), field (accel on the grid s x rate), level_sets, trajectories (t, s, rate, accel, torques).");
}

}  // namespace tripodyn::python
