#pragma once
/// @file model_adapter.hpp
/// ModelAdapter<M>: the registry's Model interface (model_registry.hpp)
/// implemented over any tripodyn::GeneratedModel M, by calls into the
/// generated functions and the header-only runtime.

#include <fmt/format.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "model_registry.hpp"
#include "phase_report.hpp"
#include "push_report.hpp"
#include "tripodyn/contacts.hpp"
#include "tripodyn/data.hpp"
#include "tripodyn/forward_dynamics.hpp"
#include "tripodyn/impact.hpp"
#include "tripodyn/model_concept.hpp"
#include "tripodyn/simulate.hpp"
#include "tripodyn/types.hpp"
#include "tripodyn/viewer/model_page.hpp"

namespace tripodyn::cli {

template <GeneratedModel M>
class ModelAdapter final : public Model {
 public:
  using Params = typename M::Params;
  using Vec = Vector<M>;
  using Mat = Matrix<M>;

  /// Everything the CLI shows comes from M's constants: names, docs, every
  /// parameter of the model file (runtime or baked) and the pinned feet.
  ModelAdapter() : description_(M::description), model_file_(M::model_file) {
    for (const char* c : M::pinned_contacts) pinned_.emplace_back(c);
    for (int i : M::passive_coordinates) passive_.push_back(i);
    for (int k = 0; k < M::nq; ++k)
      coordinates_.push_back({M::coordinate_names[static_cast<std::size_t>(k)], M::coordinate_docs[static_cast<std::size_t>(k)]});
    for (int k = 0; k < M::n_contacts; ++k) contacts_.push_back({M::contact_names[static_cast<std::size_t>(k)], ""});
    // runtime parameters first, in Params order (the order ParameterValues uses), then the baked ones
    for (int i = 0; i < M::n_params; ++i)
      for (const auto& mp : M::parameters)
        if (std::string_view(mp.name) == M::param_names[static_cast<std::size_t>(i)])
          parameters_.push_back({mp.name, false, mp.value, mp.value_text, mp.doc});
    for (const auto& mp : M::parameters)
      if (mp.baked) parameters_.push_back({mp.name, true, mp.value, mp.value_text, mp.doc});
  }

  std::string_view name() const override { return M::name; }
  const std::string& description() const override { return description_; }
  const std::string& model_file() const override { return model_file_; }
  int nq() const override { return M::nq; }
  const std::vector<NamedItem>& coordinates() const override { return coordinates_; }
  const std::vector<NamedItem>& contacts() const override { return contacts_; }
  const std::vector<std::string>& pinned_contacts() const override { return pinned_; }
  const std::vector<ParameterInfo>& parameters() const override { return parameters_; }

  ParameterValues default_parameters() const override {
    const Params d{};
    ParameterValues v;
    for (int i = 0; i < M::n_params; ++i) v.push_back(d.*M::param_members[static_cast<std::size_t>(i)]);
    return v;
  }

  EvalResult eval(const ParameterValues& pv, const Eigen::VectorXd& qx, const Eigen::VectorXd& qdx,
                  const Eigen::VectorXd& qddx) const override {
    const typename M::Constants consts = M::constants(params(pv));
    const Vec q = fixed(qx), qd = fixed(qdx), qdd = fixed(qddx);
    typename M::Trig t{};
    M::trig(q.data(), t);
    Mat D, C;
    Vec cqd, g, tau;
    M::mass_matrix(t, q.data(), consts, D.data());
    M::coriolis_matrix(t, q.data(), qd.data(), consts, C.data());
    M::coriolis_vector(t, q.data(), qd.data(), consts, cqd.data());
    M::gravity(t, q.data(), consts, g.data());
    M::inverse_dynamics(t, q.data(), qd.data(), qdd.data(), consts, tau.data());
    EvalResult r;
    r.D = D;
    r.C = C;
    r.Cqd = cqd;
    r.g = g;
    r.tau = tau;
    r.kinetic = M::kinetic_energy(t, q.data(), qd.data(), consts);
    r.potential = M::potential_energy(t, q.data(), consts);
    for (int k = 0; k < M::n_contacts; ++k) {
      ContactEval c;
      c.name = M::contact_names[static_cast<std::size_t>(k)];
      ContactJacobian<M> J;
      M::contact_position(k, t, q.data(), consts, c.p.data());
      M::contact_jacobian(k, t, q.data(), consts, J.data());
      M::contact_jdot_qd(k, t, q.data(), qd.data(), consts, c.jdot_qd.data());
      c.J = J;
      r.contacts.push_back(std::move(c));
    }
    return r;
  }

  SimulationOutcome simulate(const ParameterValues& pv, const SimulationRequest& req,
                             const SimulationObserver& observe) const override {
    auto data = std::make_unique<Data<M>>(params(pv));  // large for tripod15: on the heap, once per run
    const Vec q0 = fixed(req.q0), qd0 = fixed(req.qd0), tau = fixed(req.tau);
    const auto obs = [&observe](double t, const Vec& q, const Vec& qd, double E) {
      observe(t, q.data(), qd.data(), E);
    };
    const SimulationResult<M> r = tripodyn::simulate<M>(*data, q0, qd0, tau, 0.0, req.t_end, obs, req.options);
    SimulationOutcome o;
    o.ok = r.ok();
    o.invalid_argument = r.status == Status::invalid_argument;
    o.status = to_string(r.status);
    o.reason = r.reason ? r.reason : "";
    o.t_event = r.t_event;
    o.t_last_good = r.t;
    o.pivot_index = r.index;
    o.min_pivot_ratio = r.min_pivot_ratio;
    o.steps = r.steps;
    o.rhs_evaluations = r.rhs_evaluations;
    return o;
  }

