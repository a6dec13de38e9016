// ModelSpec -> SymbolicTree: frames become chains of elementary steps.

#include "tripodyn/gen/symbolic_tree.hpp"

#include <set>

namespace tripodyn::gen {

using GiNaC::ex;

namespace {

// The tree's inputs: q, qd, qdd, the runtime parameters, and one sin/cos
// symbol pair per coordinate that turns a rotation, in coordinate order.
void add_inputs(const ModelSpec& spec, SymbolicTree& tree) {
  const int nq = static_cast<int>(spec.q.size());
  tree.in.q = spec.q;
  tree.in.trig_of_coordinate.assign(static_cast<std::size_t>(nq), -1);
  for (const auto& c : spec.coordinates) {
    tree.in.qd.emplace_back("qd_" + c.name);
    tree.in.qdd.emplace_back("qdd_" + c.name);
  }
  for (const auto& p : spec.parameters)
    if (p.runtime) tree.in.params.push_back(p.symbol);
  std::vector<bool> revolute(static_cast<std::size_t>(nq), false);
  for (const auto& f : spec.frames)
    for (const auto& s : f.steps)
      for (int k = 0; k < nq; ++k)
        if (s.kind == Step::Kind::Rotation && s.amount.has(spec.q[static_cast<std::size_t>(k)]))
          revolute[static_cast<std::size_t>(k)] = true;
  for (int k = 0; k < nq; ++k) {
    if (!revolute[static_cast<std::size_t>(k)]) continue;
    tree.in.trig_of_coordinate[static_cast<std::size_t>(k)] = static_cast<int>(tree.in.s.size());
    tree.in.s.emplace_back("s_" + spec.coordinates[static_cast<std::size_t>(k)].name);
    tree.in.c.emplace_back("c_" + spec.coordinates[static_cast<std::size_t>(k)].name);
  }
}

// The node of frame f's step si, below node `parent`: its joint (a step
// sign q + offset), its sine and cosine or distance, its names.
TreeNode step_node(const ModelSpec& spec, const SymbolicTree& tree, const Frame& f, std::size_t si, int parent) {
  const int nq = static_cast<int>(spec.q.size());
  const Step& s = f.steps[si];
  TreeNode n;
  n.parent = parent;
  n.kind = s.kind;
  n.axis = s.axis;
  n.label = f.name + "." + (s.kind == Step::Kind::Rotation ? "r" : "t") + "xyz"[s.axis];
  ex offset = s.amount;
  for (int k = 0; k < nq; ++k) {
    const auto& q = spec.q[static_cast<std::size_t>(k)];
    if (!s.amount.has(q)) continue;
    const ex e = s.amount.expand();
    const int sign = e.coeff(q, 1) == 1 ? 1 : -1;
    n.joint = TreeJoint{k, sign};
    offset = (e - sign * q).expand();
  }
  if (s.kind == Step::Kind::Rotation) {
    if (n.joint) {
      const int ti = tree.in.trig_of_coordinate[static_cast<std::size_t>(n.joint->coordinate)];
      const ex sq = tree.in.s[static_cast<std::size_t>(ti)], cq = tree.in.c[static_cast<std::size_t>(ti)];
      const int sg = n.joint->sign;
      // sin(sg q + o) = sg s cos o + c sin o ; cos(sg q + o) = c cos o - sg s sin o
      n.sin = sg * sq * GiNaC::cos(offset) + cq * GiNaC::sin(offset);
      n.cos = cq * GiNaC::cos(offset) - sg * sq * GiNaC::sin(offset);
    } else {
      n.sin = GiNaC::sin(s.amount);
      n.cos = GiNaC::cos(s.amount);
    }
  } else {
    n.distance = s.amount;
  }
  const bool last = si + 1 == f.steps.size();
  n.code_name = last ? f.name : f.name + "_" + std::string(1, s.kind == Step::Kind::Rotation ? 'r' : 't') + "xyz"[s.axis];
  n.comment = n.code_name;
  if (n.joint) {
    const auto& c = spec.coordinates[static_cast<std::size_t>(n.joint->coordinate)];
    n.comment += " (" + c.name + (c.doc.empty() ? "" : ", " + c.doc) + ")";
  }
  return n;
}

// A body on tree node `node`: its first moment and its inertia about the node's origin.
TreeBody tree_body(const Body& b, int node) {
  TreeBody tb;
  tb.name = b.name;
  tb.node = node;
  tb.mass = b.mass;
  tb.com = {b.com[0], b.com[1], b.com[2]};
  tb.inertia_com = b.inertia;
  const ex cc = b.com[0] * b.com[0] + b.com[1] * b.com[1] + b.com[2] * b.com[2];
  for (int i = 0; i < 3; ++i) {
    tb.first_moment[static_cast<std::size_t>(i)] = b.mass * b.com[static_cast<std::size_t>(i)];
    for (int j = 0; j < 3; ++j) {
      // parallel axis: I_O = I_c + m (|c|^2 1 - c c^T)
      const ex delta = (i == j) ? cc : ex(0);
      tb.inertia_origin[static_cast<std::size_t>(3 * i + j)] =
          (b.inertia[static_cast<std::size_t>(3 * i + j)] +
           b.mass * (delta - b.com[static_cast<std::size_t>(i)] * b.com[static_cast<std::size_t>(j)]))
              .expand();
    }
  }
  return tb;
}

// Coordinate tree: the nearest joint above each joint.
void find_coordinate_parents(SymbolicTree& tree, int nq) {
  tree.coordinate_parent.assign(static_cast<std::size_t>(nq), -2);
  for (std::size_t i = 0; i < tree.nodes.size(); ++i) {
    const auto& n = tree.nodes[i];
    if (!n.joint) continue;
    int up = n.parent, pc = -1;
    while (up >= 0) {
      if (tree.nodes[static_cast<std::size_t>(up)].joint) {
        pc = tree.nodes[static_cast<std::size_t>(up)].joint->coordinate;
        break;
      }
      up = tree.nodes[static_cast<std::size_t>(up)].parent;
    }
    int& slot = tree.coordinate_parent[static_cast<std::size_t>(n.joint->coordinate)];
    if (slot != -2 && slot != pc) tree.has_tree_parents = false;
    slot = pc;
    if (pc >= n.joint->coordinate) tree.has_tree_parents = false;
  }
}

}  // namespace

SymbolicTree build_tree(const ModelSpec& spec) {
  SymbolicTree tree;
  add_inputs(spec, tree);
  tree.gravity = spec.gravity;
  std::map<std::string, int> frame_node{{"world", -1}};
  for (const auto& f : spec.frames) {
    int parent = frame_node.at(f.parent);
    for (std::size_t si = 0; si < f.steps.size(); ++si) {
      tree.nodes.push_back(step_node(spec, tree, f, si, parent));
      parent = static_cast<int>(tree.nodes.size()) - 1;
    }
    frame_node[f.name] = parent;
  }
  for (const auto& b : spec.bodies) tree.bodies.push_back(tree_body(b, frame_node.at(b.frame)));
  for (const auto& c : spec.contacts) tree.contacts.push_back({c.name, frame_node.at(c.frame), {c.point[0], c.point[1], c.point[2]}});
  find_coordinate_parents(tree, static_cast<int>(spec.q.size()));
  return tree;
}

}  // namespace tripodyn::gen
