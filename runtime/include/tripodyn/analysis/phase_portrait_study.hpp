#pragma once
/// @file analysis/phase_portrait_study.hpp
/// The phase portrait of a model with one passive coordinate s under a
/// virtual constraint (thesis §2.3, §3.2.5, Fig. 3.12-3.14, 4.10-4.16), as a
/// library call: what `tripodyn phase-portrait` and `tripodyn reproduce`
/// compute, without files or plots (those are the CLI's, phase_report.hpp).
///
///     PhasePortraitStudy<M> study(params, passive, request);  // checks the request
///     const EquilibriumScan scan = study.equilibria();
///     const auto starts = study.starts(scan);
///     const LevelSets sets = study.level_sets(starts, scan);  // integral of motion through the starts
///     const PortraitTrajectory tr = study.trajectory(starts[0], -3, 3);
///
/// The constraint comes from the request (frozen, linear through an
/// equilibrium, polynomial, the corrected Lagrange generator of eq. 3.112
/// with k3 given or solved, the static-balance curve of App. B.2) or is the
/// caller's own (ConstraintKind::given). A request that cannot be computed
/// throws PhaseStudyError (a std::invalid_argument with the reason) before
/// anything is computed; a well-formed request without an answer (no k3
/// reaches the end) throws AnalysisFailure (phase_portrait.hpp).

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "tripodyn/analysis/balance_constraint.hpp"
#include "tripodyn/analysis/constraint_design.hpp"
#include "tripodyn/analysis/integral_of_motion.hpp"
#include "tripodyn/analysis/message_text.hpp"
#include "tripodyn/analysis/phase_portrait.hpp"
#include "tripodyn/analysis/phase_study_request.hpp"

namespace tripodyn::analysis {

/// A request that cannot be computed (the message says why and what to give).
struct PhaseStudyError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

/// Bounds of the work a request implies (checked before anything is computed).
inline constexpr double max_grid_points = 250000;  ///< NS x NSD: about 27 MB of vector-field CSV
inline constexpr std::size_t max_starts = 100;      ///< trajectories: about 60 MB of CSV

/// The balance curve of a model with an emitted gravity derivative (an empty stand-in otherwise).
template <class M>
struct BalanceCurveType {
  struct None {};
  using type = None;
};
template <DifferentiableModel M>
struct BalanceCurveType<M> {
  using type = BalanceCurve<M>;
};
template <class M>
using BalanceCurveOf = typename BalanceCurveType<M>::type;

/// Level sets of the integral of motion through the starts: ṡ = ±√(e^−B (H − G)) along s.
struct LevelSets {
  struct Point {
    int level;  ///< index of the start
    double s, rate;
  };
  std::vector<Point> points;
  std::vector<std::size_t> block_ends;  ///< last point of each piece (a curve is cut where H < G)
  double rate_max = 0.0;                ///< largest |ṡ| on the piece of each level set that holds its start
};

/// One trajectory through a start, forward and backward in time, and the torques forward.
template <class M>
struct PortraitTrajectory {
  struct Sample {
    double t, s, rate, accel;
  };
  std::vector<Sample> forward, backward;  ///< backward: t < 0, in order of integration
  std::vector<Vector<M>> torques;         ///< along forward
  TrajectoryStop stop = TrajectoryStop::end_time;  ///< of the forward run
  double t_stop = 0.0;
  double peak_actuated_torque = 0.0;  ///< largest |τ_i| over the actuated coordinates, forward
};

template <GeneratedModel M>
class PhasePortraitStudy {
 public:
  using Vec = Vector<M>;

