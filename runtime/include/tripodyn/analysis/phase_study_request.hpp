#pragma once
/// @file analysis/phase_study_request.hpp
/// What a phase-portrait study computes (phase_portrait_study.hpp): the
/// constraint and its parameters, the range, the grid and the trajectories.

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace tripodyn::analysis {

/// given: a VirtualConstraint the caller builds (the study's last argument), e.g. a thesis formula.
enum class ConstraintKind { frozen, linear, polynomial, lagrange, balance, given };

constexpr const char* to_string(ConstraintKind k) noexcept {
  switch (k) {
    case ConstraintKind::frozen: return "frozen";
    case ConstraintKind::linear: return "linear";
    case ConstraintKind::polynomial: return "polynomial";
    case ConstraintKind::lagrange: return "lagrange";
    case ConstraintKind::balance: return "balance";
    case ConstraintKind::given: return "given";
  }
  return "?";
}

struct PhaseStudyRequest {
  std::optional<std::vector<double>> frozen;  ///< actuated values in model order (default: M::posture)
  ConstraintKind kind = ConstraintKind::frozen;
  std::string coordinate;                   ///< constrained coordinate (all kinds but frozen)
  double gain = 0.0;                        ///< linear
  bool through_equilibrium = false;         ///< linear: s* = the frozen posture's equilibrium
  std::optional<double> s_star;             ///< linear: explicit s*
  std::vector<double> coefficients;         ///< polynomial in (s - s_ref)
  double s_ref = 0.0;
  std::optional<std::array<double, 2>> from, to;  ///< lagrange (s, q_c) ends
  std::optional<double> k3;                       ///< lagrange curvature; solved if absent and solve_k3
  bool solve_k3 = false;
  bool centre_gains = false;  ///< linear through the equilibrium: the report of the centre gains is wanted
  std::optional<std::array<double, 2>> range, rate_range;
  int grid_s = 41, grid_sd = 31;
  std::vector<std::array<double, 2>> starts;  ///< trajectories (default: around the equilibria)
  double t_end = 3.0;
};

}  // namespace tripodyn::analysis
