// KDL peer: the models leg3, tripod15 and tripod12 written as KDL chains and
// trees, and preallocated solvers around them. See kdl_peer.hpp.
//
// ---------------------------------------------------------------------------
// The model facts (copied from docs/model-definitions.md, which is not read at
// build or test time):
//
// * Standard D-H rows: A = Rz(theta) Tz(d) Tx(a) Rx(alpha). Any entry may be a
//   constant or q_k + offset; a row with two variable entries is two joints
//   with no distance between them.
// * A body is attached to the frame after a row: mass m, centre of mass c in
//   that frame, inertia about the COM in that frame's axes.
// * World z up, gravity (0, 0, -g).
// * Slender link, length L, mass m, section t x t: m t^2/6 about its long axis,
//   m (L^2 + t^2)/12 about each transverse axis. Platform = disc, radius r,
//   thickness t, mass M: M r^2/2 about its normal, M (3 r^2 + t^2)/12 about
//   each in-plane axis. Each link's COM is at its middle.
// * Defaults: g 9.81, r 0.12, d1 0.1, d2 0.4, d3 0.4, M 1.0, m1 0.1, m2 0.5,
//   m3 0.5, t 0.02.
//
// leg3 (base = platform frame, fixed, z up; q = hip yaw, hip pitch, knee):
//   row | theta | d | a  | alpha | body on the frame after the row
//   0   | 0     | 0 | r  | 0     | -
//   1   | q1    | 0 | d1 | -pi/2 | hip link m1, c = (-d1/2, 0, 0)
//   2   | q2    | 0 | d2 | 0     | thigh m2, c = (-d2/2, 0, 0)
//   3   | q3    | 0 | d3 | 0     | shank m3, c = (-d3/2, 0, 0)
//   links along their frame's x axis: diag(m t^2/6, m(L^2+t^2)/12, m(L^2+t^2)/12).
//   Contact foot = origin of frame 3.
//
// tripod15: q1..q3 platform centre (x, y, z) in the world, q4..q6 Z-Y-X Euler
//   angles R = Rz(q4) Ry(q5) Rx(q6); platform M at the platform origin, disc
//   inertia with its normal along platform z; then three legs, each the leg3
//   rows with row 0's theta replaced by the placement angle:
//   A 2pi/3 (q7, q8, q9), B -2pi/3 (q10, q11, q12), C 0 (q13, q14, q15).
//   Contacts foot_A, foot_B, foot_C = origin of each leg's frame 3.
//
// tripod12 (foot A pinned at the world origin; a = 0 in every row, links along
//   z, s = sqrt(3) r):
//   row | parent | theta | d  | alpha     | body
//   R1  | world  | q1    | 0  | q2        | -
//   R1t | R1     | q3    | 0  | 0         | shank A m3, c = (0, 0, d3/2)
//   R2  | R1t    | 0     | d3 | q4        | thigh A m2, c = (0, 0, d2/2)
//   R3  | R2     | 0     | d2 | q5        | hip link A m1, c = (0, 0, d1/2)
//   R4  | R3     | pi/2  | d1 | q6        | platform M, c = (0, 0, r)
//   B1  | R3     | pi/2  | d1 | q6 - pi/6 | -
//   B2  | B1     | 0     | s  | q7 - pi/6 | hip link B m1, c = (0, 0, d1/2)
//   B3  | B2     | -pi/2 | d1 | q8        | thigh B m2, c = (0, 0, d2/2)
//   B4  | B3     | 0     | d2 | q9        | shank B m3, c = (0, 0, d3/2)
//   C1  | R3     | pi/2  | d1 | q6 + pi/6 | -
//   C2  | C1     | 0     | s  | q10 + pi/6| hip link C m1, c = (0, 0, d1/2)
//   C3  | C2     | -pi/2 | d1 | q11       | thigh C m2, c = (0, 0, d2/2)
//   C4  | C3     | 0     | d2 | q12       | shank C m3, c = (0, 0, d3/2)
//   Platform inertia in R4: diag(M r^2/2, M(3r^2+t^2)/12, M(3r^2+t^2)/12)
//   (normal = R4's x axis); links diag(m(L^2+t^2)/12, m(L^2+t^2)/12, m t^2/6).
//   Contacts foot_B = (0, 0, d3) in B4, foot_C = (0, 0, d3) in C4.
//   Map to tripod15 (foot A at rest): tripod15's leg-A angles are
//   (-q6, q5, q4), legs B and C take q7..q12 unchanged.
// ---------------------------------------------------------------------------
//
// How the rows become KDL segments. A KDL::Segment is "joint at the segment
// root, then the constant f_tip"; its RigidBodyInertia is expressed in the
// segment's *tip* frame (reference point = tip origin, RotationalInertia
// about the COM in tip axes). The builder below walks a row list as a product
// of elementary transforms: each joint starts a new segment, the constants
// that follow it (up to the next joint) become that segment's f_tip. A body
// (or point, or named frame) attached at some position inside the segment is
// re-expressed in the tip frame. Constants in front of the first joint of a
// branch go into a massless fixed segment. Joint offsets (q_k + c) are never
// given to KDL::Joint: KDL's Segment constructor stores
// f_tip = joint.pose(0)^-1 * f_tip, which silently cancels a joint offset;
// since Rx(q + c) = Rx(q) Rx(c), the offset is put into the constants after
// the joint instead.
//
// Trees are built depth first (each branch complete before the next), so the
// q_nr KDL assigns on addSegment (order of addition) equals the q_nr of a copy
// of the tree (Tree's copy constructor re-adds segments depth first) - the
// tree FK solver keeps its own copy. tree_joint_map() reads the order back
// from the joint names anyway.