  /// `given` is the constraint of ConstraintKind::given (and must be absent otherwise).
  PhasePortraitStudy(const typename M::Params& p, int passive, PhaseStudyRequest req,
                     std::optional<VirtualConstraint<M>> given = std::nullopt)
      : p_(p), passive_(passive), req_(std::move(req)) {
    if (given.has_value() != (req_.kind == ConstraintKind::given))
      throw std::logic_error("PhasePortraitStudy: a given constraint goes with ConstraintKind::given, and only with it");
    set_posture();
    check_bounds();
    frozen_scan_ = find_equilibria(ReducedDynamics<M>(p_, VirtualConstraint<M>::frozen(passive_, q_)), -M_PI / 2, M_PI / 2);
    build_constraint(std::move(given));
    rd_.emplace(p_, *constraint_);
    set_range();
  }

  const typename M::Params& params() const noexcept { return p_; }
  const PhaseStudyRequest& request() const noexcept { return req_; }
  int passive() const noexcept { return passive_; }
  int coordinate() const noexcept { return coordinate_; }  ///< -1 for frozen
  const Vec& posture() const noexcept { return q_; }       ///< the frozen values (and s, q_c at their defaults)
  const VirtualConstraint<M>& constraint() const { return *constraint_; }
  /// The reduced dynamics under the constraint (one, built with it: its workspace is reused by every call).
  const ReducedDynamics<M>& reduced() const { return *rd_; }
  double lower() const noexcept { return lo_; }  ///< the portrait's range of s
  double upper() const noexcept { return hi_; }
  std::optional<double> s_star() const noexcept { return s_star_; }
  std::optional<double> k3() const noexcept { return k3_; }
  const std::vector<K3Solution>& k3_solutions() const noexcept { return k3_solutions_; }
  const EquilibriumScan& frozen_equilibria() const noexcept { return frozen_scan_; }
  const BalanceCurveOf<M>* balance() const noexcept { return balance_ ? &*balance_ : nullptr; }
  std::string passive_name() const { return M::coordinate_names[static_cast<std::size_t>(passive_)]; }

  /// Equilibria and α = 0 points over the range. Under the balance curve γ = 0 identically: every state at rest
  /// is an equilibrium, none is listed, and only the α = 0 points are found.
  EquilibriumScan equilibria() const {
    const ReducedDynamics<M>& rd = reduced();
    if (req_.kind != ConstraintKind::balance) return find_equilibria(rd, lo_, hi_);
    EquilibriumScan scan;
    const CoefficientTable t = tabulate(rd, lo_, hi_, 401);
    for (std::size_t i = 0; i + 1 < t.size(); ++i)
      if ((t.alpha[i] < 0) != (t.alpha[i + 1] < 0))
        scan.singular.push_back(refine_root([&](double s) { return rd.coefficients(s).alpha; }, t.s[i], t.s[i + 1],
                                            t.alpha[i], t.alpha[i + 1]));
    return scan;
  }

  /// max |γ| over the range (the balance curve: round-off only).
  double max_abs_gamma() const {
    const CoefficientTable t = tabulate(reduced(), lo_, hi_, 401);
    double gmax = 0;
    for (std::size_t i = 0; i < t.size(); ++i) gmax = std::max(gmax, std::fabs(t.gamma[i]));
    return gmax;
  }

  /// The trajectory starts: the request's, or around each equilibrium and along the four separatrices of each
  /// saddle (five across the range if there is none). Throws PhaseStudyError above max_starts.
  std::vector<std::array<double, 2>> starts(const EquilibriumScan& scan) const {
    std::vector<std::array<double, 2>> st = req_.starts;
    if (st.empty()) {
      const double ds = (hi_ - lo_) / 16;
      for (const auto& e : scan.equilibria)
        for (double off : {-3 * ds, -2 * ds, -ds, ds, 2 * ds, 3 * ds})
          if (constraint_->contains(e.s + off) && e.s + off >= lo_ && e.s + off <= hi_) st.push_back({e.s + off, 0.0});
      if (scan.equilibria.empty())
        for (int k = 1; k < 6; ++k) st.push_back({lo_ + (hi_ - lo_) * k / 6.0, 0.0});
      for (const auto& e : scan.equilibria)
        if (e.type == EquilibriumType::saddle) {  // just off the equilibrium along both eigenvectors
          const double l = e.eigenvalues[0].real();
          for (double sg : {-1.0, 1.0})
            for (double branch : {-1.0, 1.0}) st.push_back({e.s + sg * 1e-4, branch * sg * 1e-4 * l});
        }
    }
    // each start: a trajectory of 2 x 1501 samples, its torques and a level set (about 0.6 MB of CSV)
    if (st.size() > max_starts)
      throw PhaseStudyError(detail::message(
          "the range [", detail::General{lo_}, ", ", detail::General{hi_}, "] holds ", scan.equilibria.size(),
          " equilibria: ", st.size(), " trajectories around them would write about ", detail::General{st.size() * 0.6, 3},
          " MB of CSV; at most ", max_starts, " (give a narrower --range, or --start)"));
    return st;
  }

