// World pose of every frame of the model file: the product of its steps from the root.

#include "tripodyn/gen/frame_poses.hpp"

#include <map>

#include "tripodyn/gen/symbolic_vectors.hpp"

namespace tripodyn::gen {

std::vector<int> frame_nodes(const ModelSpec& spec) {
  // The same walk as build_tree: each frame's steps follow its parent's, in file order.
  std::map<std::string, int> node{{"world", -1}};
  std::vector<int> out;
  int next = 0;
  for (const auto& f : spec.frames) {
    int last = node.at(f.parent);
    if (!f.steps.empty()) {
      next += static_cast<int>(f.steps.size());
      last = next - 1;
    }
    node[f.name] = last;
    out.push_back(last);
  }
  return out;
}

std::vector<GiNaC::ex> frame_transform_outputs(const ModelSpec& spec, const SymbolicTree& tree, Program& prog) {
  struct Pose {
    std::array<V3, 3> R;  // columns: the node's axes in world coordinates
    V3 o;
  };
  const Pose world{{unit(0), unit(1), unit(2)}, {0, 0, 0}};
  std::vector<Pose> pose(tree.nodes.size());
  for (std::size_t i = 0; i < tree.nodes.size(); ++i) {
    const TreeNode& n = tree.nodes[i];
    Pose p = n.parent < 0 ? world : pose[static_cast<std::size_t>(n.parent)];
    if (n.kind == Step::Kind::Rotation) {
      auto [a, b] = rotated_axes(n.axis);
      const V3 ca = p.R[a], cb = p.R[b];
      p.R[a] = named(prog, add(scale(n.cos, ca), scale(n.sin, cb)));
      p.R[b] = named(prog, sub(scale(n.cos, cb), scale(n.sin, ca)));
    } else {
      p.o = named(prog, add(p.o, scale(n.distance, p.R[static_cast<std::size_t>(n.axis)])));
    }
    pose[i] = p;
  }
  std::vector<GiNaC::ex> out;
  for (int node : frame_nodes(spec)) {
    const Pose& p = node < 0 ? world : pose[static_cast<std::size_t>(node)];
    for (const V3& column : {p.R[0], p.R[1], p.R[2], p.o})
      for (const auto& e : column) out.push_back(e);
  }
  return out;
}

}  // namespace tripodyn::gen
