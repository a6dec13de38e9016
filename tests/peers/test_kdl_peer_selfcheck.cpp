// Self-check of the KDL peer (kdl_peer.hpp) against facts derived
// independently of it:
//  * closed-form foot positions of the model contract (leg3, tripod15),
//  * a second, deliberately naive implementation of the D-H tables written
//    below with Eigen (every row evaluated literally from its parent, bodies
//    and contacts where the table puts them; nothing shared with the peer's
//    segment folding): feet, D = sum m Jv^T Jv + Jw^T R I R^T Jw (finite-
//    difference Jacobians), g = dP/dq (finite differences of P = sum m g z),
//  * the Christoffel form of C qd from the peer's own D (finite differences),
//  * physical identities (total weight, yaw invariance, D SPD, ChainDynParam
//    vs RNE), and the tripod12 <-> tripod15 map of the contract (tripod15's
//    leg-A angles are (-q6, q5, q4) of tripod12, legs B and C take q7..q12;
//    the platform normal is R4's x axis).
// No number here comes from running the peer.
#include "dense_linear_algebra.hpp"
#include "kdl_peer.hpp"

#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace kp = tripodyn::kdl_peer;
using Eigen::Matrix3d;
using Eigen::Matrix4d;
using Eigen::MatrixXd;
using Eigen::Vector3d;
using Eigen::VectorXd;
constexpr double pi = std::numbers::pi;