#include "kdl_peer.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Dense>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfdsolver_recursive_newton_euler.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/jntspaceinertiamatrix.hpp>
#include <kdl/treefksolverpos_recursive.hpp>
#include <kdl/treeidsolver_recursive_newton_euler.hpp>

#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>
#include <utility>

namespace tripodyn::kdl_peer {

namespace {

using KDL::Frame;
using KDL::Rotation;
using KDL::Vector;
constexpr double pi = std::numbers::pi;

enum class Ax { RotX, RotY, RotZ, TransX, TransY, TransZ };

Frame elementary(Ax ax, double v) {
  switch (ax) {
    case Ax::RotX: return Frame(Rotation::RotX(v));
    case Ax::RotY: return Frame(Rotation::RotY(v));
    case Ax::RotZ: return Frame(Rotation::RotZ(v));
    case Ax::TransX: return Frame(Vector(v, 0, 0));
    case Ax::TransY: return Frame(Vector(0, v, 0));
    case Ax::TransZ: return Frame(Vector(0, 0, v));
  }
  throw std::logic_error("kdl_peer: bad axis");
}

KDL::Joint::JointType joint_type(Ax ax) {
  switch (ax) {
    case Ax::RotX: return KDL::Joint::RotX;
    case Ax::RotY: return KDL::Joint::RotY;
    case Ax::RotZ: return KDL::Joint::RotZ;
    case Ax::TransX: return KDL::Joint::TransX;
    case Ax::TransY: return KDL::Joint::TransY;
    case Ax::TransZ: return KDL::Joint::TransZ;
  }
  throw std::logic_error("kdl_peer: bad axis");
}

// One entry of a D-H row: q_k + c (k >= 1) or the constant c (k == 0).
struct Var {
  int k = 0;
  double c = 0.0;
};
Var cst(double c) { return {0, c}; }
Var var(int k, double c = 0.0) { return {k, c}; }

// Rigid body: mass, COM and inertia about the COM, both in the body's frame.
struct Body {
  double m;
  Eigen::Vector3d c;
  Eigen::Matrix3d I;
};

// Slender link along the frame's x axis (leg3 / tripod15 legs).
Eigen::Matrix3d link_x(double m, double L, double t) {
  const double ax = m * t * t / 6.0, tr = m * (L * L + t * t) / 12.0;
  return Eigen::Vector3d(ax, tr, tr).asDiagonal();
}
// Slender link along the frame's z axis (tripod12).
Eigen::Matrix3d link_z(double m, double L, double t) {
  const double ax = m * t * t / 6.0, tr = m * (L * L + t * t) / 12.0;
  return Eigen::Vector3d(tr, tr, ax).asDiagonal();
}
// Disc with its normal along the frame's z (tripod15) or x (tripod12) axis.
Eigen::Matrix3d disc(double M, double r, double t, int normal_axis) {
  const double n = M * r * r / 2.0, ip = M * (3.0 * r * r + t * t) / 12.0;
  Eigen::Vector3d d(ip, ip, ip);
  d[normal_axis] = n;
  return d.asDiagonal();
}

Eigen::Matrix3d to_eigen(const Rotation& R) {
  Eigen::Matrix3d E;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) E(i, j) = R(i, j);
  return E;
}

// The body re-expressed in the frame X (X = pose of the new frame in the
// body's frame): c' = X^-1 c, I' = R^T I R.
KDL::RigidBodyInertia inertia_in(const Body& b, const Frame& X) {
  const Eigen::Matrix3d R = to_eigen(X.M);
  const Eigen::Vector3d p(X.p.x(), X.p.y(), X.p.z());
  const Eigen::Vector3d c = R.transpose() * (b.c - p);
  const Eigen::Matrix3d I = R.transpose() * b.I * R;
  return KDL::RigidBodyInertia(b.m, Vector(c.x(), c.y(), c.z()),
                               KDL::RotationalInertia(I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)));
}

// Walks one branch of a model, emitting KDL segments into `tree`.
class Builder {
 public:
  Builder(KDL::Tree& tree, std::string hook, std::string prefix, std::vector<SegmentPoint>& points,
          std::vector<SegmentFrame>& frames)
      : tree_(tree), hook_(std::move(hook)), prefix_(std::move(prefix)), points_(points), frames_(frames) {}

  // A constant elementary transform (identity ones are skipped).
  void fixed(Ax ax, double v) {
    if (v == 0.0) return;
    if (open_)
      f_acc_ = f_acc_ * elementary(ax, v);
    else {
      pending_ = pending_ * elementary(ax, v);
      has_pending_ = true;
    }
  }

  // A joint carrying tripodyn coordinate q_k, then the constant `offset`
  // about / along the same axis (Rx(q + c) = Rx(q) Rx(c)).
  void joint(Ax ax, int k, double offset = 0.0) {
    if (open_) close();
    if (has_pending_) emit_fixed();
    open_ = true;
    joint_ = KDL::Joint(std::string("q").append(std::to_string(k)), joint_type(ax));  // not "q" + ...: g++ 12 -Wrestrict
    seg_name_ = prefix_ + "_q" + std::to_string(k);
    f_acc_ = Frame::Identity();
    fixed(ax, offset);
  }

  void entry(Ax rot_or_trans, const Var& v) {
    if (v.k > 0)
      joint(rot_or_trans, v.k, v.c);
    else
      fixed(rot_or_trans, v.c);
  }

  // Standard D-H row A = Rz(theta) Tz(d) Tx(a) Rx(alpha).
  void row(Var theta, Var d, Var a, Var alpha) {
    entry(Ax::RotZ, theta);
    entry(Ax::TransZ, d);
    entry(Ax::TransX, a);
    entry(Ax::RotX, alpha);
  }

