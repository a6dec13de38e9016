#pragma once
/// @file phase_report.hpp
/// `tripodyn phase-portrait` as the CLI and `tripodyn reproduce` run it:
/// builds the virtual constraint from a request, finds the equilibria, and
/// writes the CSV (vector field, trajectories, level sets of the integral of
/// motion, torques) and the PNG of a thesis-style phase portrait. Requests
/// are checked completely before anything is written (UsageError).

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "plot_output.hpp"
#include "tripodyn/analysis/balance_constraint.hpp"
#include "tripodyn/analysis/balance_fold_run.hpp"
#include "tripodyn/analysis/constraint_design.hpp"

namespace tripodyn::cli {

/// given: a VirtualConstraint the caller builds (PhaseReport's last argument), e.g. a thesis formula.
enum class ConstraintKind { frozen, linear, polynomial, lagrange, balance, given };

struct PhaseRequest {
  std::optional<std::vector<double>> frozen;  ///< actuated values in model order (default: M::posture)
  ConstraintKind kind = ConstraintKind::frozen;
  std::string coordinate;                   ///< constrained coordinate (linear, polynomial, lagrange)
  double gain = 0.0;                        ///< linear
  bool through_equilibrium = false;         ///< linear: s* = the frozen posture's equilibrium
  std::optional<double> s_star;             ///< linear: explicit s*
  std::vector<double> coefficients;         ///< polynomial in (s - s_ref)
  double s_ref = 0.0;
  std::optional<std::array<double, 2>> from, to;  ///< lagrange (s, q_c) ends
  std::optional<double> k3;                       ///< lagrange curvature; solved if absent and solve_k3
  bool solve_k3 = false;
  bool centre_gains = false;
  std::optional<std::array<double, 2>> range, rate_range;
  int grid_s = 41, grid_sd = 31;
  std::vector<std::array<double, 2>> starts;  ///< trajectories (default: around the equilibria)
  std::vector<std::array<double, 2>> marks;   ///< states drawn as 'start' points on the portrait
  double t_end = 3.0;
  std::optional<std::string> out_dir;
  std::string prefix;  ///< file names (default <model>_phase)
  std::string title;   ///< plot title (default: says what the constraint is)
};

nlohmann::ordered_json eigenvalues_json(const analysis::Equilibrium& e);

/// The balance curve of a model with an emitted gravity derivative (an empty stand-in otherwise).
template <class M>
struct BalanceCurveType {
  struct None {};
  using type = None;
};
template <DifferentiableModel M>
struct BalanceCurveType<M> {
  using type = analysis::BalanceCurve<M>;
};
template <class M>
using BalanceCurveOf = typename BalanceCurveType<M>::type;

/// Bounds of the work a request implies (checked before anything is computed or written).
inline constexpr double max_grid_points = 250000;  ///< NS x NSD: about 27 MB of vector-field CSV
inline constexpr std::size_t max_starts = 100;      ///< trajectories: about 60 MB of CSV

template <GeneratedModel M>
class PhaseReport {
 public:
  using Vec = Vector<M>;