namespace {

// ---- the naive table evaluator ---------------------------------------------
// An op is one elementary transform; value = q_k + c (k >= 1) or c (k == 0).
// 'x','y','z' rotate about that axis, 'X','Y','Z' translate along it.
struct Op {
  char t;
  int k;
  double c;
};
struct Link {
  int parent;  // -1: world
  std::vector<Op> ops;
  double m = 0.0;
  Vector3d c = Vector3d::Zero();
  Matrix3d I = Matrix3d::Zero();
};
struct Pt {
  std::string name;
  int link;
  Vector3d p;
};
struct Table {
  int n = 0;
  std::vector<Link> links;
  std::vector<Pt> points;
  int add(int parent, std::vector<Op> ops) {
    links.push_back({parent, std::move(ops)});
    return static_cast<int>(links.size()) - 1;
  }
  void body(int link, double m, Vector3d c, Matrix3d I) {
    links[link].m = m;
    links[link].c = c;
    links[link].I = I;
  }
};
struct V {
  int k;
  double c;
};
V C(double c) { return {0, c}; }
V Q(int k, double c = 0.0) { return {k, c}; }
// Standard D-H row A = Rz(theta) Tz(d) Tx(a) Rx(alpha).
std::vector<Op> dh(V th, V d, V a, V al) {
  return {{'z', th.k, th.c}, {'Z', d.k, d.c}, {'X', a.k, a.c}, {'x', al.k, al.c}};
}

Matrix4d elem(char t, double v) {
  Matrix4d T = Matrix4d::Identity();
  const double c = std::cos(v), s = std::sin(v);
  switch (t) {
    case 'x': T(1, 1) = c; T(1, 2) = -s; T(2, 1) = s; T(2, 2) = c; break;
    case 'y': T(0, 0) = c; T(0, 2) = s; T(2, 0) = -s; T(2, 2) = c; break;
    case 'z': T(0, 0) = c; T(0, 1) = -s; T(1, 0) = s; T(1, 1) = c; break;
    case 'X': T(0, 3) = v; break;
    case 'Y': T(1, 3) = v; break;
    case 'Z': T(2, 3) = v; break;
    default: FAIL("bad op");
  }
  return T;
}

std::vector<Matrix4d> frames(const Table& tb, const VectorXd& q) {
  std::vector<Matrix4d> T(tb.links.size());
  for (std::size_t i = 0; i < tb.links.size(); ++i) {
    const Link& L = tb.links[i];
    Matrix4d A = L.parent < 0 ? Matrix4d::Identity() : T[static_cast<std::size_t>(L.parent)];
    for (const Op& op : L.ops) A = A * elem(op.t, (op.k > 0 ? q[op.k - 1] : 0.0) + op.c);
    T[i] = A;
  }
  return T;
}

Vector3d apply(const Matrix4d& T, const Vector3d& p) { return T.topLeftCorner<3, 3>() * p + T.topRightCorner<3, 1>(); }

Vector3d point(const Table& tb, const VectorXd& q, const std::string& name) {
  const auto T = frames(tb, q);
  for (const Pt& p : tb.points)
    if (p.name == name) return apply(T[static_cast<std::size_t>(p.link)], p.p);
  FAIL("no point " << name);
  return {};
}

double potential(const Table& tb, const VectorXd& q, double g) {
  const auto T = frames(tb, q);
  double P = 0.0;
  for (std::size_t i = 0; i < tb.links.size(); ++i)
    if (tb.links[i].m > 0) P += tb.links[i].m * g * apply(T[i], tb.links[i].c).z();
  return P;
}

VectorXd gravity_fd(const Table& tb, const VectorXd& q, double g) {
  const double h = 1e-6;
  VectorXd out(tb.n);
  for (int k = 0; k < tb.n; ++k) {
    VectorXd qp = q, qm = q;
    qp[k] += h;
    qm[k] -= h;
    out[k] = (potential(tb, qp, g) - potential(tb, qm, g)) / (2 * h);
  }
  return out;
}

Vector3d vee(const Matrix3d& W) { return {W(2, 1), W(0, 2), W(1, 0)}; }

// D = sum m Jv^T Jv + Jw^T R I R^T Jw, Jacobians by central differences.
MatrixXd mass_fd(const Table& tb, const VectorXd& q) {
  const double h = 1e-6;
  const auto T0 = frames(tb, q);
  const std::size_t nl = tb.links.size();
  std::vector<MatrixXd> Jv(nl, MatrixXd::Zero(3, tb.n)), Jw(nl, MatrixXd::Zero(3, tb.n));
  for (int k = 0; k < tb.n; ++k) {
    VectorXd qp = q, qm = q;
    qp[k] += h;
    qm[k] -= h;
    const auto Tp = frames(tb, qp), Tm = frames(tb, qm);
    for (std::size_t i = 0; i < nl; ++i) {
      Jv[i].col(k) = (apply(Tp[i], tb.links[i].c) - apply(Tm[i], tb.links[i].c)) / (2 * h);
      const Matrix3d dR = (Tp[i].topLeftCorner<3, 3>() - Tm[i].topLeftCorner<3, 3>()) / (2 * h);
      Jw[i].col(k) = vee(dR * T0[i].topLeftCorner<3, 3>().transpose());
    }
  }
  MatrixXd D = MatrixXd::Zero(tb.n, tb.n);
  for (std::size_t i = 0; i < nl; ++i) {
    const Link& L = tb.links[i];
    if (L.m == 0) continue;
    const Matrix3d R = T0[i].topLeftCorner<3, 3>();
    D += L.m * Jv[i].transpose() * Jv[i] + Jw[i].transpose() * (R * L.I * R.transpose()) * Jw[i];
  }
  return D;
}

// ---- the three tables, entered from the model contract ---------------------
Matrix3d diag(double a, double b, double c) { return Vector3d(a, b, c).asDiagonal(); }
double tr(double m, double L, double t) { return m * (L * L + t * t) / 12; }  // transverse
double ax(double m, double t) { return m * t * t / 6; }                        // long axis

// leg3 rows 0..3 hanging from `parent`, row 0 theta = theta0, coordinates k..k+2.
void leg_rows(Table& tb, int parent, double theta0, int k, const kp::Params& p, const std::string& foot) {
  const int l0 = tb.add(parent, dh(C(theta0), C(0), C(p.r), C(0)));
  const int l1 = tb.add(l0, dh(Q(k), C(0), C(p.d1), C(-pi / 2)));
  tb.body(l1, p.m1, {-p.d1 / 2, 0, 0}, diag(ax(p.m1, p.t), tr(p.m1, p.d1, p.t), tr(p.m1, p.d1, p.t)));
  const int l2 = tb.add(l1, dh(Q(k + 1), C(0), C(p.d2), C(0)));
  tb.body(l2, p.m2, {-p.d2 / 2, 0, 0}, diag(ax(p.m2, p.t), tr(p.m2, p.d2, p.t), tr(p.m2, p.d2, p.t)));
  const int l3 = tb.add(l2, dh(Q(k + 2), C(0), C(p.d3), C(0)));
  tb.body(l3, p.m3, {-p.d3 / 2, 0, 0}, diag(ax(p.m3, p.t), tr(p.m3, p.d3, p.t), tr(p.m3, p.d3, p.t)));
  tb.points.push_back({foot, l3, Vector3d::Zero()});
}

Table leg3_table(const kp::Params& p) {
  Table tb;
  tb.n = 3;
  leg_rows(tb, -1, 0.0, 1, p, "foot");
  return tb;
}

Table tripod15_table(const kp::Params& p) {
  Table tb;
  tb.n = 15;
  const int base = tb.add(-1, {{'X', 1, 0}, {'Y', 2, 0}, {'Z', 3, 0}, {'z', 4, 0}, {'y', 5, 0}, {'x', 6, 0}});
  const double ip = p.M * (3 * p.r * p.r + p.t * p.t) / 12;
  tb.body(base, p.M, Vector3d::Zero(), diag(ip, ip, p.M * p.r * p.r / 2));
  leg_rows(tb, base, 2 * pi / 3, 7, p, "foot_A");
  leg_rows(tb, base, -2 * pi / 3, 10, p, "foot_B");
  leg_rows(tb, base, 0.0, 13, p, "foot_C");
  return tb;
}

struct T12 {
  Table tb;
  int R4;
};
T12 tripod12_table(const kp::Params& p) {
  Table tb;
  tb.n = 12;
  const double s = std::sqrt(3.0) * p.r;
  auto zlink = [&](double m, double L) { return diag(tr(m, L, p.t), tr(m, L, p.t), ax(m, p.t)); };
  const int R1 = tb.add(-1, dh(Q(1), C(0), C(0), Q(2)));
  const int R1t = tb.add(R1, dh(Q(3), C(0), C(0), C(0)));
  tb.body(R1t, p.m3, {0, 0, p.d3 / 2}, zlink(p.m3, p.d3));
  const int R2 = tb.add(R1t, dh(C(0), C(p.d3), C(0), Q(4)));
  tb.body(R2, p.m2, {0, 0, p.d2 / 2}, zlink(p.m2, p.d2));
  const int R3 = tb.add(R2, dh(C(0), C(p.d2), C(0), Q(5)));
  tb.body(R3, p.m1, {0, 0, p.d1 / 2}, zlink(p.m1, p.d1));
  const int R4 = tb.add(R3, dh(C(pi / 2), C(p.d1), C(0), Q(6)));
  const double ip = p.M * (3 * p.r * p.r + p.t * p.t) / 12;
  tb.body(R4, p.M, {0, 0, p.r}, diag(p.M * p.r * p.r / 2, ip, ip));
  for (const double sg : {-1.0, +1.0}) {  // B: -pi/6, q7..q9; C: +pi/6, q10..q12
    const int k = sg < 0 ? 7 : 10;
    const int L1 = tb.add(R3, dh(C(pi / 2), C(p.d1), C(0), Q(6, sg * pi / 6)));
    const int L2 = tb.add(L1, dh(C(0), C(s), C(0), Q(k, sg * pi / 6)));
    tb.body(L2, p.m1, {0, 0, p.d1 / 2}, zlink(p.m1, p.d1));
    const int L3 = tb.add(L2, dh(C(-pi / 2), C(p.d1), C(0), Q(k + 1)));
    tb.body(L3, p.m2, {0, 0, p.d2 / 2}, zlink(p.m2, p.d2));
    const int L4 = tb.add(L3, dh(C(0), C(p.d2), C(0), Q(k + 2)));
    tb.body(L4, p.m3, {0, 0, p.d3 / 2}, zlink(p.m3, p.d3));
    tb.points.push_back({sg < 0 ? "foot_B" : "foot_C", L4, {0, 0, p.d3}});
  }
  return {tb, R4};
}

// ---- helpers -----------------------------------------------------------------
double max_abs(const MatrixXd& A) { return A.cwiseAbs().maxCoeff(); }
// |A - B| <= tol * max(1, |B|)
bool close(const MatrixXd& A, const MatrixXd& B, double tol) { return max_abs(A - B) <= tol * std::max(1.0, max_abs(B)); }

struct Rng {
  std::mt19937 gen{20240611u};
  double uni(double a, double b) { return std::uniform_real_distribution<double>(a, b)(gen); }
  VectorXd vec(int n, double a, double b) {
    VectorXd v(n);
    for (int i = 0; i < n; ++i) v[i] = uni(a, b);
    return v;
  }
};

// Leg3 foot in the leg's own frame (closed form of the contract).
Vector3d leg_closed_form(double r, double d1, double d2, double d3, double q1, double q2, double q3) {
  const double rho = d1 + d2 * std::cos(q2) + d3 * std::cos(q2 + q3);
  return {r + rho * std::cos(q1), rho * std::sin(q1), -(d2 * std::sin(q2) + d3 * std::sin(q2 + q3))};
}

// A tripod12 state: q2 (foot tilt) away from the Euler singularity q2 = 0.
VectorXd tripod12_state(Rng& rng) {
  VectorXd q = rng.vec(12, -1.0, 1.0);
  q[0] = rng.uni(-pi, pi);
  q[1] = (rng.uni(0, 1) < 0.5 ? -1 : 1) * rng.uni(0.3, 1.3);
  return q;
}

// The tripod12 -> tripod15 map: the platform pose of the tripod12 state
// (world = tripod12's world, origin at foot A) as tripod15's q1..q6, legs
// mapped as the contract says. The platform frame of tripod15 (origin at the
// centre, z = normal, hip A at angle 2pi/3 about z, hip C at 0) in tripod12:
// origin (0,0,r) in R4, z = x_R4. At hip A, the frame "A0" of tripod15 (x
// radially out, z = normal) is R4 * K with K's columns x = -z_R4 (the centre
// is at +r along z_R4), y = y_R4, z = x_R4; the platform frame is then
// A0 * Tx(-r) * Rz(-2pi/3).
VectorXd map12to15(const T12& t12, const kp::Params& p, const VectorXd& q12) {
  const auto T = frames(t12.tb, q12);
  Matrix4d K = Matrix4d::Identity();
  K.topLeftCorner<3, 3>() << 0, 0, 1, 0, 1, 0, -1, 0, 0;
  const Matrix4d P = T[static_cast<std::size_t>(t12.R4)] * K * elem('X', -p.r) * elem('z', -2 * pi / 3);
  const Matrix3d R = P.topLeftCorner<3, 3>();
  VectorXd q(15);
  q.head<3>() = P.topRightCorner<3, 1>();
  q[4] = std::asin(-R(2, 0));             // R = Rz(q4) Ry(q5) Rx(q6)
  q[3] = std::atan2(R(1, 0), R(0, 0));
  q[5] = std::atan2(R(2, 1), R(2, 2));
  q[6] = -q12[5];
  q[7] = q12[4];
  q[8] = q12[3];
  q.tail<6>() = q12.tail<6>();
  return q;
}

// C qd from D alone (Christoffel symbols of the first kind):
// (C qd)_k = (Ddot qd)_k - 1/2 qd^T (dD/dq_k) qd, derivatives by differences.
template <class DFun>
VectorXd coriolis_from_D(DFun&& Dof, const VectorXd& q, const VectorXd& qd) {
  const double h = 1e-5;
  const int n = static_cast<int>(q.size());
  const MatrixXd Ddot = (Dof(VectorXd(q + h * qd)) - Dof(VectorXd(q - h * qd))) / (2 * h);
  VectorXd c = Ddot * qd;
  for (int k = 0; k < n; ++k) {
    VectorXd qp = q, qm = q;
    qp[k] += h;
    qm[k] -= h;
    c[k] -= 0.5 * qd.dot(((Dof(qp) - Dof(qm)) / (2 * h)) * qd);
  }
  return c;
}

bool spd(const MatrixXd& D) {
  if (!close(D, D.transpose(), 1e-12)) return false;
  return tripodyn::testing::min_symmetric_eigenvalue(D) > 0;
}

}  // namespace