  /// Level sets of the integral of motion (integral_of_motion.hpp) through each start, on 241 points of the range.
  LevelSets level_sets(const std::vector<std::array<double, 2>>& starts, const EquilibriumScan& scan) const {
    LevelSets out;
    const double ref = scan.equilibria.empty() ? 0.5 * (lo_ + hi_) : scan.equilibria.front().s;
    const ReducedDynamics<M>& rd = reduced();
    const IntegralOfMotion<M> I(rd, ref, 0.0, lo_, hi_, 64);
    const int n = 241;
    std::vector<typename IntegralOfMotion<M>::Terms> terms;
    for (int i = 0; i < n; ++i) terms.push_back(I.terms(lo_ + (hi_ - lo_) * i / (n - 1)));
    std::vector<double> v(static_cast<std::size_t>(n));
    const auto close_piece = [&] {
      if (!out.points.empty() && (out.block_ends.empty() || out.block_ends.back() != out.points.size() - 1))
        out.block_ends.push_back(out.points.size() - 1);
    };
    for (std::size_t k = 0; k < starts.size(); ++k) {
      const double H = I.first_integral(starts[k][0], starts[k][1]);
      for (std::size_t i = 0; i < v.size(); ++i) {  // where H < G the level set does not pass: a gap
        const double y = std::exp(-terms[i].B) * (H - terms[i].G);
        v[i] = y >= 0 ? std::sqrt(y) : NAN;
        if (std::isfinite(v[i]))
          out.points.push_back({static_cast<int>(k), terms[i].s, v[i]});
        else
          close_piece();
      }
      close_piece();
      // the piece that holds the start (beyond an α = 0 the quadrature means nothing)
      const auto i0 = std::clamp<std::ptrdiff_t>(std::lround((starts[k][0] - lo_) / (hi_ - lo_) * (n - 1)), 0, n - 1);
      for (std::ptrdiff_t i = i0; i >= 0 && std::isfinite(v[static_cast<std::size_t>(i)]); --i)
        out.rate_max = std::max(out.rate_max, v[static_cast<std::size_t>(i)]);
      for (std::ptrdiff_t i = i0; i < n && std::isfinite(v[static_cast<std::size_t>(i)]); ++i)
        out.rate_max = std::max(out.rate_max, v[static_cast<std::size_t>(i)]);
    }
    return out;
  }

