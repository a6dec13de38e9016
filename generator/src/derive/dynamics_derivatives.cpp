// Derivatives of the dynamics by forward-mode differentiation through the
// program that computed them (Program::derivative, as coriolis_matrix.cpp
// differentiates D): d tau / dq and d tau / dqd of the recursive
// Newton-Euler tau(q, qd, qdd), and dg/dq. Direction i of dq moves q_i and,
// through the chain rule, s_i -> c_i, c_i -> -s_i; dqd moves qd_i alone.
// d tau / dqdd = D is not repeated.

#include "tripodyn/gen/algorithms.hpp"

namespace tripodyn::gen {

using GiNaC::ex;

namespace {

/// Row-major nq x nq: entry (r, i) = d outputs[r] / d(direction i).
std::vector<ex> jacobian(Program& prog, const std::vector<ex>& outputs, const std::string& key_prefix,
                         const std::vector<GiNaC::exmap>& rates) {
  const std::size_t rows = outputs.size(), cols = rates.size();
  std::vector<ex> J(rows * cols, 0);
  for (std::size_t i = 0; i < cols; ++i) {
    const std::string key = key_prefix + std::to_string(i);
    for (std::size_t r = 0; r < rows; ++r) J[r * cols + i] = prog.define(prog.derivative(outputs[r], key, rates[i]));
  }
  return J;
}

std::vector<GiNaC::exmap> position_rates(const SymbolicTree& tree) {
  std::vector<GiNaC::exmap> rates;
  for (int i = 0; i < tree.nq(); ++i) rates.push_back(coordinate_rates(tree, i));
  return rates;
}

}  // namespace

InverseDynamicsDerivatives inverse_dynamics_derivatives(const SymbolicTree& tree, Program& prog,
                                                         const std::vector<ex>& tau) {
  std::vector<GiNaC::exmap> velocity_rates;
  for (const auto& qd : tree.in.qd) velocity_rates.push_back(GiNaC::exmap{{qd, 1}});
  // "q<i>": the keys coriolis_matrix uses, so the derivatives of shared kinematics are formed once
  return {jacobian(prog, tau, "q", position_rates(tree)), jacobian(prog, tau, "qd", velocity_rates)};
}

std::vector<ex> gravity_derivative(const SymbolicTree& tree, Program& prog, const std::vector<ex>& g) {
  return jacobian(prog, g, "q", position_rates(tree));
}

}  // namespace tripodyn::gen