// ---- leg3 ------------------------------------------------------------------------

TEST_CASE("leg3: foot position equals the closed form", "[kdl_peer][leg3]") {
  const kp::Params p;
  kp::Leg3Peer peer(p);
  Rng rng;
  for (int it = 0; it < 50; ++it) {
    const VectorXd q = rng.vec(3, -pi, pi);
    const Vector3d want = leg_closed_form(p.r, p.d1, p.d2, p.d3, q[0], q[1], q[2]);
    CHECK(close(peer.contact_position(0, q), want, 1e-12));
  }
}

TEST_CASE("leg3: ChainDynParam D equals RNE columns, SPD, matches the table", "[kdl_peer][leg3]") {
  kp::Params p;
  p.m1 = 0.13;  // non-default, distinct masses so that no two terms can be confused
  p.m3 = 0.37;
  kp::Leg3Peer peer(p);
  const Table tb = leg3_table(p);
  Rng rng;
  for (int it = 0; it < 20; ++it) {
    const VectorXd q = rng.vec(3, -pi, pi);
    MatrixXd D(3, 3), Dr(3, 3);
    peer.mass_matrix(q.data(), D.data());
    peer.mass_matrix_rne(q.data(), Dr.data());
    CHECK(close(D, Dr, 1e-12));
    CHECK(spd(D));
    CHECK(close(D, mass_fd(tb, q), 1e-7));
    CHECK(close(D, kp::mass_matrix(peer.chain(), q), 0));
    CHECK(close(D, kp::mass_matrix_rne(peer.chain(), q), 1e-12));
  }
}