  /// The trajectory through `start`, forward and backward for the request's t_end (dopri5), stopped 5 % beyond
  /// the range in s and 10 % beyond [rate_lo, rate_hi]; the torques the constraint needs along the forward run.
  PortraitTrajectory<M> trajectory(const std::array<double, 2>& start, double rate_lo, double rate_hi) const {
    PortraitTrajectory<M> out;
    const ReducedDynamics<M>& rd = reduced();
    const double sx = hi_ - lo_, sy = rate_hi - rate_lo;
    TrajectoryOptions o;
    o.t_end = req_.t_end;
    o.dt = req_.t_end / 1500;  // fine enough that a fast lap draws as a smooth curve
    for (double dir : {1.0, -1.0}) {
      // backward: the same equation in reversed time is s̈ = the same function, with ṡ negated
      const Trajectory tr = integrate_reduced(rd, start[0], dir * start[1], o, NoForce{}, [&](double, double s, double sd) {
        return s < lo_ - 0.05 * sx || s > hi_ + 0.05 * sx || sd < rate_lo - 0.1 * sy || sd > rate_hi + 0.1 * sy;
      });
      auto& samples = dir > 0 ? out.forward : out.backward;
      for (const auto& x : tr.samples) samples.push_back({dir * x.t, x.s, dir * x.sd, x.sdd});
      if (dir < 0) continue;
      out.stop = tr.stop;
      out.t_stop = tr.t_stop;
      for (const auto& x : tr.samples) {
        out.torques.push_back(rd.torques(x.s, x.sd, x.sdd));
        for (int i = 0; i < M::nq; ++i)
          if (i != passive_) out.peak_actuated_torque = std::max(out.peak_actuated_torque, std::fabs(out.torques.back()[i]));
      }
    }
    return out;
  }

  std::string actuated_names() const {
    std::string s;
    for (int i = 0; i < M::nq; ++i)
      if (i != passive_) s += (s.empty() ? "" : ", ") + std::string(M::coordinate_names[static_cast<std::size_t>(i)]);
    return s;
  }

 private:
  /// q_: the frozen posture (the model's reference posture, or the request's actuated values).
  void set_posture() {
    q_ = Vec::Zero();
    for (int i = 0; i < M::nq; ++i) q_[i] = M::posture[static_cast<std::size_t>(i)];
    if (req_.frozen) {
      if (static_cast<int>(req_.frozen->size()) != M::nq - 1)
        throw PhaseStudyError(detail::message("--frozen: expected ", M::nq - 1, " values (the actuated coordinates ",
                                              actuated_names(), " in model order), got ", req_.frozen->size()));
      for (int i = 0, j = 0; i < M::nq; ++i)
        if (i != passive_) q_[i] = (*req_.frozen)[static_cast<std::size_t>(j++)];
    }
    if (req_.kind == ConstraintKind::frozen) return;
    if (req_.coordinate.empty())
      throw PhaseStudyError(detail::message("--coordinate: the constrained coordinate is required (one of ", actuated_names(), ")"));
    for (int i = 0; i < M::nq; ++i)
      if (req_.coordinate == M::coordinate_names[static_cast<std::size_t>(i)]) coordinate_ = i;
    if (coordinate_ < 0)
      throw PhaseStudyError(detail::message("--coordinate: model ", M::name, " has no coordinate '", req_.coordinate,
                                            "' (actuated: ", actuated_names(), ")"));
    if (coordinate_ == passive_)
      throw PhaseStudyError(detail::message("--coordinate: '", req_.coordinate,
                                            "' is the passive coordinate; constrain an actuated one (", actuated_names(), ")"));
  }

  void check_bounds() const {
    if (req_.range && !((*req_.range)[0] < (*req_.range)[1])) throw PhaseStudyError("--range: LO must be < HI");
    if (req_.rate_range && !((*req_.rate_range)[0] < (*req_.rate_range)[1]))
      throw PhaseStudyError("--rate-range: LO must be < HI");
    if (req_.grid_s < 2 || req_.grid_sd < 2 || req_.grid_s > 2000 || req_.grid_sd > 2000)
      throw PhaseStudyError("--grid: NS,NSD each in [2, 2000]");
    if (static_cast<double>(req_.grid_s) * req_.grid_sd > max_grid_points)
      throw PhaseStudyError(detail::message("--grid: ", req_.grid_s, " x ", req_.grid_sd, " = ", req_.grid_s * req_.grid_sd,
                                            " arrows, about ", detail::General{req_.grid_s * req_.grid_sd * 110e-6, 3},
                                            " MB of CSV; at most ", detail::General{max_grid_points}));
    if (req_.starts.size() > max_starts)
      throw PhaseStudyError(detail::message("--start: ", req_.starts.size(), " trajectories, at most ", max_starts));
    if (!(req_.t_end > 0 && req_.t_end <= 1000)) throw PhaseStudyError("--t: trajectory duration in (0, 1000] s");
    if (req_.centre_gains && !(req_.kind == ConstraintKind::linear && req_.through_equilibrium))
      throw PhaseStudyError("--centre-gains needs --constraint linear --through-equilibrium");
  }

