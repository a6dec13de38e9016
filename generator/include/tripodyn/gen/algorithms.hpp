#pragma once
/// @file algorithms.hpp
/// Symbolic rigid-body algorithms on a SymbolicTree, unrolled into a Program.
/// All vectors of a node are expressed in that node's frame (Featherstone's
/// local-coordinates form); coordinate-space results sum the joints a
/// coordinate drives (a coordinate may drive sibling joints, tripod12's hip).

#include <vector>

#include "tripodyn/gen/program.hpp"
#include "tripodyn/gen/symbolic_tree.hpp"

namespace tripodyn::gen {

/// Which terms a recursion keeps; the others are exact zeros that fold away.
struct Terms {
  bool velocity = true;      ///< qd
  bool acceleration = true;  ///< qdd
  bool gravity = true;
};

/// Forward pass: angular velocity w, linear velocity v of the node origin,
/// their time derivatives dw, a (a includes -gravity when requested), per node.
struct Motion {
  std::vector<V3> w, v, dw, a;
};
Motion forward_motion(const SymbolicTree& tree, Program& prog, Terms terms);

/// Recursive Newton-Euler: tau = D(q) qdd + C(q, qd) qd + g(q) for the chosen terms.
std::vector<GiNaC::ex> inverse_dynamics(const SymbolicTree& tree, Program& prog, Terms terms);

/// Composite-rigid-body algorithm: D(q), row-major nq x nq, symmetric.
std::vector<GiNaC::ex> mass_matrix(const SymbolicTree& tree, Program& prog);

/// Christoffel-form Coriolis matrix C_kj = sum_i 1/2 (dD_kj/dq_i + dD_ki/dq_j - dD_ij/dq_k) qd_i,
/// row-major, from the program's D (so that Ddot - 2C is skew-symmetric).
std::vector<GiNaC::ex> coriolis_matrix(const SymbolicTree& tree, Program& prog, const std::vector<GiNaC::ex>& D);

/// d tau / dq and d tau / dqd of the recursive Newton-Euler tau (both
/// row-major nq x nq: entry (r, i) = d tau_r / d q_i), by forward
/// differentiation through the program (dynamics_derivatives.cpp).
struct InverseDynamicsDerivatives {
  std::vector<GiNaC::ex> dtau_dq, dtau_dqd;
};
InverseDynamicsDerivatives inverse_dynamics_derivatives(const SymbolicTree& tree, Program& prog,
                                                         const std::vector<GiNaC::ex>& tau);

/// dg/dq of the gravity vector g(q), row-major nq x nq (symmetric: g = dP/dq).
std::vector<GiNaC::ex> gravity_derivative(const SymbolicTree& tree, Program& prog, const std::vector<GiNaC::ex>& g);

GiNaC::ex kinetic_energy(const SymbolicTree& tree, Program& prog);
GiNaC::ex potential_energy(const SymbolicTree& tree, Program& prog);

/// World position, Jacobian (3 x nq row-major) and Jdot*qd of a contact point.
struct ContactTerms {
  V3 position;
  std::vector<GiNaC::ex> jacobian;
  V3 jdot_qd;
};
ContactTerms contact_terms(const SymbolicTree& tree, Program& prog, int contact);

/// d/dt of each trig/coordinate input: s_k -> c_k qd_k etc. Rates for the
/// chain rule through the program with respect to coordinate k.
GiNaC::exmap coordinate_rates(const SymbolicTree& tree, int k);

}  // namespace tripodyn::gen
