// Independent numeric peer for the generated dynamics, built on Orocos KDL 1.5.
//
// The generated code (generated/*.cpp, from models/*.yaml by tripodyn-gen and
// GiNaC) is checked against, and benchmarked next to, the recursive
// Newton-Euler solvers of KDL. Nothing here shares code or data with the
// generator: the three models are re-entered below from the model contract
// (the facts are copied into kdl_peer.cpp's comments), so a mistake in the
// generator or in a model file shows up as a disagreement.
//
// Models (all lengths in m, masses in kg, world z up, gravity (0, 0, -g)):
//   leg3      3 joints, one leg on a fixed platform          -> KDL::Chain
//   tripod15  15 joints, 6-DOF floating base + three legs    -> KDL::Tree
//   tripod12  12 joints, tree rooted at stance foot A        -> KDL::Tree
//
// Coordinates are always given in tripodyn's order q1..qn (index 0..n-1).
// Every KDL joint is named "q<k>" after the tripodyn coordinate it carries;
// the KDL solvers index joints by the tree's own q_nr, and the peers translate
// through kdl_index() (tripodyn index i -> KDL q_nr). Raw-array matrices are
// column-major, D[i + n*j] = row i, column j, as in the generated code.
//
// Equations of motion: D(q) qdd + C(q, qd) qd + g(q) = tau.
#pragma once

#include <Eigen/Core>
#include <kdl/chain.hpp>
#include <kdl/frames.hpp>
#include <kdl/tree.hpp>

#include <memory>
#include <string>
#include <vector>

namespace tripodyn::kdl_peer {

// Model parameters with the defaults of the model contract (SI units).
struct Params {
  double g = 9.81;   // gravity
  double r = 0.12;   // platform radius: hip-yaw axis to platform centre
  double d1 = 0.1;   // hip link
  double d2 = 0.4;   // thigh
  double d3 = 0.4;   // shank
  double M = 1.0;    // platform mass
  double m1 = 0.1;   // hip link mass
  double m2 = 0.5;   // thigh mass
  double m3 = 0.5;   // shank mass
  double t = 0.02;   // link and platform thickness
};

// M + 3 (m1 + m2 + m3): the mass of tripod15 / tripod12.
double tripod_total_mass(const Params& p);

// A point fixed in a segment: `point` is in the segment's *tip* frame.
struct SegmentPoint {
  std::string name;
  std::string segment;
  KDL::Vector point;
};
// A frame fixed in a segment: world pose = (segment tip pose) * offset.
struct SegmentFrame {
  std::string name;
  std::string segment;
  KDL::Frame offset;
};

struct ChainModel {
  KDL::Chain chain;                    // joint order = tripodyn order
  std::vector<SegmentPoint> contacts;  // segment = name of a chain segment
  std::vector<SegmentFrame> frames;
};

struct TreeModel {
  KDL::Tree tree;                      // joints named "q1".."qn"
  std::vector<SegmentPoint> contacts;
  std::vector<SegmentFrame> frames;
};

// ---- model builders --------------------------------------------------------
// leg3: base = platform frame (fixed, z up); joints q1 hip yaw, q2 hip pitch,
// q3 knee. Contact "foot" = origin of D-H frame 3.
ChainModel leg3_model(const Params& p = {});
KDL::Chain leg3_chain(const Params& p = {});

// tripod15: root "world"; q1..q3 platform position, q4..q6 Z-Y-X Euler angles
// (R = Rz(q4) Ry(q5) Rx(q6)); legs A (q7..q9, placement 2pi/3),
// B (q10..q12, -2pi/3), C (q13..q15, 0). Contacts "foot_A", "foot_B",
// "foot_C"; frame "platform" (centre, z = normal).
TreeModel tripod15_model(const Params& p = {});
KDL::Tree tripod15_tree(const Params& p = {});

// tripod12: root "world" = stance foot A (pinned at the origin). Contacts
// "foot_B", "foot_C" (foot A is the world origin); frames "R4" (D-H frame R4:
// x = platform normal, platform centre at (0, 0, r)) and "platform" (the
// tripod15 platform frame: origin at the centre, z = R4's x, x towards leg
// C's hip; = R4 * K * Tx(-r) * Rz(-2pi/3) with K = [0 0 1; 0 1 0; -1 0 0]).
// With it, tripod15's q1..q6 of a tripod12 state are its position and
// Z-Y-X Euler angles, and tripod15's legs are A = (-q6, q5, q4), B = (q7, q8,
// q9), C = (q10, q11, q12) of tripod12.
TreeModel tripod12_model(const Params& p = {});
KDL::Tree tripod12_tree(const Params& p = {});

// kdl_index[i] = KDL q_nr of the joint named "q<i+1>". Throws
// std::runtime_error if the tree's movable joints are not exactly q1..qn.
std::vector<unsigned> tree_joint_map(const KDL::Tree& tree);

// ---- one-off evaluation helpers (Eigen, tripodyn order; build solvers on
// every call: use the peer classes below in loops) -----------------------------
// Chains: joint order of the chain.
Eigen::MatrixXd mass_matrix(const KDL::Chain& chain, const Eigen::VectorXd& q);       // ChainDynParam::JntToMass
Eigen::MatrixXd mass_matrix_rne(const KDL::Chain& chain, const Eigen::VectorXd& q);   // ChainIdSolver_RNE, column by column
Eigen::VectorXd coriolis_vector(const KDL::Chain& chain, const Eigen::VectorXd& q,
                                const Eigen::VectorXd& qd);                             // ChainDynParam::JntToCoriolis
Eigen::VectorXd gravity(const KDL::Chain& chain, const Eigen::VectorXd& q, double g);  // ChainDynParam::JntToGravity
Eigen::VectorXd inverse_dynamics(const KDL::Chain& chain, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                 const Eigen::VectorXd& qdd, double g);                // ChainIdSolver_RNE
// Trees (TreeIdSolver_RNE), joints named "q1".."qn", q in tripodyn order.
Eigen::MatrixXd mass_matrix(const KDL::Tree& tree, const Eigen::VectorXd& q);
Eigen::VectorXd coriolis_vector(const KDL::Tree& tree, const Eigen::VectorXd& q, const Eigen::VectorXd& qd);
Eigen::VectorXd gravity(const KDL::Tree& tree, const Eigen::VectorXd& q, double g);
Eigen::VectorXd inverse_dynamics(const KDL::Tree& tree, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                 const Eigen::VectorXd& qdd, double g);
// World position of a point given in a segment's tip frame.
Eigen::Vector3d point_position(const KDL::Tree& tree, const Eigen::VectorXd& q, const std::string& segment,
                               const Eigen::Vector3d& point_in_tip);

// ---- preallocated peers (benchmarks: a call measures only the KDL solve) ----
// Raw arrays, tripodyn order, matrices column-major. Not thread-safe (shared
// work arrays); movable, not copyable.
class Leg3Peer {
 public:
  explicit Leg3Peer(const Params& p = {});
  ~Leg3Peer();
  Leg3Peer(Leg3Peer&&) noexcept;
  Leg3Peer& operator=(Leg3Peer&&) noexcept;
  Leg3Peer(const Leg3Peer&) = delete;
  Leg3Peer& operator=(const Leg3Peer&) = delete;