  void build_constraint(std::optional<VirtualConstraint<M>> given) {
    switch (req_.kind) {
      case ConstraintKind::frozen: constraint_ = VirtualConstraint<M>::frozen(passive_, q_); break;
      case ConstraintKind::given: constraint_ = std::move(*given); break;
      case ConstraintKind::linear: build_linear(); break;
      case ConstraintKind::polynomial:
        if (req_.coefficients.empty()) throw PhaseStudyError("--constraint polynomial: give --coefficients c0,c1,..");
        if (req_.coefficients.size() > VirtualConstraint<M>::max_degree + 1u)
          throw PhaseStudyError(detail::message("--coefficients: at most ", VirtualConstraint<M>::max_degree + 1, " (degree ",
                                                VirtualConstraint<M>::max_degree, ")"));
        constraint_ = VirtualConstraint<M>::polynomial(passive_, q_, coordinate_, req_.coefficients, req_.s_ref);
        break;
      case ConstraintKind::lagrange: build_lagrange(); break;
      case ConstraintKind::balance: build_balance(); break;
    }
  }

  void build_linear() {
    if (req_.through_equilibrium) {
      if (frozen_scan_.equilibria.empty())
        throw PhaseStudyError("--through-equilibrium: the frozen posture has no equilibrium in [-pi/2, pi/2]");
      s_star_ = frozen_scan_.equilibria.front().s;
    } else if (req_.s_star) {
      s_star_ = *req_.s_star;
    } else {
      throw PhaseStudyError("--constraint linear: give --through-equilibrium or --s-star S");
    }
    constraint_ = VirtualConstraint<M>::linear(passive_, q_, coordinate_, req_.gain, *s_star_);
  }

  void build_lagrange() {
    if (!req_.from || !req_.to) throw PhaseStudyError("--constraint lagrange: give --from S_A,Q_A and --to S_B,Q_B");
    if (!((*req_.from)[0] != (*req_.to)[0])) throw PhaseStudyError("--from/--to: the two values of s must differ");
    if (!req_.k3 && !req_.solve_k3) throw PhaseStudyError("--constraint lagrange: give --k3 K or --solve-k3");
    k3_ = req_.k3.value_or(0.0);
    if (req_.solve_k3) {
      k3_solutions_ = solve_k3<M>(p_, passive_, q_, coordinate_, (*req_.from)[0], (*req_.from)[1], (*req_.to)[0],
                                  (*req_.to)[1], -30.0, 30.0, 61);
      const K3Solution* best = nullptr;
      for (const auto& s : k3_solutions_)
        if (s.valid && (!best || std::fabs(s.k3) < std::fabs(best->k3))) best = &s;
      if (!best)
        throw AnalysisFailure(detail::message(
            "--solve-k3: no k3 in [-30, 30] takes a motion from rest at ", passive_name(), " = ",
            detail::General{(*req_.from)[0]}, " to rest at ", passive_name(), " = ", detail::General{(*req_.to)[0]},
            " with alpha of one sign on the way (", k3_solutions_.size(),
            " root(s) of the end condition, none valid); give --k3 K or other --from/--to"));
      k3_ = best->k3;
    }
    constraint_ = VirtualConstraint<M>::lagrange(passive_, q_, coordinate_, (*req_.from)[0], (*req_.from)[1],
                                                 (*req_.to)[0], (*req_.to)[1], *k3_);
  }