  void body(const Body& b) {
    ensure_open();
    bodies_.emplace_back(b, f_acc_);
  }
  void point(const std::string& name, const Vector& p) {
    ensure_open();
    marks_points_.push_back({name, f_acc_ * p});
  }
  void frame(const std::string& name, const Frame& offset = Frame::Identity()) {
    ensure_open();
    marks_frames_.push_back({name, f_acc_ * offset});
  }

  // Emits the open segment; returns the name of the last emitted segment
  // (the hook for branches that start here).
  std::string close() {
    if (has_pending_) ensure_open();  // trailing constants with nothing open: a fixed segment
    if (!open_) return hook_;
    const Frame tip_inv = f_acc_.Inverse();
    KDL::RigidBodyInertia I = KDL::RigidBodyInertia::Zero();
    for (const auto& [b, at] : bodies_) I = I + inertia_in(b, at.Inverse() * f_acc_);
    if (!tree_.addSegment(KDL::Segment(seg_name_, joint_, f_acc_, I), hook_))
      throw std::runtime_error("kdl_peer: cannot add segment " + seg_name_);
    for (const auto& [name, p] : marks_points_) points_.push_back({name, seg_name_, tip_inv * p});
    for (const auto& [name, f] : marks_frames_) frames_.push_back({name, seg_name_, tip_inv * f});
    hook_ = seg_name_;
    open_ = false;
    bodies_.clear();
    marks_points_.clear();
    marks_frames_.clear();
    return hook_;
  }

 private:
  void ensure_open() {
    if (open_) return;
    open_ = true;
    joint_ = KDL::Joint(KDL::Joint::Fixed);
    seg_name_ = prefix_ + "_fixed" + std::to_string(n_fixed_++);
    f_acc_ = pending_;
    pending_ = Frame::Identity();
    has_pending_ = false;
  }
  void emit_fixed() {
    ensure_open();
    close();
  }

  KDL::Tree& tree_;
  std::string hook_, prefix_;
  std::vector<SegmentPoint>& points_;
  std::vector<SegmentFrame>& frames_;
  bool open_ = false, has_pending_ = false;
  int n_fixed_ = 0;
  Frame pending_ = Frame::Identity();
  Frame f_acc_ = Frame::Identity();
  KDL::Joint joint_;
  std::string seg_name_;
  std::vector<std::pair<Body, Frame>> bodies_;  // body, its frame relative to the joint end
  std::vector<std::pair<std::string, Vector>> marks_points_;
  std::vector<std::pair<std::string, Frame>> marks_frames_;
};

// The leg3 rows 1..3 (row 0 is emitted by the caller) with coordinates
// k, k+1, k+2; contact `foot` at the origin of frame 3.
void leg_rows(Builder& b, const Params& p, int k, const std::string& foot) {
  b.row(var(k), cst(0), cst(p.d1), cst(-pi / 2));
  b.body({p.m1, {-p.d1 / 2, 0, 0}, link_x(p.m1, p.d1, p.t)});
  b.row(var(k + 1), cst(0), cst(p.d2), cst(0));
  b.body({p.m2, {-p.d2 / 2, 0, 0}, link_x(p.m2, p.d2, p.t)});
  b.row(var(k + 2), cst(0), cst(p.d3), cst(0));
  b.body({p.m3, {-p.d3 / 2, 0, 0}, link_x(p.m3, p.d3, p.t)});
  b.point(foot, Vector::Zero());
  b.close();
}

}  // namespace

double tripod_total_mass(const Params& p) { return p.M + 3.0 * (p.m1 + p.m2 + p.m3); }

// ---- models ------------------------------------------------------------------

ChainModel leg3_model(const Params& p) {
  KDL::Tree tree("platform");
  std::vector<SegmentPoint> points;
  std::vector<SegmentFrame> frames;
  Builder b(tree, "platform", "leg", points, frames);
  b.row(cst(0), cst(0), cst(p.r), cst(0));  // row 0
  leg_rows(b, p, 1, "foot");
  ChainModel m;
  if (!tree.getChain("platform", points.at(0).segment, m.chain))
    throw std::runtime_error("kdl_peer: leg3 getChain failed");
  m.contacts = std::move(points);
  m.frames = std::move(frames);
  return m;
}

KDL::Chain leg3_chain(const Params& p) { return leg3_model(p).chain; }

TreeModel tripod15_model(const Params& p) {
  TreeModel m{KDL::Tree("world"), {}, {}};
  Builder base(m.tree, "world", "base", m.contacts, m.frames);
  // Floating base: massless virtual segments, then the platform body on the
  // last one, whose tip is the platform frame Tx(q1) Ty(q2) Tz(q3) Rz(q4) Ry(q5) Rx(q6).
  base.joint(Ax::TransX, 1);
  base.joint(Ax::TransY, 2);
  base.joint(Ax::TransZ, 3);
  base.joint(Ax::RotZ, 4);
  base.joint(Ax::RotY, 5);
  base.joint(Ax::RotX, 6);
  base.body({p.M, Eigen::Vector3d::Zero(), disc(p.M, p.r, p.t, 2)});
  base.frame("platform");
  const std::string platform = base.close();

  struct Leg {
    const char* name;
    double theta0;
    int k;
  };
  for (const Leg& leg : {Leg{"A", 2 * pi / 3, 7}, Leg{"B", -2 * pi / 3, 10}, Leg{"C", 0.0, 13}}) {
    Builder b(m.tree, platform, std::string("leg") + leg.name, m.contacts, m.frames);
    b.row(cst(leg.theta0), cst(0), cst(p.r), cst(0));  // row 0 with the placement angle
    leg_rows(b, p, leg.k, std::string("foot_") + leg.name);
  }
  return m;
}

