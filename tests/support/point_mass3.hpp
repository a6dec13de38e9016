#pragma once
// A hand-written model with the API of the generated code (GeneratedModel):
// a free point mass m, q = (x, y, z) its world position, z up, gravity
// (0, 0, -g). D = m I, C = 0, g = (0, 0, m g), P = m g z.
// Two contacts, both at the mass: "mass" and "mass_again" (the second one
// exists to make redundant contact sets: J_S = [I; I] is rank-deficient).
// J = I, Jdot qd = 0.
// Closed-form impact at "mass" with restitution e, velocity v = (vx, vy, vz),
// vz < 0: v+ = (0, 0, -e vz), impulse Lambda = m (v+ - v) = -m (vx, vy, (1+e) vz),
// kinetic energy after = e^2 m vz^2 / 2.
// Coordinate tree: three independent roots (parent = -1): D is diagonal.

#include <array>

namespace tripodyn::testing {

struct point_mass3 {
  static constexpr const char* name = "point_mass3";
  static constexpr int nq = 3;
  static constexpr int n_trig = 0;
  static constexpr int n_contacts = 2;
  static constexpr int n_params = 2;

  static constexpr std::array<const char*, nq> coordinate_names{"x", "y", "z"};
  static constexpr std::array<int, nq> parent{-1, -1, -1};
  static constexpr bool has_tree_parents = true;
  static constexpr std::array<const char*, n_contacts> contact_names{"mass", "mass_again"};

  struct Params {
    double g = 9.81;
    double m = 2.0;
  };
  /// Hand-written model: its parameter-only terms are the parameters themselves.
  using Constants = Params;
  static Constants constants(const Params& p) { return p; }
  static constexpr std::array<const char*, n_params> param_names{"g", "m"};
  static constexpr std::array<double Params::*, n_params> param_members{&Params::g, &Params::m};
  // The metadata a generated header carries (docs/generated-code.md), as if
  // the model file had made `k` and a long-valued `w` baked.
  static constexpr const char* description = "a free point mass";
  static constexpr const char* model_file = "point_mass3.yaml";  // as a generated header carries it
  static constexpr std::array<const char*, nq> coordinate_docs{"world x", "", "world z, up"};
  static constexpr std::array<const char*, 0> pinned_contacts{};
  static constexpr std::array<int, 0> passive_coordinates{};  // no passive coordinate: no two-leg-stance analysis
  struct ParameterInfo {
    const char* name;
    const char* value_text;
    double value;
    bool baked;
    const char* doc;
  };
  static constexpr std::array<ParameterInfo, 4> parameters{{{"g", "9.81", 9.81, false, "gravity"},
                                                            {"k", "3.5", 3.5, true, "spring constant"},
                                                            {"m", "2.0", 2.0, false, "point mass"},
                                                            {"w", "sqrt(2)/2 + pi/12 + 1/1000", 0.9651, true, "a long value"}}};

  struct Trig {
    std::array<double, n_trig> s, c;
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
