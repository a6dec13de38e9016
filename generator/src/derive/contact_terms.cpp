// Contact point kinematics: world position, Jacobian dp/dq and Jdot*qd.

#include "tripodyn/gen/algorithms.hpp"
#include "tripodyn/gen/symbolic_vectors.hpp"

namespace tripodyn::gen {

using GiNaC::ex;

ContactTerms contact_terms(const SymbolicTree& tree, Program& prog, int contact) {
  const TreeContact& c = tree.contacts[static_cast<std::size_t>(contact)];
  const auto nq = static_cast<std::size_t>(tree.nq());
  std::vector<int> path;  // root first
  for (int i = c.node; i >= 0; i = tree.nodes[static_cast<std::size_t>(i)].parent) path.insert(path.begin(), i);

  // World rotation (columns) and origin of each node on the path.
  std::array<V3, 3> R{unit(0), unit(1), unit(2)};
  V3 o{0, 0, 0};
  struct JointAxis {
    const TreeNode* node;
    V3 axis, origin;
  };
  std::vector<JointAxis> joints;
  for (int i : path) {
    const TreeNode& n = tree.nodes[static_cast<std::size_t>(i)];
    if (n.kind == Step::Kind::Rotation) {
      auto [a, b] = rotated_axes(n.axis);
      const V3 ca = R[a], cb = R[b];
      R[a] = named(prog, add(scale(n.cos, ca), scale(n.sin, cb)));
      R[b] = named(prog, sub(scale(n.cos, cb), scale(n.sin, ca)));
    } else {
      o = named(prog, add(o, scale(n.distance, R[static_cast<std::size_t>(n.axis)])));
    }
    if (n.joint) joints.push_back({&n, R[static_cast<std::size_t>(n.axis)], o});
  }
  ContactTerms t;
  t.position = named(prog, add(o, add(add(scale(c.point[0], R[0]), scale(c.point[1], R[1])), scale(c.point[2], R[2]))),
                     c.name, "p");
  t.jacobian.assign(3 * nq, 0);
  for (const auto& j : joints) {
    const V3 col = j.node->kind == Step::Kind::Rotation ? cross(j.axis, sub(t.position, j.origin)) : j.axis;
    const auto k = static_cast<std::size_t>(j.node->joint->coordinate);
    for (std::size_t r = 0; r < 3; ++r) t.jacobian[r * nq + k] += j.node->joint->sign * col[r];
  }
  for (auto& e : t.jacobian) e = prog.define(e);

  // Jdot qd: acceleration of the point with qdd = 0 and no gravity, to world axes.
  if (c.node < 0) {
    t.jdot_qd = {0, 0, 0};
    return t;
  }
  const Motion m = forward_motion(tree, prog, Terms{true, false, false});
  const auto i = static_cast<std::size_t>(c.node);
  const V3 wxc = named(prog, cross(m.w[i], c.point));
  const V3 local = named(prog, add(add(m.a[i], cross(m.dw[i], c.point)), cross(m.w[i], wxc)));
  t.jdot_qd = named(prog, add(add(scale(local[0], R[0]), scale(local[1], R[1])), scale(local[2], R[2])));
  return t;
}

}  // namespace tripodyn::gen