KDL::Tree tripod15_tree(const Params& p) { return tripod15_model(p).tree; }

TreeModel tripod12_model(const Params& p) {
  TreeModel m{KDL::Tree("world"), {}, {}};
  const double s = std::sqrt(3.0) * p.r;
  Builder a(m.tree, "world", "A", m.contacts, m.frames);
  a.row(var(1), cst(0), cst(0), var(2));                    // R1
  a.row(var(3), cst(0), cst(0), cst(0));                    // R1t
  a.body({p.m3, {0, 0, p.d3 / 2}, link_z(p.m3, p.d3, p.t)});  // shank A
  a.row(cst(0), cst(p.d3), cst(0), var(4));                 // R2
  a.body({p.m2, {0, 0, p.d2 / 2}, link_z(p.m2, p.d2, p.t)});  // thigh A
  a.row(cst(0), cst(p.d2), cst(0), var(5));                 // R3
  a.body({p.m1, {0, 0, p.d1 / 2}, link_z(p.m1, p.d1, p.t)});  // hip link A
  // R4, B1, C1 share Rz(pi/2) Tz(d1) Rx(q6): one RotX joint q6 (segment
  // "A_q6", tip = frame R4); B1 = R4 Rx(-pi/6), C1 = R4 Rx(+pi/6).
  a.row(cst(pi / 2), cst(p.d1), cst(0), var(6));            // R4
  a.body({p.M, {0, 0, p.r}, disc(p.M, p.r, p.t, 0)});       // platform, normal = x of R4
  a.frame("R4");
  // Platform frame with tripod15's orientation: origin (0,0,r) in R4, z = R4's
  // x (normal). R4 * K is tripod15's frame "after row 0" of leg A (origin at
  // hip A, x radially out = -z_R4 since the centre is at +r along z_R4,
  // z = normal = x_R4, y = y_R4); tripod15 reaches it from the platform frame
  // by Rz(2pi/3) Tx(r), so platform = R4 * K * Tx(-r) * Rz(-2pi/3).
  // K's columns (in R4 axes): x = (0,0,-1), y = (0,1,0), z = (1,0,0).
  {
    const Frame K(Rotation(0, 0, 1, 0, 1, 0, -1, 0, 0));
    a.frame("platform", K * Frame(Vector(-p.r, 0, 0)) * Frame(Rotation::RotZ(-2 * pi / 3)));
  }
  const std::string r4 = a.close();

  struct Leg {
    const char* name;
    double sign;  // -1 for B, +1 for C
    int k;
  };
  for (const Leg& leg : {Leg{"B", -1.0, 7}, Leg{"C", +1.0, 10}}) {
    Builder b(m.tree, r4, leg.name, m.contacts, m.frames);
    b.fixed(Ax::RotX, leg.sign * pi / 6);                           // B1 / C1: constant part of q6 -+ pi/6
    b.row(cst(0), cst(s), cst(0), var(leg.k, leg.sign * pi / 6));   // B2 / C2
    b.body({p.m1, {0, 0, p.d1 / 2}, link_z(p.m1, p.d1, p.t)});
    b.row(cst(-pi / 2), cst(p.d1), cst(0), var(leg.k + 1));         // B3 / C3
    b.body({p.m2, {0, 0, p.d2 / 2}, link_z(p.m2, p.d2, p.t)});
    b.row(cst(0), cst(p.d2), cst(0), var(leg.k + 2));               // B4 / C4
    b.body({p.m3, {0, 0, p.d3 / 2}, link_z(p.m3, p.d3, p.t)});
    b.point(std::string("foot_") + leg.name, Vector(0, 0, p.d3));
    b.close();
  }
  return m;
}

KDL::Tree tripod12_tree(const Params& p) { return tripod12_model(p).tree; }

std::vector<unsigned> tree_joint_map(const KDL::Tree& tree) {
  const unsigned n = tree.getNrOfJoints();
  std::vector<unsigned> idx(n, n);
  for (const auto& [name, el] : tree.getSegments()) {
    const KDL::Segment& seg = GetTreeElementSegment(el);
    if (seg.getJoint().getType() == KDL::Joint::Fixed) continue;
    const std::string& jn = seg.getJoint().getName();
    unsigned k = 0;
    try {
      if (jn.size() < 2 || jn[0] != 'q') throw std::invalid_argument(jn);
      k = static_cast<unsigned>(std::stoul(jn.substr(1)));
    } catch (const std::exception&) {
      throw std::runtime_error("kdl_peer: joint '" + jn + "' is not named q<k>");
    }
    if (k < 1 || k > n || idx[k - 1] != n) throw std::runtime_error("kdl_peer: bad or repeated joint " + jn);
    idx[k - 1] = GetTreeElementQNr(el);
  }
  return idx;
}

// ---- one-off helpers -----------------------------------------------------------

namespace {

KDL::JntArray to_kdl(const Eigen::VectorXd& v) {
  KDL::JntArray a(static_cast<unsigned>(v.size()));
  a.data = v;
  return a;
}
KDL::JntArray to_kdl(const Eigen::VectorXd& v, const std::vector<unsigned>& idx) {
  KDL::JntArray a(static_cast<unsigned>(idx.size()));
  for (std::size_t i = 0; i < idx.size(); ++i) a(idx[i]) = v[static_cast<Eigen::Index>(i)];
  return a;
}
Eigen::VectorXd from_kdl(const KDL::JntArray& a, const std::vector<unsigned>& idx) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(idx.size()));
  for (std::size_t i = 0; i < idx.size(); ++i) v[static_cast<Eigen::Index>(i)] = a(idx[i]);
  return v;
}
void check(int rc, const char* what) {
  if (rc < 0) throw std::runtime_error(std::string("kdl_peer: ") + what + " failed, KDL error " + std::to_string(rc));
}
void check_size(Eigen::Index got, unsigned n) {
  if (got != static_cast<Eigen::Index>(n)) throw std::invalid_argument("kdl_peer: vector size does not match the joints");
}

}  // namespace

