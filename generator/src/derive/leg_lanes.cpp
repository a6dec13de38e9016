// Repeated legs of a kinematic tree (see leg_lanes.hpp).

#include "tripodyn/gen/leg_lanes.hpp"

#include <algorithm>
#include <map>
#include <set>

namespace tripodyn::gen {

using GiNaC::ex;

namespace {

bool equal(const ex& a, const ex& b) { return (a - b).expand().is_zero(); }

bool constant_rotation(const TreeNode& n) {
  if (n.kind != Step::Kind::Rotation || n.joint) return false;
  return GiNaC::is_a<GiNaC::numeric>(GiNaC::evalf(n.sin)) && GiNaC::is_a<GiNaC::numeric>(GiNaC::evalf(n.cos));
}

double value(const ex& e) { return GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(e)).to_double(); }

class LegMatcher {
 public:
  explicit LegMatcher(const SymbolicTree& tree) : tree_(tree), children_(tree.nodes.size()) {
    for (std::size_t i = 0; i < tree.nodes.size(); ++i)
      if (tree.nodes[i].parent >= 0) children_[static_cast<std::size_t>(tree.nodes[i].parent)].push_back(static_cast<int>(i));
  }
  const std::vector<int>& children(int n) const { return children_[static_cast<std::size_t>(n)]; }

  /// What hangs below a leg's mount: the mount rotation's children, or the
  /// leg's first node when its mount is implied.
  std::vector<int> below_mount(int first, bool implied) const { return implied ? std::vector<int>{first} : children(first); }

  /// The coordinates of leg `b` that correspond to leg `a`'s, in the order of
  /// a's joints, or an empty vector when the legs differ.
  std::vector<int> match(int a, bool a_implied, int b, bool b_implied) const {
    std::map<int, int> coordinates;  // a's -> b's
    std::vector<int> order;
    const auto ka = below_mount(a, a_implied), kb = below_mount(b, b_implied);
    if (ka.size() != kb.size()) return {};
    for (std::size_t i = 0; i < ka.size(); ++i)
      if (!same_subtree(ka[i], kb[i], coordinates, order)) return {};
    // one coordinate of b for each of a's, and the legs' coordinates drive no joint outside their leg
    std::set<int> targets;
    for (const auto& [ca, cb] : coordinates)
      if (!targets.insert(cb).second || !owned(ca, a) || !owned(cb, b)) return {};
    std::vector<int> mapped;
    for (int c : order) mapped.push_back(coordinates.at(c));
    return mapped;
  }
  /// a mount rotation carries no body (its bodies would be the legs' one difference)
  bool bare(int n) const {
    for (const auto& body : tree_.bodies)
      if (body.node == n) return false;
    return true;
  }

 private:
  const SymbolicTree& tree_;
  std::vector<std::vector<int>> children_;

  bool inside(int node, int root) const {
    for (int n = node; n >= 0; n = tree_.nodes[static_cast<std::size_t>(n)].parent)
      if (n == root) return true;
    return false;
  }
  bool owned(int coordinate, int root) const {
    for (std::size_t i = 0; i < tree_.nodes.size(); ++i) {
      const auto& n = tree_.nodes[i];
      if (n.joint && n.joint->coordinate == coordinate && !inside(static_cast<int>(i), root)) return false;
    }
    return true;
  }
  /// The node's placement with its coordinate's symbols replaced by common ones.
  GiNaC::exmap generic(const TreeNode& n) const {
    static const GiNaC::symbol S("leg_s"), C("leg_c"), Q("leg_q");
    GiNaC::exmap m;
    if (!n.joint) return m;
    const auto k = static_cast<std::size_t>(n.joint->coordinate);
    m[tree_.in.q[k]] = Q;
    if (const int t = tree_.in.trig_of_coordinate[k]; t >= 0) {
      m[tree_.in.s[static_cast<std::size_t>(t)]] = S;
      m[tree_.in.c[static_cast<std::size_t>(t)]] = C;
    }
    return m;
  }
  bool same_bodies(int a, int b) const {
    std::vector<const TreeBody*> ba, bb;
    for (const auto& body : tree_.bodies) {
      if (body.node == a) ba.push_back(&body);
      if (body.node == b) bb.push_back(&body);
    }
    if (ba.size() != bb.size()) return false;
    for (std::size_t i = 0; i < ba.size(); ++i) {
      if (!equal(ba[i]->mass, bb[i]->mass)) return false;
      for (std::size_t j = 0; j < 3; ++j)
        if (!equal(ba[i]->first_moment[j], bb[i]->first_moment[j])) return false;
      for (std::size_t j = 0; j < 9; ++j)
        if (!equal(ba[i]->inertia_origin[j], bb[i]->inertia_origin[j])) return false;
    }
    return true;
  }
  bool same_subtree(int a, int b, std::map<int, int>& coordinates, std::vector<int>& order) const {
    const TreeNode &x = tree_.nodes[static_cast<std::size_t>(a)], &y = tree_.nodes[static_cast<std::size_t>(b)];
    if (x.kind != y.kind || x.axis != y.axis || x.joint.has_value() != y.joint.has_value()) return false;
    if (x.joint) {
      if (x.joint->sign != y.joint->sign) return false;
      auto [it, inserted] = coordinates.emplace(x.joint->coordinate, y.joint->coordinate);
      if (!inserted) {
        if (it->second != y.joint->coordinate) return false;
      } else {
        order.push_back(x.joint->coordinate);
      }
    }
    const auto gx = generic(x), gy = generic(y);
    if (x.kind == Step::Kind::Rotation) {
      if (!equal(x.sin.subs(gx), y.sin.subs(gy)) || !equal(x.cos.subs(gx), y.cos.subs(gy))) return false;
    } else if (!equal(x.distance.subs(gx), y.distance.subs(gy))) {
      return false;
    }
    if (!same_bodies(a, b)) return false;
    const auto &ca = children(a), &cb = children(b);
    if (ca.size() != cb.size()) return false;
    for (std::size_t i = 0; i < ca.size(); ++i)
      if (!same_subtree(ca[i], cb[i], coordinates, order)) return false;
    return true;
  }
};

}  // namespace