  static constexpr int nq = 3;
  static constexpr int n_contacts = 1;
  int dof() const { return nq; }
  const Params& params() const;
  const ChainModel& model() const;
  const KDL::Chain& chain() const;

  void mass_matrix(const double* q, double* D);                    // ChainDynParam::JntToMass
  void mass_matrix_rne(const double* q, double* D);                // ChainIdSolver_RNE: tau(q, 0, e_j), no gravity
  void coriolis_vector(const double* q, const double* qd, double* Cqd);  // ChainDynParam::JntToCoriolis
  void gravity(const double* q, double* g);                        // ChainDynParam::JntToGravity
  void nonlinear_effects(const double* q, const double* qd, double* h);  // ChainIdSolver_RNE(q, qd, 0) = C qd + g
  void inverse_dynamics(const double* q, const double* qd, const double* qdd, double* tau);  // ChainIdSolver_RNE
  void forward_dynamics(const double* q, const double* qd, const double* tau, double* qdd);  // ChainFdSolver_RNE
  double kinetic_energy(const double* q, const double* qd);        // 0.5 qd^T D qd (JntToMass)
  double potential_energy(const double* q);                        // sum m g z_com (FK)
  void contact_position(int k, const double* q, double* pos);     // ChainFkSolverPos_recursive; k = 0: "foot"

  // Eigen conveniences (allocate the result).
  Eigen::MatrixXd mass_matrix(const Eigen::VectorXd& q);
  Eigen::VectorXd coriolis_vector(const Eigen::VectorXd& q, const Eigen::VectorXd& qd);
  Eigen::VectorXd gravity(const Eigen::VectorXd& q);
  Eigen::Vector3d contact_position(int k, const Eigen::VectorXd& q);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

class TreePeer {
 public:
  TreePeer(TreeModel model, const Params& p);
  static TreePeer tripod15(const Params& p = {});
  static TreePeer tripod12(const Params& p = {});
  ~TreePeer();
  TreePeer(TreePeer&&) noexcept;
  TreePeer& operator=(TreePeer&&) noexcept;
  TreePeer(const TreePeer&) = delete;
  TreePeer& operator=(const TreePeer&) = delete;

  int dof() const;
  int n_contacts() const;
  const Params& params() const;
  const TreeModel& model() const;
  const KDL::Tree& tree() const;
  // kdl_index()[i] = KDL q_nr of tripodyn coordinate q_{i+1}.
  const std::vector<unsigned>& kdl_index() const;
  // Index of a contact by name ("foot_A", ...), -1 if absent.
  int contact_index(const std::string& name) const;

  void mass_matrix(const double* q, double* D);                    // n TreeIdSolver_RNE calls: tau(q, 0, e_j), no gravity
  void coriolis_vector(const double* q, const double* qd, double* Cqd);  // tau(q, qd, 0), no gravity
  void gravity(const double* q, double* g);                        // tau(q, 0, 0), gravity
  void nonlinear_effects(const double* q, const double* qd, double* h);  // tau(q, qd, 0), gravity
  void inverse_dynamics(const double* q, const double* qd, const double* qdd, double* tau);
  void forward_dynamics(const double* q, const double* qd, const double* tau, double* qdd);  // D (RNE columns), LLT solve
  double kinetic_energy(const double* q, const double* qd);
  double potential_energy(const double* q);
  void contact_position(int k, const double* q, double* pos);     // TreeFkSolverPos_recursive
  // World pose of a named frame of model().frames, 4x4 homogeneous.
  Eigen::Matrix4d frame_pose(const std::string& name, const double* q);

  Eigen::MatrixXd mass_matrix(const Eigen::VectorXd& q);
  Eigen::VectorXd coriolis_vector(const Eigen::VectorXd& q, const Eigen::VectorXd& qd);
  Eigen::VectorXd gravity(const Eigen::VectorXd& q);
  Eigen::Vector3d contact_position(int k, const Eigen::VectorXd& q);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tripodyn::kdl_peer
