#pragma once
// A hand-written spatial model with the API of the generated code
// (GeneratedModel) and three feet, to exercise the tree LTDL, constrained
// dynamics and the impact map with several contacts before the generator
// exists. Not a model of the thesis: a point-mass tripod with telescopic
// legs whose dynamics follow exactly from point-mass kinematics.
//
// Coordinates (nq = 12), z up, gravity (0, 0, -g):
//   q0..q2 = base position b = (x, y, z) (prismatic chain x -> y -> z);
//   leg k in {A, B, C}, coordinates q[3+3k], q[4+3k], q[5+3k] =
//   (psi_k hip yaw, a_k swing, l_k length), chain psi -> a -> l, z the
//   parent of every psi:
//   parent = {-1, 0, 1, 2, 3, 4, 2, 6, 7, 2, 9, 10}: a branched, topologically
//   numbered tree (the legs couple only through the base).
// Leg k hangs from the hip o_k = r t0_k, t0_k = (cos th_k, sin th_k, 0),
// th = (2pi/3, -2pi/3, 0) for (A, B, C), and points along
//   u = sin a t(psi) - cos a e_z,   t(psi) = (cos(th+psi), sin(th+psi), 0),
//   t_perp(psi) = dt/dpsi = (-sin(th+psi), cos(th+psi), 0);
//   u_psi = sin a t_perp, u_a = cos a t + sin a e_z, u_psipsi = -sin a t,
//   u_psia = cos a t_perp, u_aa = -u.
// Point masses: the base M at b; on each leg mm at b + o_k + l_k u_k / 2 and
// mf at the foot b + o_k + l_k u_k (contact foot_k).
// For a point mass at p = b + o + f l u (f = 1/2 or 1) with Jacobian J and
// Hessian H (d2p/dq_i dq_j):
//   D = sum m J^T J,  C q̇ = sum m J^T (J̇ q̇),  J̇ q̇ = q̇^T H q̇,
//   C_kj = sum_i 1/2 (dD_kj/dq_i + dD_ki/dq_j - dD_ij/dq_k) q̇_i  (Christoffel,
//   from dD_ij/dq_l = sum m (H_il . J_j + J_i . H_jl)),
//   g_j = sum m g J_zj,  P = sum m g p_z.
// coriolis_vector uses the first formula and coriolis_matrix the second, so
// tests check one against the other. D is singular where a leg is vertical
// (sin a_k = 0: its yaw moves no mass); tests keep a_k away from 0.

#include <array>
#include <cmath>
#include <utility>

#include <Eigen/Core>

namespace tripodyn::testing {

struct telescopic_tripod12 {
  static constexpr const char* name = "telescopic_tripod12";
  static constexpr int nq = 12;
  static constexpr int n_trig = 6;
  static constexpr int n_contacts = 3;
  static constexpr int n_params = 5;

  static constexpr std::array<const char*, nq> coordinate_names{
      "x", "y", "z", "psi_A", "a_A", "l_A", "psi_B", "a_B", "l_B", "psi_C", "a_C", "l_C"};
  static constexpr std::array<int, nq> parent{-1, 0, 1, 2, 3, 4, 2, 6, 7, 2, 9, 10};
  static constexpr bool has_tree_parents = true;
  static constexpr std::array<const char*, n_contacts> contact_names{"foot_A", "foot_B", "foot_C"};
  static constexpr std::array<const char*, 0> pinned_contacts{};  // no foot outside the contacts

  struct Params {
    double g = 9.81;
    double M = 1.0;   // base
    double mm = 0.3;  // mid-leg mass
    double mf = 0.2;  // foot mass
    double r = 0.15;  // hip radius
  };
  /// Hand-written model: its parameter-only terms are the parameters themselves.
  using Constants = Params;
  static Constants constants(const Params& p) { return p; }
  static constexpr std::array<const char*, n_params> param_names{"g", "M", "mm", "mf", "r"};
  static constexpr std::array<double Params::*, n_params> param_members{&Params::g, &Params::M, &Params::mm,
                                                                        &Params::mf, &Params::r};

  struct Trig {
    std::array<double, n_trig> s, c;  // 2k: psi_k, 2k+1: a_k
  };
  static void trig(const double* q, Trig& t) {
    for (int k = 0; k < 3; ++k) {
      t.s[2 * k] = std::sin(q[3 + 3 * k]);
      t.c[2 * k] = std::cos(q[3 + 3 * k]);
      t.s[2 * k + 1] = std::sin(q[4 + 3 * k]);
      t.c[2 * k + 1] = std::cos(q[4 + 3 * k]);
    }
  }