LegLanes find_leg_lanes(const SymbolicTree& tree) {
  const LegMatcher matcher(tree);
  LegLanes best;
  for (std::size_t p = 0; p < tree.nodes.size(); ++p) {
    // every child of p may start a leg: a bare constant rotation is its mount, any other node a leg with an implied one
    const std::vector<int>& candidates = matcher.children(static_cast<int>(p));
    std::vector<bool> taken(candidates.size(), false);
    for (std::size_t i = 0; i < candidates.size(); ++i) {
      const TreeNode& first = tree.nodes[static_cast<std::size_t>(candidates[i])];
      if (taken[i] || !constant_rotation(first) || !matcher.bare(candidates[i])) continue;
      LegLanes group;
      group.axis = first.axis;
      const std::vector<int> own = matcher.match(candidates[i], false, candidates[i], false);
      if (own.empty()) continue;
      group.mounts.push_back(candidates[i]);
      group.implied.push_back(false);
      group.coordinates.push_back(own);
      for (std::size_t j = 0; j < candidates.size() && group.lanes() < 4; ++j) {
        if (taken[j] || j == i) continue;
        const TreeNode& other = tree.nodes[static_cast<std::size_t>(candidates[j])];
        const bool implied = !(constant_rotation(other) && other.axis == first.axis && matcher.bare(candidates[j]));
        std::vector<int> mapped = matcher.match(candidates[i], false, candidates[j], implied);
        if (mapped.empty()) continue;
        taken[j] = true;
        group.mounts.push_back(candidates[j]);
        group.implied.push_back(implied);
        group.coordinates.push_back(std::move(mapped));
      }
      taken[i] = true;
      if (group.lanes() > best.lanes() && group.lanes() >= 2) best = std::move(group);
    }
  }
  // the legs in the order of the tree
  std::vector<std::size_t> order(best.mounts.size());
  for (std::size_t l = 0; l < order.size(); ++l) order[l] = l;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return best.mounts[a] < best.mounts[b]; });
  LegLanes sorted;
  sorted.axis = best.axis;
  for (std::size_t l : order) {
    const int first = best.mounts[l];
    const TreeNode& node = tree.nodes[static_cast<std::size_t>(first)];
    const std::string frame = node.label.substr(0, node.label.find('.'));  // "A_mount.rz" -> "A_mount"
    sorted.frames.push_back(frame);
    sorted.mounts.push_back(first);
    sorted.implied.push_back(best.implied[l]);
    sorted.coordinates.push_back(best.coordinates[l]);
    sorted.mount_sin.emplace_back("mount_s_" + frame);
    sorted.mount_cos.emplace_back("mount_c_" + frame);
    sorted.mount_sin_value.push_back(best.implied[l] ? 0.0 : value(node.sin));
    sorted.mount_cos_value.push_back(best.implied[l] ? 1.0 : value(node.cos));
  }
  return sorted;
}

SymbolicTree with_symbolic_mounts(const SymbolicTree& tree, const LegLanes& legs) {
  SymbolicTree out = tree;
  out.nodes.clear();
  std::vector<int> moved(tree.nodes.size());  // old node -> new
  const auto parent_of = [&](int p) { return p < 0 ? p : moved[static_cast<std::size_t>(p)]; };
  for (std::size_t i = 0; i < tree.nodes.size(); ++i) {
    TreeNode n = tree.nodes[i];
    n.parent = parent_of(n.parent);
    for (int l = 0; l < legs.lanes(); ++l) {
      const auto lu = static_cast<std::size_t>(l);
      if (legs.mounts[lu] != static_cast<int>(i)) continue;
      if (legs.implied[lu]) {  // the identity rotation, as a node of its own, before the leg
        TreeNode mount;
        mount.parent = n.parent;
        mount.kind = Step::Kind::Rotation;
        mount.axis = legs.axis;
        const std::string& frame = legs.frames[lu];
        mount.label = frame + ".r" + "xyz"[legs.axis];
        mount.code_name = frame + "_r" + "xyz"[legs.axis];
        mount.comment = mount.code_name + " (identity: its leg's mount angle is 0)";
        mount.sin = legs.mount_sin[lu];
        mount.cos = legs.mount_cos[lu];
        out.nodes.push_back(mount);
        n.parent = static_cast<int>(out.nodes.size()) - 1;
      } else {
        n.sin = legs.mount_sin[lu];
        n.cos = legs.mount_cos[lu];
      }
    }
    out.nodes.push_back(n);
    moved[i] = static_cast<int>(out.nodes.size()) - 1;
  }
  for (auto& b : out.bodies) b.node = parent_of(b.node);  // -1: a body or contact of the world
  for (auto& c : out.contacts) c.node = parent_of(c.node);
  return out;
}

}  // namespace tripodyn::gen
