#pragma once
/// @file simulation_options.hpp
/// The options and the result of simulate (simulate.hpp), without the
/// integrator: what a caller (e.g. the CLI) needs to set up a run and read
/// its outcome.

#include <cstddef>
#include <optional>
#include <string_view>

#include "tripodyn/model_concept.hpp"
#include "tripodyn/types.hpp"

namespace tripodyn {

/// The integration method.
enum class Integrator { euler, rk4, dopri5 };

inline constexpr Integrator all_integrators[] = {Integrator::euler, Integrator::rk4, Integrator::dopri5};

constexpr const char* to_string(Integrator i) noexcept {
  switch (i) {
    case Integrator::euler: return "euler";
    case Integrator::rk4: return "rk4";
    case Integrator::dopri5: return "dopri5";
  }
  return "unknown";
}

/// The integrator called `name` ("euler", "rk4", "dopri5"), or nullopt.
constexpr std::optional<Integrator> integrator_from_string(std::string_view name) noexcept {
  for (Integrator i : all_integrators)
    if (name == to_string(i)) return i;
  return std::nullopt;
}

/// The smallest relative tolerance dopri5 is given: below a few hundred
/// rounding errors of a step, the error estimate is rounding noise and the
/// step size control cannot meet it.
inline constexpr double min_relative_tolerance = 1e-14;

/// Options of simulate.
struct SimulationOptions {
  Integrator integrator = Integrator::dopri5;
  double dt = 1e-3;       ///< step (euler, rk4) or output interval (dopri5), s
  double abs_tol = 1e-10;  ///< dopri5 absolute error tolerance
  double rel_tol = 1e-10;  ///< dopri5 relative error tolerance
  double max_step = 0.0;   ///< dopri5 largest step, s (0: no limit)
  /// A pivot d_k of D at or below this times D_kk, or a D_kk at or below this
  /// times its value at the initial state, is a singular configuration
  /// (unit-invariant, sparse_ltdl.hpp).
  double relative_pivot_tolerance = 1e-8;
  /// The most integrator steps a run may take (a bound on its time: a tiny
  /// max_step or tolerance cannot make it run forever); Status::step_budget_exhausted.
  std::size_t max_steps = 20'000'000;
  /// Zoom into unresolved minima of the pivot ratio (see the file comment).
  bool resolve_pivot_dips = true;
};

/// Result of simulate (index: the failing pivot's coordinate, for singular_mass_matrix).
template <GeneratedModel M>
struct SimulationResult : Outcome {
  const char* reason = "reached the end time";
  double t = 0.0;        ///< time of (q, qd): t1 if ok, else the last good state's
  double t_event = 0.0;  ///< time at which the run stopped (singularity found), t1 if ok
  double min_pivot_ratio = 1.0;  ///< smallest pivot ratio seen at the states checked
  Vector<M> q = Vector<M>::Zero();
  Vector<M> qd = Vector<M>::Zero();
  std::size_t steps = 0;            ///< accepted steps (zoom steps not included)
  std::size_t rhs_evaluations = 0;  ///< forward-dynamics evaluations, zoom included
  std::size_t observations = 0;     ///< observer calls
  bool stopped_by_observer = false;
  /// Why the run ended, in words (more than to_string(status): also the
  /// end time reached, an observer's stop, which check failed).
  constexpr const char* what() const noexcept { return reason; }
};

/// An observer that does nothing.
struct NoObserver {
  template <class V>
  void operator()(double, const V&, const V&, double) const noexcept {}
};

}  // namespace tripodyn