TEST_CASE("leg3: g = dP/dq, C qd = Christoffel form, ID/FD consistent", "[kdl_peer][leg3]") {
  const kp::Params p;
  kp::Leg3Peer peer(p);
  const Table tb = leg3_table(p);
  Rng rng;
  auto Dof = [&](const VectorXd& q) { return peer.mass_matrix(q); };
  for (int it = 0; it < 20; ++it) {
    const VectorXd q = rng.vec(3, -pi, pi), qd = rng.vec(3, -2, 2), qdd = rng.vec(3, -3, 3);
    const VectorXd g = peer.gravity(q);
    CHECK(close(g, gravity_fd(tb, q, p.g), 1e-7));
    CHECK(peer.potential_energy(q.data()) == Approx(potential(tb, q, p.g)).margin(1e-12));
    const VectorXd c = peer.coriolis_vector(q, qd);
    CHECK(close(c, coriolis_from_D(Dof, q, qd), 1e-7));
    CHECK(close(c, kp::coriolis_vector(peer.chain(), q, qd), 1e-14));
    CHECK(close(g, kp::gravity(peer.chain(), q, p.g), 1e-14));
    VectorXd tau(3), h(3), back(3);
    peer.inverse_dynamics(q.data(), qd.data(), qdd.data(), tau.data());
    CHECK(close(tau, peer.mass_matrix(q) * qdd + c + g, 1e-12));
    CHECK(close(tau, kp::inverse_dynamics(peer.chain(), q, qd, qdd, p.g), 1e-14));
    peer.nonlinear_effects(q.data(), qd.data(), h.data());
    CHECK(close(h, c + g, 1e-12));
    peer.forward_dynamics(q.data(), qd.data(), tau.data(), back.data());
    CHECK(close(back, qdd, 1e-9));
    CHECK(peer.kinetic_energy(q.data(), qd.data()) == Approx(0.5 * qd.dot(mass_fd(tb, q) * qd)).epsilon(1e-7));
  }
}