  using V3 = Eigen::Vector3d;
  using J3 = Eigen::Matrix<double, 3, nq>;
  using Mat = Eigen::Matrix<double, nq, nq>;
  using Vec = Eigen::Matrix<double, nq, 1>;

  static constexpr double kPi = 3.14159265358979323846;
  static double placement(int k) { return k == 0 ? 2.0 * kPi / 3.0 : (k == 1 ? -2.0 * kPi / 3.0 : 0.0); }
  static V3 t0(int k) { return V3(std::cos(placement(k)), std::sin(placement(k)), 0.0); }
  static V3 t0p(int k) { return V3(-std::sin(placement(k)), std::cos(placement(k)), 0.0); }
  static V3 t(const Trig& tr, int k) { return tr.c[2 * k] * t0(k) + tr.s[2 * k] * t0p(k); }
  static V3 tp(const Trig& tr, int k) { return -tr.s[2 * k] * t0(k) + tr.c[2 * k] * t0p(k); }
  static double sa(const Trig& tr, int k) { return tr.s[2 * k + 1]; }
  static double ca(const Trig& tr, int k) { return tr.c[2 * k + 1]; }
  static V3 u(const Trig& tr, int k) { return sa(tr, k) * t(tr, k) - ca(tr, k) * V3::UnitZ(); }
  static V3 u_psi(const Trig& tr, int k) { return sa(tr, k) * tp(tr, k); }
  static V3 u_a(const Trig& tr, int k) { return ca(tr, k) * t(tr, k) + sa(tr, k) * V3::UnitZ(); }
  static V3 u_psipsi(const Trig& tr, int k) { return -sa(tr, k) * t(tr, k); }
  static V3 u_psia(const Trig& tr, int k) { return ca(tr, k) * tp(tr, k); }

  // Point masses: 0 = base, 1 + 2k = mid of leg k, 2 + 2k = foot of leg k.
  static constexpr int n_masses = 7;
  static int leg_of(int i) { return i == 0 ? -1 : (i - 1) / 2; }
  static double frac_of(int i) { return i == 0 ? 0.0 : ((i - 1) % 2 == 0 ? 0.5 : 1.0); }
  static double mass_of(int i, const Params& p) { return i == 0 ? p.M : ((i - 1) % 2 == 0 ? p.mm : p.mf); }

  static V3 position_of(int i, const Trig& tr, const double* q, const Params& p) {
    V3 x(q[0], q[1], q[2]);
    const int k = leg_of(i);
    if (k >= 0) x += p.r * t0(k) + frac_of(i) * q[5 + 3 * k] * u(tr, k);
    return x;
  }
  static J3 jacobian_of(int i, const Trig& tr, const double* q) {
    J3 J = J3::Zero();
    J.leftCols<3>().setIdentity();
    const int k = leg_of(i);
    if (k >= 0) {
      const double f = frac_of(i), l = q[5 + 3 * k];
      J.col(3 + 3 * k) = f * l * u_psi(tr, k);
      J.col(4 + 3 * k) = f * l * u_a(tr, k);
      J.col(5 + 3 * k) = f * u(tr, k);
    }
    return J;
  }
  // d2p / dq_a dq_b (3-vector).
  static V3 hessian_of(int i, const Trig& tr, const double* q, int a, int b) {
    const int k = leg_of(i);
    if (k < 0) return V3::Zero();
    const int ip = 3 + 3 * k, ia = 4 + 3 * k, il = 5 + 3 * k;
    if (a > b) std::swap(a, b);
    const double f = frac_of(i), l = q[il];
    if (a == ip && b == ip) return f * l * u_psipsi(tr, k);
    if (a == ip && b == ia) return f * l * u_psia(tr, k);
    if (a == ip && b == il) return f * u_psi(tr, k);
    if (a == ia && b == ia) return -f * l * u(tr, k);
    if (a == ia && b == il) return f * u_a(tr, k);
    return V3::Zero();
  }
  static V3 jdot_qd_of(int i, const Trig& tr, const double* q, const double* qd) {
    const int k = leg_of(i);
    if (k < 0) return V3::Zero();
    const double f = frac_of(i), l = q[5 + 3 * k];
    const double pd = qd[3 + 3 * k], ad = qd[4 + 3 * k], ld = qd[5 + 3 * k];
    return f * (l * (u_psipsi(tr, k) * pd * pd + 2.0 * u_psia(tr, k) * pd * ad - u(tr, k) * ad * ad) +
                2.0 * ld * (u_psi(tr, k) * pd + u_a(tr, k) * ad));
  }

