#pragma once
// A hand-written model with the API of the generated code (GeneratedModel):
// the thesis' simple two-leg-stance model (thesis eq. 3.15-3.18), written in
// closed form so that the runtime can be tested before the generator exists.
//
// A point mass m on a massless telescopic rod of length d that turns by phi1
// about the world x axis; q = (d, phi1) in the thesis' order, z up, gravity
// (0, 0, -g). The mass sits at p = Rx(phi1) (0, 0, d) = (0, -d sin phi1, d cos phi1).
//   D  = diag(m, m d^2)
//   C  = [[0, -m d phi1dot], [m d phi1dot, m d ddot]]   (Christoffel form)
//   C qd = (-m d phi1dot^2, 2 m d ddot phi1dot)
//   g  = (m g cos phi1, -m g d sin phi1),  P = m g d cos phi1
// so that (eq. 3.17, 3.18)
//   m dddot - m d phi1dot^2 + m g cos phi1 = f,
//   m d^2 phi1ddot + 2 m d ddot phi1dot - m g d sin phi1 = 0.
// Contact "tip" at the mass:
//   J = [[0, 0], [-s, -d c], [c, -d s]]                  (s, c = sin, cos phi1)
//   Jdot qd = (0, -2 ddot phi1dot c + d s phi1dot^2, -2 ddot phi1dot s - d c phi1dot^2).
// Coordinate tree: phi1 (row P1) is the parent of d (row P2); in the thesis'
// order q = (d, phi1) that is parent = {1, -1}, not topological, so
// has_tree_parents = false and the runtime uses its dense factorisation.
// D is singular at d = 0.

#include <array>
#include <cmath>

namespace tripodyn::testing {

struct closed_form_pendulum2 {
  static constexpr const char* name = "closed_form_pendulum2";
  static constexpr int nq = 2;
  static constexpr int n_trig = 1;
  static constexpr int n_contacts = 1;
  static constexpr int n_params = 2;

  static constexpr std::array<const char*, nq> coordinate_names{"d", "phi1"};
  static constexpr std::array<int, nq> parent{1, -1};
  static constexpr bool has_tree_parents = false;
  static constexpr std::array<const char*, n_contacts> contact_names{"tip"};
  static constexpr std::array<const char*, 0> pinned_contacts{};  // no foot outside the contacts

  struct Params {
    double g = 9.81;
    double m = 1.0;
  };
  /// Hand-written model: its parameter-only terms are the parameters themselves.
  using Constants = Params;
  static Constants constants(const Params& p) { return p; }
  static constexpr std::array<const char*, n_params> param_names{"g", "m"};
  static constexpr std::array<double Params::*, n_params> param_members{&Params::g, &Params::m};

  struct Trig {
    std::array<double, n_trig> s, c;
  };
  static void trig(const double* q, Trig& t) {
    t.s[0] = std::sin(q[1]);
    t.c[0] = std::cos(q[1]);
  }

  static void mass_matrix(const Trig&, const double* q, const Params& p, double* D) {
    D[0] = p.m;
    D[1] = 0.0;
    D[2] = 0.0;
    D[3] = p.m * q[0] * q[0];
  }
  static void coriolis_matrix(const Trig&, const double* q, const double* qd, const Params& p, double* C) {
    const double d = q[0], dd = qd[0], w = qd[1];
    C[0] = 0.0;            // (0,0)
    C[1] = p.m * d * w;    // (1,0)
    C[2] = -p.m * d * w;   // (0,1)
    C[3] = p.m * d * dd;   // (1,1)
  }
  static void coriolis_vector(const Trig&, const double* q, const double* qd, const Params& p, double* Cqd) {
    const double d = q[0], dd = qd[0], w = qd[1];
    Cqd[0] = -p.m * d * w * w;
    Cqd[1] = 2.0 * p.m * d * dd * w;
  }
  static void gravity(const Trig& t, const double* q, const Params& p, double* g) {
    g[0] = p.m * p.g * t.c[0];
    g[1] = -p.m * p.g * q[0] * t.s[0];
  }
  static void nonlinear_effects(const Trig& t, const double* q, const double* qd, const Params& p, double* h) {
    double g[2];
    coriolis_vector(t, q, qd, p, h);
    gravity(t, q, p, g);
    h[0] += g[0];
    h[1] += g[1];
  }
  static void inverse_dynamics(const Trig& t, const double* q, const double* qd, const double* qdd, const Params& p,
                               double* tau) {
    nonlinear_effects(t, q, qd, p, tau);
    tau[0] += p.m * qdd[0];
    tau[1] += p.m * q[0] * q[0] * qdd[1];
  }
  static double kinetic_energy(const Trig&, const double* q, const double* qd, const Params& p) {
    return 0.5 * p.m * (qd[0] * qd[0] + q[0] * q[0] * qd[1] * qd[1]);
  }
  static double potential_energy(const Trig& t, const double* q, const Params& p) {
    return p.m * p.g * q[0] * t.c[0];
  }

  static void contact_position(int, const Trig& t, const double* q, const Params&, double* pos) {
    pos[0] = 0.0;
    pos[1] = -q[0] * t.s[0];
    pos[2] = q[0] * t.c[0];
  }
  static void contact_jacobian(int, const Trig& t, const double* q, const Params&, double* J) {
    const double d = q[0], s = t.s[0], c = t.c[0];
    J[0] = 0.0;  // column d
    J[1] = -s;
    J[2] = c;
    J[3] = 0.0;  // column phi1
    J[4] = -d * c;
    J[5] = -d * s;
  }
  static void contact_jdot_qd(int, const Trig& t, const double* q, const double* qd, const Params&, double* out) {
    const double d = q[0], dd = qd[0], w = qd[1], s = t.s[0], c = t.c[0];
    out[0] = 0.0;
    out[1] = -2.0 * dd * w * c + d * s * w * w;
    out[2] = -2.0 * dd * w * s - d * c * w * w;
  }
};

}  // namespace tripodyn::testing