Eigen::MatrixXd mass_matrix(const KDL::Chain& chain, const Eigen::VectorXd& q) {
  check_size(q.size(), chain.getNrOfJoints());
  KDL::ChainDynParam dyn(chain, Vector::Zero());
  KDL::JntSpaceInertiaMatrix H(chain.getNrOfJoints());
  check(dyn.JntToMass(to_kdl(q), H), "ChainDynParam::JntToMass");
  return H.data;
}

Eigen::MatrixXd mass_matrix_rne(const KDL::Chain& chain, const Eigen::VectorXd& q) {
  const unsigned n = chain.getNrOfJoints();
  check_size(q.size(), n);
  KDL::ChainIdSolver_RNE id(chain, Vector::Zero());
  KDL::JntArray kq = to_kdl(q), zero(n), e(n), tau(n);
  KDL::Wrenches f(chain.getNrOfSegments(), KDL::Wrench::Zero());
  Eigen::MatrixXd D(n, n);
  for (unsigned j = 0; j < n; ++j) {
    SetToZero(e);
    e(j) = 1.0;
    check(id.CartToJnt(kq, zero, e, f, tau), "ChainIdSolver_RNE");
    D.col(j) = tau.data;
  }
  return D;
}

Eigen::VectorXd coriolis_vector(const KDL::Chain& chain, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  check_size(q.size(), chain.getNrOfJoints());
  check_size(qd.size(), chain.getNrOfJoints());
  KDL::ChainDynParam dyn(chain, Vector::Zero());
  KDL::JntArray c(chain.getNrOfJoints());
  check(dyn.JntToCoriolis(to_kdl(q), to_kdl(qd), c), "ChainDynParam::JntToCoriolis");
  return c.data;
}

Eigen::VectorXd gravity(const KDL::Chain& chain, const Eigen::VectorXd& q, double g) {
  check_size(q.size(), chain.getNrOfJoints());
  KDL::ChainDynParam dyn(chain, Vector(0, 0, -g));
  KDL::JntArray gv(chain.getNrOfJoints());
  check(dyn.JntToGravity(to_kdl(q), gv), "ChainDynParam::JntToGravity");
  return gv.data;
}

Eigen::VectorXd inverse_dynamics(const KDL::Chain& chain, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                 const Eigen::VectorXd& qdd, double g) {
  const unsigned n = chain.getNrOfJoints();
  check_size(q.size(), n);
  check_size(qd.size(), n);
  check_size(qdd.size(), n);
  KDL::ChainIdSolver_RNE id(chain, Vector(0, 0, -g));
  KDL::JntArray tau(n);
  KDL::Wrenches f(chain.getNrOfSegments(), KDL::Wrench::Zero());
  check(id.CartToJnt(to_kdl(q), to_kdl(qd), to_kdl(qdd), f, tau), "ChainIdSolver_RNE");
  return tau.data;
}

namespace {
Eigen::VectorXd tree_rne(const KDL::Tree& tree, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                         const Eigen::VectorXd& qdd, double g) {
  const std::vector<unsigned> idx = tree_joint_map(tree);
  check_size(q.size(), tree.getNrOfJoints());
  check_size(qd.size(), tree.getNrOfJoints());
  check_size(qdd.size(), tree.getNrOfJoints());
  KDL::TreeIdSolver_RNE id(tree, Vector(0, 0, -g));
  KDL::JntArray tau(tree.getNrOfJoints());
  check(id.CartToJnt(to_kdl(q, idx), to_kdl(qd, idx), to_kdl(qdd, idx), KDL::WrenchMap(), tau), "TreeIdSolver_RNE");
  return from_kdl(tau, idx);
}
}  // namespace

Eigen::MatrixXd mass_matrix(const KDL::Tree& tree, const Eigen::VectorXd& q) {
  const Eigen::Index n = tree.getNrOfJoints();
  Eigen::MatrixXd D(n, n);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  for (Eigen::Index j = 0; j < n; ++j) D.col(j) = tree_rne(tree, q, zero, Eigen::VectorXd::Unit(n, j), 0.0);
  return D;
}
Eigen::VectorXd coriolis_vector(const KDL::Tree& tree, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  return tree_rne(tree, q, qd, Eigen::VectorXd::Zero(q.size()), 0.0);
}
Eigen::VectorXd gravity(const KDL::Tree& tree, const Eigen::VectorXd& q, double g) {
  return tree_rne(tree, q, Eigen::VectorXd::Zero(q.size()), Eigen::VectorXd::Zero(q.size()), g);
}
Eigen::VectorXd inverse_dynamics(const KDL::Tree& tree, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                 const Eigen::VectorXd& qdd, double g) {
  return tree_rne(tree, q, qd, qdd, g);
}

Eigen::Vector3d point_position(const KDL::Tree& tree, const Eigen::VectorXd& q, const std::string& segment,
                               const Eigen::Vector3d& point_in_tip) {
  check_size(q.size(), tree.getNrOfJoints());
  KDL::TreeFkSolverPos_recursive fk(tree);
  Frame F;
  check(fk.JntToCart(to_kdl(q, tree_joint_map(tree)), F, segment), "TreeFkSolverPos_recursive");
  const Vector w = F * Vector(point_in_tip.x(), point_in_tip.y(), point_in_tip.z());
  return {w.x(), w.y(), w.z()};
}