  /// Static balance (thesis App. B.2): the coordinate keeps γ = 0, the branch through the frozen equilibrium.
  void build_balance() {
    if constexpr (DifferentiableModel<M>) {
      if (frozen_scan_.equilibria.empty())
        throw PhaseStudyError("--constraint balance: the frozen posture has no equilibrium in [-pi/2, pi/2] to start the "
                              "balance curve from");
      const double s0 = frozen_scan_.equilibria.front().s;
      try {
        balance_.emplace(p_, passive_, q_, coordinate_, s0, std::max(-M_PI, s0 - 1.5), std::min(M_PI, s0 + 1.5));
      } catch (const BalanceDomainError& e) {
        throw PhaseStudyError(e.what());
      }
      constraint_ = balance_->constraint();
    } else {
      throw PhaseStudyError(detail::message("--constraint balance: model ", M::name, " has no emitted gravity derivative"));
    }
  }

  /// The range: given, else the Lagrange domain, else inside the domain's ends (balance, given), else ±0.4 around
  /// the frozen equilibrium (or [−π/2, π/2]).
  void set_range() {
    if (req_.range) {
      lo_ = (*req_.range)[0];
      hi_ = (*req_.range)[1];
      if (!constraint_->contains(lo_) || !constraint_->contains(hi_))
        throw PhaseStudyError(detail::message("--range: [", lo_, ", ", hi_, "] leaves the constraint's domain [",
                                              constraint_->lower(), ", ", constraint_->upper(), "] of ", passive_name()));
    } else if (req_.kind == ConstraintKind::lagrange) {
      lo_ = constraint_->lower();
      hi_ = constraint_->upper();
    } else if (req_.kind == ConstraintKind::balance || req_.kind == ConstraintKind::given) {
      // inside the domain's ends (the balance curve's folds, where the constraint's speed is infinite)
      const double inset = 0.005 * (constraint_->upper() - constraint_->lower());
      lo_ = constraint_->lower() + inset;
      hi_ = constraint_->upper() - inset;
    } else if (!frozen_scan_.equilibria.empty()) {
      const double c = s_star_.value_or(frozen_scan_.equilibria.front().s);
      lo_ = c - 0.4;
      hi_ = c + 0.4;
    } else {
      lo_ = -M_PI / 2;
      hi_ = M_PI / 2;
    }
    for (const auto& st : req_.starts)
      if (!constraint_->contains(st[0]))
        throw PhaseStudyError(detail::message("--start: s = ", st[0], " is outside the constraint's domain [",
                                              constraint_->lower(), ", ", constraint_->upper(), "] of ", passive_name()));
    if (alpha_vanishes(reduced(), lo_, hi_)) {
      std::string values;
      for (int i = 0; i < M::nq; ++i)
        if (i != passive_)
          values += detail::message(values.empty() ? "" : ", ", M::coordinate_names[static_cast<std::size_t>(i)], " = ",
                                    detail::General{q_[i]});
      const std::string s = passive_name();
      throw PhaseStudyError(detail::message(
          "the reduced inertia alpha(", s, ") = (D Phi')_", s, " is zero on the whole range [", detail::General{lo_}, ", ",
          detail::General{hi_}, "]: at these values of the actuated coordinates (", values,
          ") the mass matrix is singular in ", s, "; give other --frozen values"));
    }
  }

  typename M::Params p_;
  int passive_;
  PhaseStudyRequest req_;
  Vec q_;
  int coordinate_ = -1;
  std::optional<double> s_star_, k3_;
  std::vector<K3Solution> k3_solutions_;
  EquilibriumScan frozen_scan_;
  std::optional<VirtualConstraint<M>> constraint_;
  std::optional<ReducedDynamics<M>> rd_;
  std::optional<BalanceCurveOf<M>> balance_;
  double lo_ = 0, hi_ = 0;
};

}  // namespace tripodyn::analysis
