// Forward pass of the recursive algorithms: velocities and accelerations of
// every node frame, in local coordinates (Featherstone, RBDA ch. 5).

#include "tripodyn/gen/algorithms.hpp"
#include "tripodyn/gen/symbolic_vectors.hpp"

namespace tripodyn::gen {

using GiNaC::ex;

Motion forward_motion(const SymbolicTree& tree, Program& prog, Terms terms) {
  Motion m;
  const std::size_t n = tree.nodes.size();
  m.w.resize(n);
  m.v.resize(n);
  m.dw.resize(n);
  m.a.resize(n);
  const V3 zero{0, 0, 0};
  // The world does not move; gravity enters as an upward acceleration of the base.
  const V3 base_a = terms.gravity ? V3{-tree.gravity[0], -tree.gravity[1], -tree.gravity[2]} : zero;
  for (std::size_t i = 0; i < n; ++i) {
    const TreeNode& node = tree.nodes[i];
    const bool root = node.parent < 0;
    const auto p = static_cast<std::size_t>(node.parent);
    const V3& w = root ? zero : m.w[p];
    const V3& v = root ? zero : m.v[p];
    const V3& dw = root ? zero : m.dw[p];
    const V3& a = root ? base_a : m.a[p];
    ex rate = 0, accel = 0;  // joint rate and acceleration, sign included
    if (node.joint) {
      const auto k = static_cast<std::size_t>(node.joint->coordinate);
      if (terms.velocity) rate = node.joint->sign * tree.in.qd[k];
      if (terms.acceleration) accel = node.joint->sign * tree.in.qdd[k];
    }
    const V3 u = unit(node.axis);
    if (node.kind == Step::Kind::Rotation) {
      // w' = R^T w + u qd ; dw' = R^T dw + u qdd + (R^T w) x u qd ; v' = R^T v ; a' = R^T a
      const std::string& g = node.code_name;
      const V3 wr = named(prog, rotate_back(node, w));
      m.w[i] = named(prog, add(wr, scale(rate, u)), g, "w");
      m.dw[i] = named(prog, add(add(rotate_back(node, dw), scale(accel, u)), scale(rate, cross(wr, u))), g, "dw");
      m.v[i] = named(prog, rotate_back(node, v), g, "v");
      m.a[i] = named(prog, rotate_back(node, a), g, "a");
    } else {
      // origin moves by r = u d: v' = v + w x r + u dd ; a' = a + dw x r + w x (w x r) + 2 w x u dd + u ddd
      const V3 r = scale(node.distance, u);
      const V3 wxr = named(prog, cross(w, r));
      m.w[i] = w;
      m.dw[i] = dw;
      m.v[i] = named(prog, add(add(v, wxr), scale(rate, u)), node.code_name, "v");
      m.a[i] = named(prog, add(add(add(a, cross(dw, r)), cross(w, wxr)), add(scale(2 * rate, cross(w, u)), scale(accel, u))),
                     node.code_name, "a");
    }
  }
  return m;
}

GiNaC::exmap coordinate_rates(const SymbolicTree& tree, int k) {
  GiNaC::exmap r;
  const auto kk = static_cast<std::size_t>(k);
  r[tree.in.q[kk]] = 1;
  const int t = tree.in.trig_of_coordinate[kk];
  if (t >= 0) {
    r[tree.in.s[static_cast<std::size_t>(t)]] = tree.in.c[static_cast<std::size_t>(t)];
    r[tree.in.c[static_cast<std::size_t>(t)]] = -tree.in.s[static_cast<std::size_t>(t)];
  }
  return r;
}

}  // namespace tripodyn::gen