// ---- tripod15 ------------------------------------------------------------------

TEST_CASE("tripod15: feet at identity orientation = position + Rz(placement) leg3 closed form", "[kdl_peer][tripod15]") {
  const kp::Params p;
  auto peer = kp::TreePeer::tripod15(p);
  REQUIRE(peer.dof() == 15);
  REQUIRE(peer.n_contacts() == 3);
  Rng rng;
  const struct {
    const char* name;
    double theta0;
    int k;
  } legs[] = {{"foot_A", 2 * pi / 3, 6}, {"foot_B", -2 * pi / 3, 9}, {"foot_C", 0.0, 12}};
  for (int it = 0; it < 30; ++it) {
    VectorXd q = rng.vec(15, -pi, pi);
    q.head<3>() = rng.vec(3, -2, 2);
    q.segment<3>(3).setZero();
    for (const auto& leg : legs) {
      const Vector3d local = leg_closed_form(p.r, p.d1, p.d2, p.d3, q[leg.k], q[leg.k + 1], q[leg.k + 2]);
      const Vector3d want = q.head<3>() + Eigen::AngleAxisd(leg.theta0, Vector3d::UnitZ()) * local;
      const int c = peer.contact_index(leg.name);
      REQUIRE(c >= 0);
      CHECK(close(peer.contact_position(c, q), want, 1e-12));
    }
  }
}

