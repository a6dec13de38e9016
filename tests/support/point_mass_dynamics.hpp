#pragma once
// The dynamics of a free point mass m at q = (x, y, z), z up, gravity
// (0, 0, -g), with the API of the generated code: D = m I, C = 0,
// g = (0, 0, m g), P = m g z, every contact at the mass (J = I, J̇ q̇ = 0).
// The hand-written models point_mass3.hpp and the hybrid tests' ball.hpp add
// their names and contacts to it.

#include <array>

namespace tripodyn::testing {

struct PointMassDynamics {
  static constexpr int nq = 3;
  static constexpr int n_trig = 0;
  static constexpr int n_params = 2;
  static constexpr std::array<const char*, nq> coordinate_names{"x", "y", "z"};
  static constexpr std::array<int, nq> parent{-1, -1, -1};
  static constexpr bool has_tree_parents = true;
  static constexpr std::array<const char*, 0> pinned_contacts{};

  struct Params {
    double g = 9.81;
    double m = 2.0;
  };
  /// Hand-written model: its parameter-only terms are the parameters themselves.
  using Constants = Params;
  static Constants constants(const Params& p) { return p; }
  static constexpr std::array<const char*, n_params> param_names{"g", "m"};
  static constexpr std::array<double Params::*, n_params> param_members{&Params::g, &Params::m};

  struct Trig {
    std::array<double, 1> s, c;
  };
  static void trig(const double*, Trig&) {}

  static void mass_matrix(const Trig&, const double*, const Params& p, double* D) {
    for (int i = 0; i < 9; ++i) D[i] = 0.0;
    D[0] = D[4] = D[8] = p.m;
  }
  static void coriolis_matrix(const Trig&, const double*, const double*, const Params&, double* C) {
    for (int i = 0; i < 9; ++i) C[i] = 0.0;
  }
  static void coriolis_vector(const Trig&, const double*, const double*, const Params&, double* Cqd) {
    Cqd[0] = Cqd[1] = Cqd[2] = 0.0;
  }
  static void gravity(const Trig&, const double*, const Params& p, double* g) {
    g[0] = g[1] = 0.0;
    g[2] = p.m * p.g;
  }
  static void nonlinear_effects(const Trig& t, const double* q, const double*, const Params& p, double* h) {
    gravity(t, q, p, h);
  }
  static void inverse_dynamics(const Trig& t, const double* q, const double*, const double* qdd, const Params& p,
                               double* tau) {
    gravity(t, q, p, tau);
    for (int i = 0; i < 3; ++i) tau[i] += p.m * qdd[i];
  }
  static double kinetic_energy(const Trig&, const double*, const double* qd, const Params& p) {
    return 0.5 * p.m * (qd[0] * qd[0] + qd[1] * qd[1] + qd[2] * qd[2]);
  }
  static double potential_energy(const Trig&, const double* q, const Params& p) { return p.m * p.g * q[2]; }

  static void contact_position(int, const Trig&, const double* q, const Params&, double* pos) {
    for (int i = 0; i < 3; ++i) pos[i] = q[i];
  }
  static void contact_jacobian(int, const Trig&, const double*, const Params&, double* J) {
    for (int i = 0; i < 9; ++i) J[i] = 0.0;
    J[0] = J[4] = J[8] = 1.0;
  }
  static void contact_jdot_qd(int, const Trig&, const double*, const double*, const Params&, double* out) {
    out[0] = out[1] = out[2] = 0.0;
  }
};

}  // namespace tripodyn::testing