  ImpactOutcome impact(const ParameterValues& pv, const ImpactRequest& req) const override {
    const Vec q = fixed(req.q), qd = fixed(req.qd);
    ContactSet<M> candidates;
    for (int k : req.contacts) candidates.insert(k);
    ImpactOptions opt;
    opt.restitution = req.e;
    auto data = std::make_unique<Data<M>>(params(pv));
    const ImpactResult<M> r = resolve_impact<M>(*data, q, qd, candidates, opt);
    ImpactOutcome o;
    o.ok = r.ok();
    o.status = to_string(r.status);
    if (r.status == Status::singular_mass_matrix && r.mass.index >= 0)
      o.reason = fmt::format("singular mass matrix at q (pivot of coordinate {})",
                             M::coordinate_names[static_cast<std::size_t>(r.mass.index)]);
    else if (r.status == Status::no_consistent_contact_set)
      o.reason =
          "no subset of the contacts gives non-negative normal impulses with no foot left moving into the "
          "ground (singular subsets skipped: " +
          std::to_string(r.singular_sets) + ")";
    else
      o.reason = o.status;
    o.qd_plus = r.qd_plus;
    const auto list = [](ContactSet<M> s) {
      std::vector<int> v;
      for (int k : s) v.push_back(k);
      return v;
    };
    for (int k : candidates) {
      o.impulse.emplace_back(k, r.impulse[static_cast<std::size_t>(k)]);
      o.velocity_before.emplace_back(k, r.velocity_before[static_cast<std::size_t>(k)]);
      o.velocity_after.emplace_back(k, r.velocity_after[static_cast<std::size_t>(k)]);
    }
    o.impacting = list(r.impacting);
    o.stance_before = list(r.stance_before);
    o.active = list(r.active);
    o.contacts_after = list(r.contacts_after);
    o.kinetic_before = r.kinetic_energy_before;
    o.kinetic_after = r.kinetic_energy_after;
    o.consistent_sets = r.consistent_sets;
    o.table_row = r.outcome.row;
    o.table_description = r.outcome.description ? r.outcome.description : "";
    return o;
  }

  const std::vector<int>& passive_coordinates() const override { return passive_; }

  Eigen::VectorXd posture() const override {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(M::nq);
    if constexpr (requires { M::posture; })
      for (int k = 0; k < M::nq; ++k) q(k) = M::posture[static_cast<std::size_t>(k)];
    return q;
  }
  viewer::Scene viewer_scene(const ParameterValues& pv, const std::vector<double>& t, const std::vector<Eigen::VectorXd>& q,
                             const std::vector<std::vector<double>>& forces, std::size_t max_rows) const override {
    if constexpr (!viewer::ViewableModel<M>) {
      throw UsageError(fmt::format("model {} was generated without frame_transforms (its model file's functions)", M::name));
    } else {
      for (const auto& x : q) fixed(x);  // nq each
      for (const auto& f : forces)
        if (f.size() != 3 * static_cast<std::size_t>(M::n_contacts))
          throw std::logic_error("foot forces of the wrong size passed to model " + std::string(M::name));
      return viewer::make_scene<M>(
          params(pv), t.size(), [&](std::size_t r) { return t[r]; }, [&](std::size_t r) { return q[r].data(); },
          [&](std::size_t r) { return forces.empty() ? nullptr : forces[r].data(); }, max_rows);
    }
  }

  nlohmann::ordered_json push(const ParameterValues& pv, const PushRequest& req) const override {
    const int passive = single_passive_coordinate("push");
    if constexpr (M::passive_coordinates.size() != 1) {
      return {};  // not reached: single_passive_coordinate threw (and no analysis is compiled for M)
    } else if constexpr (M::n_contacts == 0) {
      throw UsageError(fmt::format("push: model {} has no contact for the push to act at", M::name));
    } else {
      try {
        return run_push<M>(params(pv), passive, req);
      } catch (const analysis::AnalysisFailure& e) {  // a search or an integration that failed
        throw RuntimeFailure(e.what());
      }
    }
  }

  nlohmann::ordered_json phase_portrait(const ParameterValues& pv, const PhaseRequest& req,
                                        bool check_only) const override {
    const int passive = single_passive_coordinate("phase-portrait");
    if constexpr (M::passive_coordinates.size() != 1) {
      return {};  // not reached, as above
    } else {
      PhaseReport<M> report(params(pv), passive, req);  // checks everything before anything is written
      try {
        return check_only ? nlohmann::ordered_json() : report.run();
      } catch (const analysis::AnalysisFailure& e) {  // a search or an integration that failed
        throw RuntimeFailure(e.what());
      }
    }
  }

 private:
  static Params params(const ParameterValues& v) {
    Params p{};
    for (int i = 0; i < M::n_params && static_cast<std::size_t>(i) < v.size(); ++i)
      p.*M::param_members[static_cast<std::size_t>(i)] = v[static_cast<std::size_t>(i)];
    return p;
  }
  static Vec fixed(const Eigen::VectorXd& x) {
    if (x.size() != M::nq) throw std::logic_error("vector of the wrong size passed to model " + std::string(M::name));
    return x;
  }

  std::string description_, model_file_;
  std::vector<NamedItem> coordinates_, contacts_;
  std::vector<std::string> pinned_;
  std::vector<ParameterInfo> parameters_;
  std::vector<int> passive_;
};

}  // namespace tripodyn::cli
