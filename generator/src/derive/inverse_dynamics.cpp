// Symbolic recursive Newton-Euler (RBDA table 5.1, in 3-vector form):
// forward pass for motion, body forces, backward pass accumulating forces
// to the root; each joint's torque is its axis dotted with the moment
// (revolute) or force (prismatic) it transmits.

#include "tripodyn/gen/algorithms.hpp"
#include "tripodyn/gen/symbolic_vectors.hpp"

namespace tripodyn::gen {

using GiNaC::ex;

std::vector<ex> inverse_dynamics(const SymbolicTree& tree, Program& prog, Terms terms) {
  const Motion m = forward_motion(tree, prog, terms);
  const std::size_t n = tree.nodes.size();
  std::vector<V3> f(n, V3{0, 0, 0}), tq(n, V3{0, 0, 0});  // force and moment about the node origin
  for (const auto& b : tree.bodies) {
    if (b.node < 0) continue;  // a body on the world never moves
    const auto i = static_cast<std::size_t>(b.node);
    const V3 &w = m.w[i], &dw = m.dw[i], &a = m.a[i], &h = b.first_moment;
    // f = m a + dw x h + w x (w x h) ; n = I dw + w x (I w) + h x a
    const V3 wxh = named(prog, cross(w, h));
    const V3 Iw = named(prog, mat_vec(b.inertia_origin, w));
    const std::string& g = tree.nodes[i].code_name;
    f[i] = named(prog, add(f[i], add(add(scale(b.mass, a), cross(dw, h)), cross(w, wxh))), g, "f");
    tq[i] = named(prog, add(tq[i], add(add(mat_vec(b.inertia_origin, dw), cross(w, Iw)), cross(h, a))), g, "n");
  }
  std::vector<ex> tau(static_cast<std::size_t>(tree.nq()), 0);
  for (std::size_t i = n; i-- > 0;) {
    const TreeNode& node = tree.nodes[i];
    if (node.joint) {
      const V3& transmitted = node.kind == Step::Kind::Rotation ? tq[i] : f[i];
      tau[static_cast<std::size_t>(node.joint->coordinate)] += node.joint->sign * transmitted[static_cast<std::size_t>(node.axis)];
    }
    if (node.parent < 0) continue;
    const auto p = static_cast<std::size_t>(node.parent);
    const std::string& g = tree.nodes[p].code_name;
    if (node.kind == Step::Kind::Rotation) {
      f[p] = named(prog, add(f[p], rotate(node, f[i])), g, "f");
      tq[p] = named(prog, add(tq[p], rotate(node, tq[i])), g, "n");
    } else {
      const V3 r = scale(node.distance, unit(node.axis));
      f[p] = named(prog, add(f[p], f[i]), g, "f");
      tq[p] = named(prog, add(tq[p], add(tq[i], cross(r, f[i]))), g, "n");
    }
  }
  for (auto& t : tau) t = prog.define(t);
  return tau;
}

}  // namespace tripodyn::gen