// ---- Leg3Peer ------------------------------------------------------------------

struct Leg3Peer::Impl {
  // Every KDL solver keeps a reference to `model.chain`: Impl never moves.
  Params p;
  ChainModel model;
  unsigned n, ns;
  KDL::ChainDynParam dyn;
  KDL::ChainIdSolver_RNE id_g, id_0;
  KDL::ChainFdSolver_RNE fd;
  KDL::ChainFkSolverPos_recursive fk;
  KDL::JntArray q, qd, qdd, tau, zero, out;
  KDL::JntSpaceInertiaMatrix H;
  KDL::Wrenches f_ext;
  std::vector<int> contact_seg_nr;  // number of segments from the base to the contact's segment tip
  Frame F;

  explicit Impl(const Params& pp)
      : p(pp),
        model(leg3_model(pp)),
        n(model.chain.getNrOfJoints()),
        ns(model.chain.getNrOfSegments()),
        dyn(model.chain, Vector(0, 0, -pp.g)),
        id_g(model.chain, Vector(0, 0, -pp.g)),
        id_0(model.chain, Vector::Zero()),
        fd(model.chain, Vector(0, 0, -pp.g)),
        fk(model.chain),
        q(n), qd(n), qdd(n), tau(n), zero(n), out(n), H(n),
        f_ext(ns, KDL::Wrench::Zero()) {
    for (const auto& c : model.contacts) {
      int nr = -1;
      for (unsigned i = 0; i < ns; ++i)
        if (model.chain.getSegment(i).getName() == c.segment) nr = static_cast<int>(i) + 1;
      if (nr < 0) throw std::runtime_error("kdl_peer: contact segment not in chain");
      contact_seg_nr.push_back(nr);
    }
  }
  void set(KDL::JntArray& a, const double* v) {
    for (unsigned i = 0; i < n; ++i) a(i) = v[i];
  }
  void get(const KDL::JntArray& a, double* v) const {
    for (unsigned i = 0; i < n; ++i) v[i] = a(i);
  }
};

Leg3Peer::Leg3Peer(const Params& p) : impl_(std::make_unique<Impl>(p)) {}
Leg3Peer::~Leg3Peer() = default;
Leg3Peer::Leg3Peer(Leg3Peer&&) noexcept = default;
Leg3Peer& Leg3Peer::operator=(Leg3Peer&&) noexcept = default;
const Params& Leg3Peer::params() const { return impl_->p; }
const ChainModel& Leg3Peer::model() const { return impl_->model; }
const KDL::Chain& Leg3Peer::chain() const { return impl_->model.chain; }

void Leg3Peer::mass_matrix(const double* q, double* D) {
  Impl& m = *impl_;
  m.set(m.q, q);
  check(m.dyn.JntToMass(m.q, m.H), "ChainDynParam::JntToMass");
  for (unsigned j = 0; j < m.n; ++j)
    for (unsigned i = 0; i < m.n; ++i) D[i + m.n * j] = m.H(i, j);
}

void Leg3Peer::mass_matrix_rne(const double* q, double* D) {
  Impl& m = *impl_;
  m.set(m.q, q);
  for (unsigned j = 0; j < m.n; ++j) {
    SetToZero(m.qdd);
    m.qdd(j) = 1.0;
    check(m.id_0.CartToJnt(m.q, m.zero, m.qdd, m.f_ext, m.tau), "ChainIdSolver_RNE");
    for (unsigned i = 0; i < m.n; ++i) D[i + m.n * j] = m.tau(i);
  }
}

void Leg3Peer::coriolis_vector(const double* q, const double* qd, double* Cqd) {
  Impl& m = *impl_;
  m.set(m.q, q);
  m.set(m.qd, qd);
  check(m.dyn.JntToCoriolis(m.q, m.qd, m.out), "ChainDynParam::JntToCoriolis");
  m.get(m.out, Cqd);
}

void Leg3Peer::gravity(const double* q, double* g) {
  Impl& m = *impl_;
  m.set(m.q, q);
  check(m.dyn.JntToGravity(m.q, m.out), "ChainDynParam::JntToGravity");
  m.get(m.out, g);
}

void Leg3Peer::nonlinear_effects(const double* q, const double* qd, double* h) {
  Impl& m = *impl_;
  m.set(m.q, q);
  m.set(m.qd, qd);
  check(m.id_g.CartToJnt(m.q, m.qd, m.zero, m.f_ext, m.tau), "ChainIdSolver_RNE");
  m.get(m.tau, h);
}

void Leg3Peer::inverse_dynamics(const double* q, const double* qd, const double* qdd, double* tau) {
  Impl& m = *impl_;
  m.set(m.q, q);
  m.set(m.qd, qd);
  m.set(m.qdd, qdd);
  check(m.id_g.CartToJnt(m.q, m.qd, m.qdd, m.f_ext, m.tau), "ChainIdSolver_RNE");
  m.get(m.tau, tau);
}

void Leg3Peer::forward_dynamics(const double* q, const double* qd, const double* tau, double* qdd) {
  Impl& m = *impl_;
  m.set(m.q, q);
  m.set(m.qd, qd);
  m.set(m.tau, tau);
  check(m.fd.CartToJnt(m.q, m.qd, m.tau, m.f_ext, m.out), "ChainFdSolver_RNE");
  m.get(m.out, qdd);
}