TEST_CASE("tripod15: D, g, C qd against the table; base weight; feet at any orientation", "[kdl_peer][tripod15]") {
  kp::Params p;
  p.m2 = 0.43;  // non-default so that thigh and shank differ
  auto peer = kp::TreePeer::tripod15(p);
  const Table tb = tripod15_table(p);
  const double mtot = p.M + 3 * (p.m1 + p.m2 + p.m3);
  CHECK(kp::tripod_total_mass(p) == Approx(mtot));
  Rng rng;
  auto Dof = [&](const VectorXd& q) { return peer.mass_matrix(q); };
  for (int it = 0; it < 10; ++it) {
    VectorXd q = rng.vec(15, -pi, pi);
    q[4] = rng.uni(-1.2, 1.2);  // away from the Euler singularity q5 = +-pi/2
    const VectorXd qd = rng.vec(15, -1, 1), qdd = rng.vec(15, -2, 2);
    const MatrixXd D = peer.mass_matrix(q);
    CHECK(spd(D));
    CHECK(close(D, mass_fd(tb, q), 1e-7));
    CHECK(close(D, kp::mass_matrix(peer.tree(), q), 1e-14));
    const VectorXd g = peer.gravity(q);
    CHECK(g[0] == Approx(0).margin(1e-12));
    CHECK(g[1] == Approx(0).margin(1e-12));
    CHECK(g[2] == Approx(mtot * p.g).epsilon(1e-12));
    CHECK(close(g, gravity_fd(tb, q, p.g), 1e-6));
    CHECK(peer.potential_energy(q.data()) == Approx(potential(tb, q, p.g)).margin(1e-12));
    CHECK(close(peer.coriolis_vector(q, qd), coriolis_from_D(Dof, q, qd), 1e-7));
    VectorXd tau(15), back(15);
    peer.inverse_dynamics(q.data(), qd.data(), qdd.data(), tau.data());
    CHECK(close(tau, D * qdd + peer.coriolis_vector(q, qd) + g, 1e-12));
    CHECK(close(tau, kp::inverse_dynamics(peer.tree(), q, qd, qdd, p.g), 1e-14));
    peer.forward_dynamics(q.data(), qd.data(), tau.data(), back.data());
    CHECK(close(back, qdd, 1e-8));
    for (const char* f : {"foot_A", "foot_B", "foot_C"}) {
      const int c = peer.contact_index(f);
      CHECK(close(peer.contact_position(c, q), point(tb, q, f), 1e-12));
      const auto& sp = peer.model().contacts[static_cast<std::size_t>(c)];
      CHECK(close(kp::point_position(peer.tree(), q, sp.segment, Vector3d(sp.point.x(), sp.point.y(), sp.point.z())),
                  point(tb, q, f), 1e-12));
    }
  }
}