  static Mat D_of(const Trig& tr, const double* q, const Params& p) {
    Mat D = Mat::Zero();
    for (int i = 0; i < n_masses; ++i) {
      const J3 J = jacobian_of(i, tr, q);
      D.noalias() += mass_of(i, p) * J.transpose() * J;
    }
    return D;
  }

  static void mass_matrix(const Trig& tr, const double* q, const Params& p, double* D) {
    Eigen::Map<Mat>{D} = D_of(tr, q, p);
  }
  static void coriolis_matrix(const Trig& tr, const double* q, const double* qd, const Params& p, double* C) {
    // dD[l](i, j) = dD_ij / dq_l
    std::array<Mat, nq> dD;
    for (auto& m : dD) m.setZero();
    for (int n = 0; n < n_masses; ++n) {
      const J3 J = jacobian_of(n, tr, q);
      const double m = mass_of(n, p);
      for (int l = 0; l < nq; ++l)
        for (int i = 0; i < nq; ++i) {
          const V3 Hil = hessian_of(n, tr, q, i, l);
          if (Hil.isZero(0.0)) continue;
          for (int j = 0; j < nq; ++j) {
            const double v = m * Hil.dot(J.col(j));
            dD[static_cast<std::size_t>(l)](i, j) += v;
            dD[static_cast<std::size_t>(l)](j, i) += v;
          }
        }
    }
    Eigen::Map<Mat> Cm(C);
    Cm.setZero();
    for (int k = 0; k < nq; ++k)
      for (int j = 0; j < nq; ++j)
        for (int i = 0; i < nq; ++i)
          Cm(k, j) += 0.5 *
                      (dD[static_cast<std::size_t>(i)](k, j) + dD[static_cast<std::size_t>(j)](k, i) -
                       dD[static_cast<std::size_t>(k)](i, j)) *
                      qd[i];
  }
  static void coriolis_vector(const Trig& tr, const double* q, const double* qd, const Params& p, double* Cqd) {
    Eigen::Map<Vec> c(Cqd);
    c.setZero();
    for (int i = 0; i < n_masses; ++i)
      c.noalias() += mass_of(i, p) * jacobian_of(i, tr, q).transpose() * jdot_qd_of(i, tr, q, qd);
  }
  static void gravity(const Trig& tr, const double* q, const Params& p, double* g) {
    Eigen::Map<Vec> gv(g);
    gv.setZero();
    for (int i = 0; i < n_masses; ++i) gv += mass_of(i, p) * p.g * jacobian_of(i, tr, q).row(2).transpose();
  }
  static void nonlinear_effects(const Trig& tr, const double* q, const double* qd, const Params& p, double* h) {
    double g[nq];
    coriolis_vector(tr, q, qd, p, h);
    gravity(tr, q, p, g);
    for (int i = 0; i < nq; ++i) h[i] += g[i];
  }
  static void inverse_dynamics(const Trig& tr, const double* q, const double* qd, const double* qdd,
                               const Params& p, double* tau) {
    nonlinear_effects(tr, q, qd, p, tau);
    Eigen::Map<Vec>(tau) += D_of(tr, q, p) * Eigen::Map<const Vec>(qdd);
  }
  static double kinetic_energy(const Trig& tr, const double* q, const double* qd, const Params& p) {
    const Eigen::Map<const Vec> v(qd);
    return 0.5 * v.dot(D_of(tr, q, p) * v);
  }
  static double potential_energy(const Trig& tr, const double* q, const Params& p) {
    double P = 0.0;
    for (int i = 0; i < n_masses; ++i) P += mass_of(i, p) * p.g * position_of(i, tr, q, p).z();
    return P;
  }

  static void contact_position(int k, const Trig& tr, const double* q, const Params& p, double* pos) {
    Eigen::Map<V3>{pos} = position_of(2 + 2 * k, tr, q, p);
  }
  static void contact_jacobian(int k, const Trig& tr, const double* q, const Params&, double* J) {
    Eigen::Map<J3>{J} = jacobian_of(2 + 2 * k, tr, q);
  }
  static void contact_jdot_qd(int k, const Trig& tr, const double* q, const double* qd, const Params&, double* out) {
    Eigen::Map<V3>{out} = jdot_qd_of(2 + 2 * k, tr, q, qd);
  }
};

}  // namespace tripodyn::testing