double Leg3Peer::kinetic_energy(const double* q, const double* qd) {
  Impl& m = *impl_;
  m.set(m.q, q);
  check(m.dyn.JntToMass(m.q, m.H), "ChainDynParam::JntToMass");
  const Eigen::Map<const Eigen::VectorXd> v(qd, m.n);
  return 0.5 * v.dot(m.H.data * v);
}

double Leg3Peer::potential_energy(const double* q) {
  Impl& m = *impl_;
  Frame F = Frame::Identity();
  double P = 0.0;
  unsigned j = 0;
  for (unsigned i = 0; i < m.ns; ++i) {
    const KDL::Segment& seg = m.model.chain.getSegment(i);
    const bool moving = seg.getJoint().getType() != KDL::Joint::Fixed;
    F = F * seg.pose(moving ? q[j++] : 0.0);
    const double mass = seg.getInertia().getMass();
    if (mass > 0.0) P += mass * m.p.g * (F * seg.getInertia().getCOG()).z();
  }
  return P;
}

void Leg3Peer::contact_position(int k, const double* q, double* pos) {
  Impl& m = *impl_;
  m.set(m.q, q);
  const auto kk = static_cast<std::size_t>(k);
  check(m.fk.JntToCart(m.q, m.F, m.contact_seg_nr.at(kk)), "ChainFkSolverPos_recursive");
  const Vector w = m.F * m.model.contacts[kk].point;
  pos[0] = w.x();
  pos[1] = w.y();
  pos[2] = w.z();
}

Eigen::MatrixXd Leg3Peer::mass_matrix(const Eigen::VectorXd& q) {
  check_size(q.size(), nq);
  Eigen::MatrixXd D(nq, nq);
  mass_matrix(q.data(), D.data());
  return D;
}
Eigen::VectorXd Leg3Peer::coriolis_vector(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  check_size(q.size(), nq);
  check_size(qd.size(), nq);
  Eigen::VectorXd c(nq);
  coriolis_vector(q.data(), qd.data(), c.data());
  return c;
}
Eigen::VectorXd Leg3Peer::gravity(const Eigen::VectorXd& q) {
  check_size(q.size(), nq);
  Eigen::VectorXd g(nq);
  gravity(q.data(), g.data());
  return g;
}
Eigen::Vector3d Leg3Peer::contact_position(int k, const Eigen::VectorXd& q) {
  check_size(q.size(), nq);
  Eigen::Vector3d p;
  contact_position(k, q.data(), p.data());
  return p;
}

// ---- TreePeer ------------------------------------------------------------------

struct TreePeer::Impl {
  // The RNE solvers keep a reference to `model.tree`: Impl never moves.
  Params p;
  TreeModel model;
  unsigned n;
  std::vector<unsigned> idx;
  KDL::TreeIdSolver_RNE id_g, id_0;
  KDL::TreeFkSolverPos_recursive fk;  // holds its own copy of the tree
  KDL::JntArray q, qd, qdd, tau, zero;
  KDL::WrenchMap f_ext;
  Eigen::MatrixXd D;
  Eigen::VectorXd rhs;
  Eigen::LLT<Eigen::MatrixXd> llt;
  std::vector<std::pair<std::string, double>> masses;  // segment, mass (for the potential)
  Frame F;

  Impl(TreeModel m, const Params& pp)
      : p(pp),
        model(std::move(m)),
        n(model.tree.getNrOfJoints()),
        idx(tree_joint_map(model.tree)),
        id_g(model.tree, Vector(0, 0, -pp.g)),
        id_0(model.tree, Vector::Zero()),
        fk(model.tree),
        q(n), qd(n), qdd(n), tau(n), zero(n),
        D(n, n), rhs(n), llt(static_cast<Eigen::Index>(n)) {
    // The FK solver's copy must number the joints as the original does.
    if (tree_joint_map(KDL::Tree(model.tree)) != idx)
      throw std::logic_error("kdl_peer: tree joint numbering changes on copy (tree not built depth first)");
    for (const auto& [name, el] : model.tree.getSegments()) {
      const double mass = GetTreeElementSegment(el).getInertia().getMass();
      if (mass > 0.0) masses.emplace_back(name, mass);
    }
  }
  void set(KDL::JntArray& a, const double* v) const {
    for (unsigned i = 0; i < n; ++i) a(idx[i]) = v[i];
  }
  void get(const KDL::JntArray& a, double* v) const {
    for (unsigned i = 0; i < n; ++i) v[i] = a(idx[i]);
  }
  void mass(const double* qv, double* Dout) {
    set(q, qv);
    for (unsigned j = 0; j < n; ++j) {
      SetToZero(qdd);
      qdd(idx[j]) = 1.0;
      // qd = 0 and no gravity: tau = D e_j exactly (no bias term to subtract).
      check(id_0.CartToJnt(q, zero, qdd, f_ext, tau), "TreeIdSolver_RNE");
      get(tau, Dout + static_cast<std::size_t>(n) * j);
    }
  }
};

TreePeer::TreePeer(TreeModel model, const Params& p) : impl_(std::make_unique<Impl>(std::move(model), p)) {}
TreePeer TreePeer::tripod15(const Params& p) { return TreePeer(tripod15_model(p), p); }
TreePeer TreePeer::tripod12(const Params& p) { return TreePeer(tripod12_model(p), p); }
TreePeer::~TreePeer() = default;
TreePeer::TreePeer(TreePeer&&) noexcept = default;
TreePeer& TreePeer::operator=(TreePeer&&) noexcept = default;