TEST_CASE("tripod15: KDL joint numbering is mapped to tripodyn order", "[kdl_peer][tripod15]") {
  auto peer = kp::TreePeer::tripod15();
  const auto& idx = peer.kdl_index();
  REQUIRE(idx.size() == 15);
  std::vector<bool> seen(15, false);
  for (unsigned i : idx) {
    REQUIRE(i < 15);
    CHECK_FALSE(seen[i]);
    seen[i] = true;
  }
  // Each KDL joint named q<k> carries coordinate k: move only q_k and only
  // the joint named q<k> (found by name in the tree) may change pose.
  for (const auto& [name, el] : peer.tree().getSegments()) {
    const KDL::Segment& seg = GetTreeElementSegment(el);
    if (seg.getJoint().getType() == KDL::Joint::Fixed) continue;
    const int k = std::stoi(seg.getJoint().getName().substr(1));
    CHECK(GetTreeElementQNr(el) == idx[static_cast<std::size_t>(k - 1)]);
  }
  // Translating along world x by q1 moves every foot by exactly that amount.
  VectorXd q = VectorXd::Zero(15), q2 = q;
  q2[0] = 0.3;
  for (int c = 0; c < 3; ++c)
    CHECK(close(peer.contact_position(c, q2) - peer.contact_position(c, q), Vector3d(0.3, 0, 0), 1e-14));
}

// ---- tripod12 ------------------------------------------------------------------

TEST_CASE("tripod12: D, g, C qd against the table; yaw invariance", "[kdl_peer][tripod12]") {
  kp::Params p;
  p.m1 = 0.17;
  p.d2 = 0.37;  // non-default: thigh and shank of different lengths
  auto peer = kp::TreePeer::tripod12(p);
  REQUIRE(peer.dof() == 12);
  REQUIRE(peer.n_contacts() == 2);
  const T12 t12 = tripod12_table(p);
  Rng rng;
  auto Dof = [&](const VectorXd& q) { return peer.mass_matrix(q); };
  for (int it = 0; it < 10; ++it) {
    const VectorXd q = tripod12_state(rng), qd = rng.vec(12, -1, 1);
    const MatrixXd D = peer.mass_matrix(q);
    CHECK(spd(D));
    CHECK(close(D, mass_fd(t12.tb, q), 1e-7));
    const VectorXd g = peer.gravity(q);
    CHECK(g[0] == Approx(0).margin(1e-12));  // yaw about world z at foot A
    CHECK(close(g, gravity_fd(t12.tb, q, p.g), 1e-6));
    CHECK(peer.potential_energy(q.data()) == Approx(potential(t12.tb, q, p.g)).margin(1e-12));
    CHECK(close(peer.coriolis_vector(q, qd), coriolis_from_D(Dof, q, qd), 1e-7));
    for (const char* f : {"foot_B", "foot_C"})
      CHECK(close(peer.contact_position(peer.contact_index(f), q), point(t12.tb, q, f), 1e-12));
  }
}