  /// `given` is the constraint of ConstraintKind::given (and must be absent otherwise).
  PhaseReport(const typename M::Params& p, int passive, PhaseRequest req,
              std::optional<analysis::VirtualConstraint<M>> given = std::nullopt)
      : p_(p), passive_(passive), req_(std::move(req)) {
    using namespace analysis;
    // frozen posture
    q_ = Vec::Zero();
    for (int i = 0; i < M::nq; ++i) q_[i] = M::posture[static_cast<std::size_t>(i)];
    if (req_.frozen) {
      if (static_cast<int>(req_.frozen->size()) != M::nq - 1)
        throw UsageError(fmt::format("--frozen: expected {} values (the actuated coordinates {} in model order), got {}",
                                     M::nq - 1, actuated_names(), req_.frozen->size()));
      for (int i = 0, j = 0; i < M::nq; ++i)
        if (i != passive_) q_[i] = (*req_.frozen)[static_cast<std::size_t>(j++)];
    }
    if (req_.kind != ConstraintKind::frozen) {
      if (req_.coordinate.empty())
        throw UsageError(fmt::format("--coordinate: the constrained coordinate is required (one of {})", actuated_names()));
      coordinate_ = -1;
      for (int i = 0; i < M::nq; ++i)
        if (req_.coordinate == M::coordinate_names[static_cast<std::size_t>(i)]) coordinate_ = i;
      if (coordinate_ < 0)
        throw UsageError(fmt::format("--coordinate: model {} has no coordinate '{}' (actuated: {})", M::name,
                                     req_.coordinate, actuated_names()));
      if (coordinate_ == passive_)
        throw UsageError(fmt::format("--coordinate: '{}' is the passive coordinate; constrain an actuated one ({})",
                                     req_.coordinate, actuated_names()));
    }
    if (req_.range && !((*req_.range)[0] < (*req_.range)[1]))
      throw UsageError("--range: LO must be < HI");
    if (req_.rate_range && !((*req_.rate_range)[0] < (*req_.rate_range)[1]))
      throw UsageError("--rate-range: LO must be < HI");
    if (req_.grid_s < 2 || req_.grid_sd < 2 || req_.grid_s > 2000 || req_.grid_sd > 2000)
      throw UsageError("--grid: NS,NSD each in [2, 2000]");
    if (static_cast<double>(req_.grid_s) * req_.grid_sd > max_grid_points)
      throw UsageError(fmt::format("--grid: {} x {} = {} arrows, about {:.3g} MB of CSV; at most {:g}", req_.grid_s,
                                   req_.grid_sd, req_.grid_s * req_.grid_sd, req_.grid_s * req_.grid_sd * 110e-6,
                                   max_grid_points));
    if (req_.starts.size() > max_starts)
      throw UsageError(fmt::format("--start: {} trajectories, at most {}", req_.starts.size(), max_starts));
    if (!(req_.t_end > 0 && req_.t_end <= 1000)) throw UsageError("--t: trajectory duration in (0, 1000] s");
    if (req_.centre_gains && !(req_.kind == ConstraintKind::linear && req_.through_equilibrium))
      throw UsageError("--centre-gains needs --constraint linear --through-equilibrium");

    // the frozen posture's equilibrium (s* of the linear constraint, and the default range's centre)
    const ReducedDynamics<M> frozen_rd(p_, VirtualConstraint<M>::frozen(passive_, q_));
    frozen_scan_ = find_equilibria(frozen_rd, -M_PI / 2, M_PI / 2);
    if (given.has_value() != (req_.kind == ConstraintKind::given))
      throw std::logic_error("PhaseReport: a given constraint goes with ConstraintKind::given, and only with it");
    switch (req_.kind) {
      case ConstraintKind::frozen:
        constraint_ = VirtualConstraint<M>::frozen(passive_, q_);
        break;
      case ConstraintKind::given:
        constraint_ = std::move(*given);
        break;
      case ConstraintKind::linear: {
        if (req_.through_equilibrium) {
          if (frozen_scan_.equilibria.empty())
            throw UsageError("--through-equilibrium: the frozen posture has no equilibrium in [-pi/2, pi/2]");
          s_star_ = frozen_scan_.equilibria.front().s;
        } else if (req_.s_star) {
          s_star_ = *req_.s_star;
        } else {
          throw UsageError("--constraint linear: give --through-equilibrium or --s-star S");
        }
        constraint_ = VirtualConstraint<M>::linear(passive_, q_, coordinate_, req_.gain, *s_star_);
        break;
      }
      case ConstraintKind::polynomial:
        if (req_.coefficients.empty()) throw UsageError("--constraint polynomial: give --coefficients c0,c1,..");
        if (req_.coefficients.size() > VirtualConstraint<M>::max_degree + 1u)
          throw UsageError(fmt::format("--coefficients: at most {} (degree {})", VirtualConstraint<M>::max_degree + 1,
                                       VirtualConstraint<M>::max_degree));
        constraint_ = VirtualConstraint<M>::polynomial(passive_, q_, coordinate_, req_.coefficients, req_.s_ref);
        break;
      case ConstraintKind::lagrange: {
        if (!req_.from || !req_.to) throw UsageError("--constraint lagrange: give --from S_A,Q_A and --to S_B,Q_B");
        if (!((*req_.from)[0] != (*req_.to)[0])) throw UsageError("--from/--to: the two values of s must differ");
        if (!req_.k3 && !req_.solve_k3) throw UsageError("--constraint lagrange: give --k3 K or --solve-k3");
        double k3 = req_.k3.value_or(0.0);
        if (req_.solve_k3) {
          k3_solutions_ = solve_k3<M>(p_, passive_, q_, coordinate_, (*req_.from)[0], (*req_.from)[1], (*req_.to)[0],
                                      (*req_.to)[1], -30.0, 30.0, 61);
          const K3Solution* best = nullptr;
          for (const auto& s : k3_solutions_)
            if (s.valid && (!best || std::fabs(s.k3) < std::fabs(best->k3))) best = &s;
          if (!best)
            throw RuntimeFailure(fmt::format(
                "--solve-k3: no k3 in [-30, 30] takes a motion from rest at {0} = {1:g} to rest at {0} = {2:g} with "
                "alpha of one sign on the way ({3} root(s) of the end condition, none valid); give --k3 K or other "
                "--from/--to",
                passive_name(), (*req_.from)[0], (*req_.to)[0], k3_solutions_.size()));
          k3 = best->k3;
          k3_ = k3;
        } else {
          k3_ = k3;
        }
        constraint_ = VirtualConstraint<M>::lagrange(passive_, q_, coordinate_, (*req_.from)[0], (*req_.from)[1],
                                                     (*req_.to)[0], (*req_.to)[1], k3);
        break;
      }
      case ConstraintKind::balance: {
        // static balance (thesis App. B.2): the coordinate keeps gamma = 0, the branch through the frozen equilibrium
        if constexpr (DifferentiableModel<M>) {
          if (frozen_scan_.equilibria.empty())
            throw UsageError("--constraint balance: the frozen posture has no equilibrium in [-pi/2, pi/2] to start the "
                             "balance curve from");
          const double s0 = frozen_scan_.equilibria.front().s;
          try {
            balance_.emplace(p_, passive_, q_, coordinate_, s0, std::max(-M_PI, s0 - 1.5), std::min(M_PI, s0 + 1.5));
          } catch (const BalanceDomainError& e) {
            throw UsageError(e.what());
          }
          constraint_ = balance_->constraint();
        } else {
          throw UsageError(fmt::format("--constraint balance: model {} has no emitted gravity derivative", M::name));
        }
        break;
      }
    }
    // range: given, else the Lagrange domain, else +-0.4 around the frozen equilibrium (or [-pi/2, pi/2])
    if (req_.range) {
      lo_ = (*req_.range)[0];
      hi_ = (*req_.range)[1];
      if (!constraint_->contains(lo_) || !constraint_->contains(hi_))
        throw UsageError(fmt::format("--range: [{}, {}] leaves the constraint's domain [{}, {}] of {}", lo_, hi_,
                                     constraint_->lower(), constraint_->upper(), passive_name()));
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
    sd_lo_ = req_.rate_range ? (*req_.rate_range)[0] : -3.0;
    sd_hi_ = req_.rate_range ? (*req_.rate_range)[1] : 3.0;
    for (const auto& st : req_.starts)
      if (!constraint_->contains(st[0]))
        throw UsageError(fmt::format("--start: s = {} is outside the constraint's domain [{}, {}] of {}", st[0],
                                     constraint_->lower(), constraint_->upper(), passive_name()));
    if (alpha_vanishes(ReducedDynamics<M>(p_, *constraint_), lo_, hi_))
      throw UsageError(fmt::format(
          "the reduced inertia alpha({0}) = (D Phi')_{0} is zero on the whole range [{1:.6g}, {2:.6g}]: at these "
          "values of the actuated coordinates ({3}) the mass matrix is singular in {0}; give other --frozen values",
          passive_name(), lo_, hi_, actuated_values()));
    if (req_.out_dir && req_.prefix.empty()) req_.prefix = std::string(M::name) + "_phase";
  }

  nlohmann::ordered_json run() {
    using namespace analysis;
    const ReducedDynamics<M> rd(p_, *constraint_);
    nlohmann::ordered_json out;
    out["model"] = M::name;
    out["passive"] = passive_name();
    nlohmann::ordered_json c;
    c["kind"] = kind_name();
    c["frozen"] = nlohmann::ordered_json::object();
    for (int i = 0; i < M::nq; ++i)
      if (i != passive_ && i != coordinate_) c["frozen"][M::coordinate_names[static_cast<std::size_t>(i)]] = q_[i];
    if (coordinate_ >= 0) c["coordinate"] = M::coordinate_names[static_cast<std::size_t>(coordinate_)];
    if (req_.kind == ConstraintKind::linear) {
      c["gain"] = req_.gain;
      c["s_star"] = *s_star_;
      c["value_at_s_star"] = q_[coordinate_];
    }
    if (req_.kind == ConstraintKind::polynomial) {
      c["coefficients"] = req_.coefficients;
      c["s_ref"] = req_.s_ref;
    }
    if (req_.kind == ConstraintKind::lagrange) {
      c["from"] = *req_.from;
      c["to"] = *req_.to;
      c["k3"] = k3_ ? nlohmann::ordered_json(*k3_) : nlohmann::ordered_json();
    }
    c["domain"] = {json_number(constraint_->lower()), json_number(constraint_->upper())};
    out["constraint"] = c;
    out["range"] = {lo_, hi_};

    EquilibriumScan scan;
    if (req_.kind == ConstraintKind::balance) {
      // gamma = 0 identically: every state at rest is an equilibrium (no isolated ones to list); alpha = 0 points only
      const CoefficientTable t = tabulate(rd, lo_, hi_, 401);
      double gmax = 0;
      for (std::size_t i = 0; i < t.size(); ++i) gmax = std::max(gmax, std::fabs(t.gamma[i]));
      for (std::size_t i = 0; i + 1 < t.size(); ++i)
        if ((t.alpha[i] < 0) != (t.alpha[i + 1] < 0))
          scan.singular.push_back(refine_root([&](double s) { return rd.coefficients(s).alpha; }, t.s[i], t.s[i + 1],
                                              t.alpha[i], t.alpha[i + 1]));
      out["every_rest_state_is_equilibrium"] = true;
      out["max_abs_gamma"] = gmax;
      nlohmann::ordered_json ends;
      for (double s : {constraint_->lower(), constraint_->upper()}) {
        Vec q, dq, ddq;
        const double s_in = s + (s == constraint_->lower() ? 1e-6 : -1e-6);
        constraint_->evaluate(s_in, q, dq, ddq);
        ends.push_back({{"s", s}, {"coordinate_value", q[coordinate_]}, {"slope_1e-6_inside", dq[coordinate_]}});
      }
      out["balance_ends"] = ends;
      if constexpr (DifferentiableModel<M>) out.update(fold_run_json());
    } else {
      scan = find_equilibria(rd, lo_, hi_);
    }
    out["equilibria"] = nlohmann::ordered_json::array();
    for (const auto& e : scan.equilibria)
      out["equilibria"].push_back({{"s", e.s},
                                   {"type", to_string(e.type)},
                                   {"eigenvalues", eigenvalues_json(e)},
                                   {"alpha", e.alpha},
                                   {"gamma_prime", e.gamma_prime}});
    out["singular"] = scan.singular;  // alpha = 0

    if (req_.centre_gains) out["centre_interval_report"] = centre_report(*s_star_);
    if (req_.centre_gains) {
      out["centre_interval"] = out["centre_interval_report"]["interval"];
      out["ends"] = out["centre_interval_report"]["ends"];
    }
    if (req_.solve_k3) {
      nlohmann::ordered_json sols = nlohmann::ordered_json::array();
      for (const auto& s : k3_solutions_)
        sols.push_back({{"k3", s.k3}, {"end_speed_squared", s.residual}, {"min_speed_squared_inside", s.min_speed_squared},
                        {"valid", s.valid}});
      out["k3"] = k3_ ? nlohmann::ordered_json(*k3_) : nlohmann::ordered_json();
      out["k3_roots"] = sols;
    }
    if (req_.out_dir) out["files"] = write_files(rd, scan);
    return out;
  }

  /// The balance curve's run through its first fold (the motion of Fig. 4.14-4.16): from 30 % into the band at
  /// a tilt rate of +0.1 for 5 s, integrated in the chart of the coordinate (analysis/balance_fold_run.hpp).
  static constexpr double fold_run_start = 0.3, fold_run_rate = 0.1, fold_run_duration = 5.0;
  nlohmann::ordered_json fold_run_json() const {
    nlohmann::ordered_json j;
    if constexpr (DifferentiableModel<M>) {
      const double s0 = balance_->lower() + fold_run_start * (balance_->upper() - balance_->lower());
      const auto run = analysis::balance_fold_run<M>(p_, *balance_, passive_, coordinate_, q_, s0, fold_run_rate,
                                                     fold_run_duration, 1e-3);
      const std::string c = M::coordinate_names[static_cast<std::size_t>(coordinate_)];
      j["fold_run"] = {{"start", {s0, fold_run_rate}}, {"duration", fold_run_duration}, {"stop", analysis::to_string(run.stop)}};
      j["fold"] = run.fold ? nlohmann::ordered_json{{"t", run.fold->t},
                                                    {passive_name(), run.fold->tilt},
                                                    {c, run.fold->coordinate},
                                                    {c + "_rate", run.fold->coordinate_rate},
                                                    {"kinetic_energy", run.fold->kinetic_energy}}
                           : nlohmann::ordered_json();
      j["max_abs_torque_" + c] = run.max_abs_torque;
      j[passive_name() + "_reverses"] = run.tilt_reverses;
    }
    return j;
  }

  std::string passive_name() const { return M::coordinate_names[static_cast<std::size_t>(passive_)]; }
  const analysis::VirtualConstraint<M>& constraint() const { return *constraint_; }
  double lower() const { return lo_; }
  double upper() const { return hi_; }

 private:
  static nlohmann::ordered_json json_number(double x) {
    return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json();
  }
  std::string actuated_values() const {
    std::string s;
    for (int i = 0; i < M::nq; ++i)
      if (i != passive_)
        s += fmt::format("{}{} = {:g}", s.empty() ? "" : ", ", M::coordinate_names[static_cast<std::size_t>(i)], q_[i]);
    return s;
  }
  std::string actuated_names() const {
    std::string s;
    for (int i = 0; i < M::nq; ++i)
      if (i != passive_) s += (s.empty() ? "" : ", ") + std::string(M::coordinate_names[static_cast<std::size_t>(i)]);
    return s;
  }
  const char* kind_name() const {
    switch (req_.kind) {
      case ConstraintKind::frozen: return "frozen";
      case ConstraintKind::linear: return "linear";
      case ConstraintKind::polynomial: return "polynomial";
      case ConstraintKind::lagrange: return "lagrange";
      case ConstraintKind::balance: return "balance";
      case ConstraintKind::given: return "given";
    }
    return "?";
  }

  nlohmann::ordered_json centre_report(double s_star) const {
    using namespace analysis;
    const CentreGains g = centre_gains<M>(p_, passive_, q_, coordinate_, s_star);
    nlohmann::ordered_json r;
    r["alpha_at_s_star"] = {{"k0", g.alpha0}, {"per_gain", g.alpha1}};
    r["gamma_prime_at_s_star"] = {{"k0", g.gp0}, {"per_gain", g.gp1}};
    r["bounded"] = g.bounded;
    r["interval"] = {json_number(g.lo), json_number(g.hi)};
    const auto end = [&](double k) {
      nlohmann::ordered_json e;
      e["gain"] = json_number(k);
      if (k == g.k_gamma)
        e["what"] =
            "gamma'(s*) = 0: the linearisation z'' + (gamma'/alpha) z = 0 has a double zero eigenvalue (degenerate; "
            "theorem B.1 decides nothing); past it gamma' changes sign, gamma'/alpha < 0 and the equilibrium is a "
            "saddle again";
      else
        e["what"] =
            "alpha(s*) = 0: the reduced inertia vanishes, the eigenvalues +-i sqrt(gamma'/alpha) grow without bound and "
            "s'' is undefined at s* (infinite torque); past it alpha changes sign and the equilibrium is a saddle";
      return e;
    };
    r["ends"] = {{"lo", end(g.lo)}, {"hi", end(g.hi)}};
    // inside the interval: frequency and the distance to the nearest alpha = 0 (the centre's usable neighbourhood)
    nlohmann::ordered_json samples = nlohmann::ordered_json::array();
    if (g.any && std::isfinite(g.lo) && std::isfinite(g.hi) && g.bounded) {
      const double near_alpha = std::isfinite(g.k_alpha) ? g.k_alpha : g.lo;
      for (double f : {1.05, 1.5, 2.0, 5.0, 20.0}) {
        double k = near_alpha * f;
        if (!(k > g.lo && k < g.hi)) continue;
        const ReducedDynamics<M> rk(p_, VirtualConstraint<M>::linear(passive_, q_, coordinate_, k, s_star));
        const EquilibriumScan sc = find_equilibria(rk, s_star - 0.5, s_star + 0.5, 2001);
        double nearest = INFINITY;
        for (double s : sc.singular) nearest = std::min(nearest, std::fabs(s - s_star));
        const Equilibrium e = equilibrium_at(rk, s_star, sc.k_tolerance);
        samples.push_back({{"gain", k},
                           {"type", to_string(e.type)},
                           {"omega", e.type == EquilibriumType::centre ? std::sqrt(e.k) : 0.0},
                           {"alpha", e.alpha},
                           {"nearest_alpha_zero", json_number(nearest)},
                           {"coordinate_swing_over_that_distance", json_number(std::fabs(k) * nearest)}});
      }
    }
    r["inside"] = samples;
    // static balance: which tilts can the coordinate hold at all (any value in [-pi, pi])
    const auto ranges = static_balance_ranges<M>(p_, passive_, q_, coordinate_, s_star - 1.0, s_star + 1.0, -M_PI, M_PI);
    nlohmann::ordered_json rj = nlohmann::ordered_json::array();
    for (const auto& [a, b] : ranges) rj.push_back({a, b});
    r["static_balance_ranges"] = rj;
    return r;
  }

  nlohmann::ordered_json write_files(const analysis::ReducedDynamics<M>& rd, const analysis::EquilibriumScan& scan) {
    using namespace analysis;
    const std::string dir = *req_.out_dir, base = dir + "/" + req_.prefix;
    const std::string s_name = passive_name();
    nlohmann::ordered_json files = nlohmann::ordered_json::array();
    // 1. trajectory starts (given, or around each equilibrium)
    std::vector<std::array<double, 2>> starts = req_.starts;
    if (starts.empty()) {
      const double ds = (hi_ - lo_) / 16;
      for (const auto& e : scan.equilibria)
        for (double off : {-3 * ds, -2 * ds, -ds, ds, 2 * ds, 3 * ds})
          if (constraint_->contains(e.s + off) && e.s + off >= lo_ && e.s + off <= hi_) starts.push_back({e.s + off, 0.0});
      if (scan.equilibria.empty())
        for (int k = 1; k < 6; ++k) starts.push_back({lo_ + (hi_ - lo_) * k / 6.0, 0.0});
      for (const auto& e : scan.equilibria)
        if (e.type == EquilibriumType::saddle) {  // the four separatrices: start just off the equilibrium along both eigenvectors
          const double l = e.eigenvalues[0].real();
          for (double sg : {-1.0, 1.0})
            for (double branch : {-1.0, 1.0}) starts.push_back({e.s + sg * 1e-4, branch * sg * 1e-4 * l});
        }
    }
    // each start: a trajectory of 2 x 1501 samples, its torques and a level set (about 0.6 MB of CSV)
    if (starts.size() > max_starts)
      throw UsageError(fmt::format(
          "the range [{:.6g}, {:.6g}] holds {} equilibria: {} trajectories around them would write about {:.3g} MB of "
          "CSV; at most {} (give a narrower --range, or --start)",
          lo_, hi_, scan.equilibria.size(), starts.size(), starts.size() * 0.6, max_starts));
    // 2. level sets of the integral of motion through the starts: s' = +-sqrt(e^-B (H - G)) along s.
    //    Without --rate-range they set the rate axis: the largest |s'| on the piece of each level set
    //    that holds its start (beyond an alpha = 0 the quadrature means nothing).
    double rate_max = 0.0;
    CsvTable levels{{"level", s_name, s_name + "_rate_plus", s_name + "_rate_minus"}, {}, {}, {}};
    {
      const double ref = scan.equilibria.empty() ? 0.5 * (lo_ + hi_) : scan.equilibria.front().s;
      const IntegralOfMotion<M> I(rd, ref, 0.0, lo_, hi_, 64);
      const int n = 241;
      std::vector<typename IntegralOfMotion<M>::Terms> terms;
      for (int i = 0; i < n; ++i) terms.push_back(I.terms(lo_ + (hi_ - lo_) * i / (n - 1)));
      std::vector<double> v(static_cast<std::size_t>(n));
      for (std::size_t k = 0; k < starts.size(); ++k) {
        const double H = I.first_integral(starts[k][0], starts[k][1]);
        // where H < G the level set does not pass: no row there, and a block end before the gap (one curve per piece)
        for (std::size_t i = 0; i < v.size(); ++i) {
          const double y = std::exp(-terms[i].B) * (H - terms[i].G);
          v[i] = y >= 0 ? std::sqrt(y) : NAN;
          if (std::isfinite(v[i])) {
            levels.rows.push_back({static_cast<double>(k), terms[i].s, v[i], -v[i]});
          } else if (!levels.rows.empty() && (levels.block_ends.empty() || levels.block_ends.back() != levels.rows.size() - 1)) {
            levels.block_ends.push_back(levels.rows.size() - 1);
          }
        }
        if (!levels.rows.empty() && (levels.block_ends.empty() || levels.block_ends.back() != levels.rows.size() - 1))
          levels.block_ends.push_back(levels.rows.size() - 1);
        const auto i0 = static_cast<std::ptrdiff_t>(std::lround((starts[k][0] - lo_) / (hi_ - lo_) * (n - 1)));
        for (std::ptrdiff_t i = std::clamp<std::ptrdiff_t>(i0, 0, n - 1); i >= 0 && std::isfinite(v[static_cast<std::size_t>(i)]); --i)
          rate_max = std::max(rate_max, v[static_cast<std::size_t>(i)]);
        for (std::ptrdiff_t i = std::clamp<std::ptrdiff_t>(i0, 0, n - 1); i < n && std::isfinite(v[static_cast<std::size_t>(i)]); ++i)
          rate_max = std::max(rate_max, v[static_cast<std::size_t>(i)]);
      }
    }
    const std::string level_csv = base + "_level_sets.csv";

    if (!req_.rate_range && rate_max > 0) {
      sd_hi_ = 1.25 * rate_max;
      sd_lo_ = -sd_hi_;
    }
    const double sx = hi_ - lo_, sy = sd_hi_ - sd_lo_;

    // 3. vector field with normalised arrows (and alpha, beta, gamma along s)
    const CoefficientTable table = tabulate(rd, lo_, hi_, static_cast<std::size_t>(req_.grid_s));
    VectorField field;
    vector_field(table, sd_lo_, sd_hi_, static_cast<std::size_t>(req_.grid_sd), field);
    CsvTable f{{s_name, s_name + "_rate", s_name + "_accel", "arrow_ds", "arrow_drate"}, {}, {}, {}};
    // arrows of one length in plot units (a fraction of each axis), drawn in data units
    const double len = 0.6 / std::min(req_.grid_s, req_.grid_sd);
    for (std::size_t i = 0; i < field.s.size(); ++i)
      for (std::size_t j = 0; j < field.sd.size(); ++j) {
        const double a = field.sdd[i * field.sd.size() + j], v = field.sd[j];
        const double u = v / sx, w = a / sy, n = std::hypot(u, w);
        const bool moves = n > 1e-9;  // at rest with gamma = 0 (round-off only) there is no direction to draw
        f.rows.push_back({field.s[i], v, a, moves ? len * u / n * sx : 0, moves ? len * w / n * sy : 0});
      }
    const std::string field_csv = base + "_field.csv";
    CsvTable coeffs{{s_name, "alpha", "beta", "gamma"}, {}, {}, {}};
    for (std::size_t i = 0; i < table.size(); ++i) coeffs.rows.push_back({table.s[i], table.alpha[i], table.beta[i], table.gamma[i]});
    const std::string coeff_csv = base + "_coefficients.csv";

    // 4. trajectories through the starts and the torques they need
    CsvTable traj{{"trajectory", "t", s_name, s_name + "_rate", s_name + "_accel"}, {}, {}, {}};
    std::vector<std::string> torque_cols{"trajectory", "t", s_name};
    for (int i = 0; i < M::nq; ++i)
      torque_cols.push_back("tau_" + std::string(M::coordinate_names[static_cast<std::size_t>(i)]));
    CsvTable torques{torque_cols, {}, {}, {}};
    nlohmann::ordered_json tj = nlohmann::ordered_json::array();
    TrajectoryOptions o;
    o.t_end = req_.t_end;
    o.dt = req_.t_end / 1500;  // fine enough that a fast lap draws as a smooth curve
    double peak_tau = 0;
    for (std::size_t k = 0; k < starts.size(); ++k) {
      for (double dir : {1.0, -1.0}) {  // forward and backward in time: the whole curve through the start
        // backward: the same equation in reversed time is s̈ = the same function, with ṡ negated
        const double sd0 = dir * starts[k][1];
        const Trajectory tr = integrate_reduced(rd, starts[k][0], sd0, o, NoForce{},
                                                [&](double, double s, double sd) {
                                                  return s < lo_ - 0.05 * sx || s > hi_ + 0.05 * sx || sd < sd_lo_ - 0.1 * sy ||
                                                         sd > sd_hi_ + 0.1 * sy;
                                                });
        for (const auto& x : tr.samples) {
          traj.rows.push_back({static_cast<double>(k), dir * x.t, x.s, dir * x.sd, x.sdd});
          if (dir > 0) {
            const Vec tau = rd.torques(x.s, x.sd, x.sdd);
            std::vector<double> row{static_cast<double>(k), x.t, x.s};
            for (int i = 0; i < M::nq; ++i) {
              row.push_back(tau[i]);
              if (i != passive_) peak_tau = std::max(peak_tau, std::fabs(tau[i]));
            }
            torques.rows.push_back(std::move(row));
          }
        }
        if (!traj.rows.empty()) traj.block_ends.push_back(traj.rows.size() - 1);
        if (dir > 0) {
          if (!torques.rows.empty()) torques.block_ends.push_back(torques.rows.size() - 1);
          tj.push_back({{"start", starts[k]}, {"stop", to_string(tr.stop)}, {"t_stop", tr.t_stop}});
        }
      }
    }
    const std::string traj_csv = base + "_trajectories.csv", torque_csv = base + "_torques.csv";

    // equilibria and singular points
    CsvTable eq{{s_name, s_name + "_rate", "kind"}, {}, {}, {}};
    for (const auto& e : scan.equilibria)
      eq.rows.push_back({e.s, 0.0, e.type == EquilibriumType::centre ? 1.0 : e.type == EquilibriumType::saddle ? -1.0 : 0.0});
    const std::string eq_csv = base + "_equilibria.csv";

    write_csv(field_csv, f);
    write_csv(coeff_csv, coeffs);
    write_csv(traj_csv, traj);
    write_csv(torque_csv, torques);
    write_csv(level_csv, levels);
    write_csv(eq_csv, eq);
    std::string singular_lines;
    for (double s : scan.singular)
      singular_lines += fmt::format("set arrow from {0},{1} to {0},{2} nohead dt 3 lw 2 lc 'red'\n", s, sd_lo_, sd_hi_);
    const std::string title = req_.title.empty() ? default_title() : req_.title;
    const std::string png = base + ".png";
    // markers only for the kinds of equilibrium present (the key lists nothing absent)
    std::string markers;
    const auto has = [&](EquilibriumType t) {
      for (const auto& e : scan.equilibria)
        if (e.type == t) return true;
      return false;
    };
    if (has(EquilibriumType::saddle))
      markers += fmt::format(", {} using 1:($3<0?$2:1/0) with points pt 7 ps 1.6 lc 'red' title 'saddle'", gnuplot_file(eq_csv));
    if (has(EquilibriumType::centre))
      markers += fmt::format(", {} using 1:($3>0?$2:1/0) with points pt 6 ps 1.8 lw 2 lc 'dark-green' title 'centre'",
                             gnuplot_file(eq_csv));
    if (has(EquilibriumType::degenerate))
      markers += fmt::format(", {} using 1:($3==0?$2:1/0) with points pt 4 ps 1.6 lc 'orange' title 'degenerate'",
                             gnuplot_file(eq_csv));
    if (!scan.singular.empty()) markers += ", NaN with lines dt 3 lw 2 lc 'red' title '{/Symbol a} = 0 (singular)'";
    std::string mark_block;  // the marked start states, as a gnuplot datablock
    if (!req_.marks.empty()) {
      mark_block = "$marks << EOD\n";
      for (const auto& m : req_.marks) mark_block += fmt::format("{},{}\n", m[0], m[1]);
      mark_block += "EOD\n";
      markers += ", $marks using 1:2 with points pt 7 ps 2 lc 'magenta' title 'start'";
    }
    const std::string s_sym = gnuplot_symbol(s_name);
    write_png(png, mark_block + fmt::format(
        "set title {}\n"
        "set xlabel {}\nset ylabel {}\nset grid\nset key outside bottom center horizontal\n"
        "set xrange [{}:{}]\nset yrange [{}:{}]\n{}"
        "plot {} using 1:2:4:5 with vectors head size screen 0.006,20 lc 'gray60' title 'normalised arrows', "
        "{} using 3:4 with lines lw 1.5 lc 'blue' title 'trajectories (dopri5)', "
        "{} using 2:3 with lines dt 2 lw 1 lc 'black' title 'level sets of I (quadrature)', "
        "{} using 2:4 with lines dt 2 lw 1 lc 'black' notitle{}\n",
        gnuplot_string(title), gnuplot_string(s_sym + " (rad)"), gnuplot_string("d" + s_sym + "/dt (rad/s)"), lo_, hi_, sd_lo_, sd_hi_, singular_lines, gnuplot_file(field_csv), gnuplot_file(traj_csv),
        gnuplot_file(level_csv), gnuplot_file(level_csv), markers));
    for (const auto& s : {png, field_csv, coeff_csv, traj_csv, torque_csv, level_csv, eq_csv}) files.push_back(s);
    peak_torque_ = peak_tau;
    trajectories_ = tj;
    return files;
  }

  std::string default_title() const {
    std::string frozen;
    for (int i = 0; i < M::nq; ++i)
      if (i != passive_ && i != coordinate_)
        frozen += fmt::format("{}{} = {}", frozen.empty() ? "" : ", ",
                              gnuplot_symbol(M::coordinate_names[static_cast<std::size_t>(i)]), gnuplot_angle(q_[i]));
    const std::string s_sym = gnuplot_symbol(passive_name());
    switch (req_.kind) {
      case ConstraintKind::frozen:
        return fmt::format("Phase portrait of the {} dynamics, actuated coordinates frozen ({})", M::name, frozen);
      case ConstraintKind::linear:
        return fmt::format("{}: {} = {} + {:.4g} ({} - {}*), {}", M::name, gnuplot_symbol(req_.coordinate),
                           gnuplot_angle(q_[coordinate_]), req_.gain, s_sym, s_sym, frozen);
      case ConstraintKind::polynomial:
        return fmt::format("{}: {} polynomial in {}, {}", M::name, gnuplot_symbol(req_.coordinate), s_sym, frozen);
      case ConstraintKind::lagrange:
        return fmt::format("{}: Lagrange motion generator (eq. 3.112), {} from {:.4g} to {:.4g}, k_3 = {:.6g}", M::name,
                           gnuplot_symbol(req_.coordinate), (*req_.from)[1], (*req_.to)[1], k3_.value_or(NAN));
      case ConstraintKind::balance:
        return fmt::format("{}: static-balance motion generator (App. B.2), {} = {}({}) keeps {} = 0, {}", M::name,
                           gnuplot_symbol(req_.coordinate), "{/Symbol Y}", s_sym, "{/Symbol g}", frozen);
      case ConstraintKind::given:
        return fmt::format("{}: {} = f({}) given by the caller, {}", M::name, gnuplot_symbol(req_.coordinate), s_sym, frozen);
    }
    return M::name;
  }

 public:
  double peak_torque() const { return peak_torque_; }
  const nlohmann::ordered_json& trajectories() const { return trajectories_; }

 private:
  typename M::Params p_;
  int passive_;
  PhaseRequest req_;
  Vec q_;
  int coordinate_ = -1;
  std::optional<double> s_star_, k3_;
  std::vector<analysis::K3Solution> k3_solutions_;
  analysis::EquilibriumScan frozen_scan_;
  std::optional<analysis::VirtualConstraint<M>> constraint_;
  std::optional<BalanceCurveOf<M>> balance_;
  double lo_ = 0, hi_ = 0, sd_lo_ = -3, sd_hi_ = 3;
  double peak_torque_ = 0;
  nlohmann::ordered_json trajectories_ = nlohmann::ordered_json::array();
};

inline nlohmann::ordered_json eigenvalues_json(const analysis::Equilibrium& e) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (const auto& l : e.eigenvalues) {
    if (l.imag() == 0.0)
      a.push_back(l.real());
    else
      a.push_back({l.real(), l.imag()});
  }
  return a;
}

}  // namespace tripodyn::cli