int TreePeer::dof() const { return static_cast<int>(impl_->n); }
int TreePeer::n_contacts() const { return static_cast<int>(impl_->model.contacts.size()); }
const Params& TreePeer::params() const { return impl_->p; }
const TreeModel& TreePeer::model() const { return impl_->model; }
const KDL::Tree& TreePeer::tree() const { return impl_->model.tree; }
const std::vector<unsigned>& TreePeer::kdl_index() const { return impl_->idx; }
int TreePeer::contact_index(const std::string& name) const {
  const auto& c = impl_->model.contacts;
  for (std::size_t i = 0; i < c.size(); ++i)
    if (c[i].name == name) return static_cast<int>(i);
  return -1;
}

void TreePeer::mass_matrix(const double* q, double* D) { impl_->mass(q, D); }

void TreePeer::coriolis_vector(const double* q, const double* qd, double* Cqd) {
  Impl& m = *impl_;
  m.set(m.q, q);
  m.set(m.qd, qd);
  check(m.id_0.CartToJnt(m.q, m.qd, m.zero, m.f_ext, m.tau), "TreeIdSolver_RNE");
  m.get(m.tau, Cqd);
}

void TreePeer::gravity(const double* q, double* g) {
  Impl& m = *impl_;
  m.set(m.q, q);
  check(m.id_g.CartToJnt(m.q, m.zero, m.zero, m.f_ext, m.tau), "TreeIdSolver_RNE");
  m.get(m.tau, g);
}

void TreePeer::nonlinear_effects(const double* q, const double* qd, double* h) {
  Impl& m = *impl_;
  m.set(m.q, q);
  m.set(m.qd, qd);
  check(m.id_g.CartToJnt(m.q, m.qd, m.zero, m.f_ext, m.tau), "TreeIdSolver_RNE");
  m.get(m.tau, h);
}

void TreePeer::inverse_dynamics(const double* q, const double* qd, const double* qdd, double* tau) {
  Impl& m = *impl_;
  m.set(m.q, q);
  m.set(m.qd, qd);
  m.set(m.qdd, qdd);
  check(m.id_g.CartToJnt(m.q, m.qd, m.qdd, m.f_ext, m.tau), "TreeIdSolver_RNE");
  m.get(m.tau, tau);
}

void TreePeer::forward_dynamics(const double* q, const double* qd, const double* tau, double* qdd) {
  Impl& m = *impl_;
  m.mass(q, m.D.data());
  nonlinear_effects(q, qd, m.rhs.data());
  const Eigen::Map<const Eigen::VectorXd> t(tau, m.n);
  m.rhs = t - m.rhs;
  m.llt.compute(m.D);
  if (m.llt.info() != Eigen::Success) throw std::runtime_error("kdl_peer: D is not positive definite");
  Eigen::Map<Eigen::VectorXd>(qdd, m.n) = m.llt.solve(m.rhs);
}

double TreePeer::kinetic_energy(const double* q, const double* qd) {
  Impl& m = *impl_;
  m.mass(q, m.D.data());
  const Eigen::Map<const Eigen::VectorXd> v(qd, m.n);
  return 0.5 * v.dot(m.D * v);
}

double TreePeer::potential_energy(const double* q) {
  Impl& m = *impl_;
  m.set(m.q, q);
  double P = 0.0;
  for (const auto& [name, mass] : m.masses) {
    check(m.fk.JntToCart(m.q, m.F, name), "TreeFkSolverPos_recursive");
    const KDL::Segment& seg = GetTreeElementSegment(m.model.tree.getSegment(name)->second);
    P += mass * m.p.g * (m.F * seg.getInertia().getCOG()).z();
  }
  return P;
}

void TreePeer::contact_position(int k, const double* q, double* pos) {
  Impl& m = *impl_;
  const SegmentPoint& c = m.model.contacts.at(static_cast<std::size_t>(k));
  m.set(m.q, q);
  check(m.fk.JntToCart(m.q, m.F, c.segment), "TreeFkSolverPos_recursive");
  const Vector w = m.F * c.point;
  pos[0] = w.x();
  pos[1] = w.y();
  pos[2] = w.z();
}

Eigen::Matrix4d TreePeer::frame_pose(const std::string& name, const double* q) {
  Impl& m = *impl_;
  for (const SegmentFrame& f : m.model.frames) {
    if (f.name != name) continue;
    m.set(m.q, q);
    check(m.fk.JntToCart(m.q, m.F, f.segment), "TreeFkSolverPos_recursive");
    const Frame W = m.F * f.offset;
    Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
    T.topLeftCorner<3, 3>() = to_eigen(W.M);
    T.topRightCorner<3, 1>() = Eigen::Vector3d(W.p.x(), W.p.y(), W.p.z());
    return T;
  }
  throw std::out_of_range("kdl_peer: no frame named " + name);
}

Eigen::MatrixXd TreePeer::mass_matrix(const Eigen::VectorXd& q) {
  check_size(q.size(), impl_->n);
  Eigen::MatrixXd D(dof(), dof());
  mass_matrix(q.data(), D.data());
  return D;
}
Eigen::VectorXd TreePeer::coriolis_vector(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  check_size(q.size(), impl_->n);
  check_size(qd.size(), impl_->n);
  Eigen::VectorXd c(dof());
  coriolis_vector(q.data(), qd.data(), c.data());
  return c;
}
Eigen::VectorXd TreePeer::gravity(const Eigen::VectorXd& q) {
  check_size(q.size(), impl_->n);
  Eigen::VectorXd g(dof());
  gravity(q.data(), g.data());
  return g;
}
Eigen::Vector3d TreePeer::contact_position(int k, const Eigen::VectorXd& q) {
  check_size(q.size(), impl_->n);
  Eigen::Vector3d p;
  contact_position(k, q.data(), p.data());
  return p;
}

}  // namespace tripodyn::kdl_peer