TEST_CASE("tripod12 <-> tripod15: feet, distances, D and g through the contract's map", "[kdl_peer][tripod12]") {
  const kp::Params p;
  auto p12 = kp::TreePeer::tripod12(p);
  auto p15 = kp::TreePeer::tripod15(p);
  const T12 t12 = tripod12_table(p);
  Rng rng;
  int done = 0;
  while (done < 10) {
    const VectorXd q12 = tripod12_state(rng);
    const VectorXd q15 = map12to15(t12, p, q12);
    if (std::abs(std::cos(q15[4])) < 0.3) continue;  // tripod15's Euler singularity
    ++done;
    // Pairwise foot distances (frame independent), foot A = tripod12's origin.
    const Vector3d a12 = Vector3d::Zero();
    const Vector3d b12 = p12.contact_position(p12.contact_index("foot_B"), q12);
    const Vector3d c12 = p12.contact_position(p12.contact_index("foot_C"), q12);
    const Vector3d a15 = p15.contact_position(p15.contact_index("foot_A"), q15);
    const Vector3d b15 = p15.contact_position(p15.contact_index("foot_B"), q15);
    const Vector3d c15 = p15.contact_position(p15.contact_index("foot_C"), q15);
    CHECK((a12 - b12).norm() == Approx((a15 - b15).norm()).epsilon(1e-12));
    CHECK((a12 - c12).norm() == Approx((a15 - c15).norm()).epsilon(1e-12));
    CHECK((b12 - c12).norm() == Approx((b15 - c15).norm()).epsilon(1e-12));
    // Stronger: with the platform pose carried over, the feet coincide.
    CHECK(close(a15, a12, 1e-12));
    CHECK(close(b15, b12, 1e-12));
    CHECK(close(c15, c12, 1e-12));
    // The peer's "platform" frame of tripod12 is the tripod15 platform frame.
    Matrix4d T15 = Matrix4d::Identity();
    T15.topLeftCorner<3, 3>() = (Eigen::AngleAxisd(q15[3], Vector3d::UnitZ()) * Eigen::AngleAxisd(q15[4], Vector3d::UnitY()) *
                                 Eigen::AngleAxisd(q15[5], Vector3d::UnitX()))
                                    .toRotationMatrix();
    T15.topRightCorner<3, 1>() = q15.head<3>();
    CHECK(close(p12.frame_pose("platform", q12.data()), T15, 1e-12));
    CHECK(close(p15.frame_pose("platform", q15.data()), T15, 1e-12));
    // Same robot with foot A at rest: D12 = J^T D15 J, g12 = J^T g15 and the
    // kinetic energies agree, J = d q15 / d q12.
    MatrixXd J(15, 12);
    const double h = 1e-6;
    for (int k = 0; k < 12; ++k) {
      VectorXd qp = q12, qm = q12;
      qp[k] += h;
      qm[k] -= h;
      J.col(k) = (map12to15(t12, p, qp) - map12to15(t12, p, qm)) / (2 * h);
    }
    const MatrixXd D12 = p12.mass_matrix(q12), D15 = p15.mass_matrix(q15);
    CHECK(close(D12, J.transpose() * D15 * J, 1e-7));
    CHECK(close(p12.gravity(q12), J.transpose() * p15.gravity(q15), 1e-7));
    const VectorXd qd12 = rng.vec(12, -1, 1);
    const VectorXd qd15 = J * qd12;
    CHECK(close(p15.contact_position(p15.contact_index("foot_A"), VectorXd(q15 + 1e-4 * qd15)), a12, 1e-7));
    CHECK(p12.kinetic_energy(q12.data(), qd12.data()) ==
          Approx(p15.kinetic_energy(q15.data(), qd15.data())).epsilon(1e-7));
  }
}

TEST_CASE("peers are movable; solvers survive the move", "[kdl_peer]") {
  kp::Leg3Peer a;
  const VectorXd q = (VectorXd(3) << 0.1, 0.2, 0.3).finished();
  const MatrixXd D0 = a.mass_matrix(q);
  kp::Leg3Peer b(std::move(a));
  CHECK(close(b.mass_matrix(q), D0, 0));
  auto t = kp::TreePeer::tripod12();
  auto u = std::move(t);
  const VectorXd q12 = (VectorXd(12) << 0.1, 0.7, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1).finished();
  CHECK(spd(u.mass_matrix(q12)));
}
