// Kinetic and potential energy from the recursions' frame quantities.

#include "tripodyn/gen/algorithms.hpp"
#include "tripodyn/gen/symbolic_vectors.hpp"

namespace tripodyn::gen {

using GiNaC::ex;

ex kinetic_energy(const SymbolicTree& tree, Program& prog) {
  const Motion m = forward_motion(tree, prog, Terms{true, false, false});
  ex K = 0;
  for (const auto& b : tree.bodies) {
    if (b.node < 0) continue;
    const auto i = static_cast<std::size_t>(b.node);
    const V3 &w = m.w[i], &v = m.v[i];
    // K = 1/2 m v.v + v.(w x h) + 1/2 w.(I w), with v the velocity of the frame origin
    const V3 Iw = named(prog, mat_vec(b.inertia_origin, w));
    K += prog.define(b.mass * dot(v, v) / 2 + dot(v, cross(w, b.first_moment)) + dot(w, Iw) / 2);
  }
  return prog.define(K);
}

ex potential_energy(const SymbolicTree& tree, Program& prog) {
  // gamma_i: gravity in node i's axes; height_i = -gravity . origin_i
  const std::size_t n = tree.nodes.size();
  std::vector<V3> gamma(n);
  std::vector<ex> height(n);
  for (std::size_t i = 0; i < n; ++i) {
    const TreeNode& node = tree.nodes[i];
    const V3 g = node.parent < 0 ? tree.gravity : gamma[static_cast<std::size_t>(node.parent)];
    const ex h = node.parent < 0 ? ex(0) : height[static_cast<std::size_t>(node.parent)];
    if (node.kind == Step::Kind::Rotation) {
      gamma[i] = named(prog, rotate_back(node, g));
      height[i] = h;
    } else {
      gamma[i] = g;
      height[i] = prog.define(h - g[static_cast<std::size_t>(node.axis)] * node.distance);
    }
  }
  ex P = 0;
  for (const auto& b : tree.bodies) {
    if (b.node < 0) {
      P += -dot(tree.gravity, b.first_moment);
      continue;
    }
    const auto i = static_cast<std::size_t>(b.node);
    P += prog.define(b.mass * height[i] - dot(gamma[i], b.first_moment));
  }
  return prog.define(P);
}

}  // namespace tripodyn::gen
