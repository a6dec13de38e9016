#pragma once
/// @file symbolic_vectors.hpp
/// 3-vector algebra on GiNaC expressions, every result component named in
/// the program as it is formed, and the elementary rotations of a tree node.

#include "tripodyn/gen/program.hpp"
#include "tripodyn/gen/symbolic_tree.hpp"

namespace tripodyn::gen {

/// Each component a temporary; with a group ("A_thigh") and a quantity ("w"),
/// labelled A_thigh_w_x, A_thigh_w_y, A_thigh_w_z for the emitted code.
inline V3 named(Program& p, const V3& v, const std::string& group = {}, const std::string& quantity = {}) {
  if (group.empty()) return {p.define(v[0]), p.define(v[1]), p.define(v[2])};
  const std::string base = group + "_" + quantity + "_";
  return {p.define(v[0], {group, base + "x"}), p.define(v[1], {group, base + "y"}), p.define(v[2], {group, base + "z"})};
}
inline V3 add(const V3& a, const V3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline V3 sub(const V3& a, const V3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline V3 scale(const GiNaC::ex& k, const V3& a) { return {k * a[0], k * a[1], k * a[2]}; }
inline V3 cross(const V3& a, const V3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline GiNaC::ex dot(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline V3 unit(int axis) {
  V3 u{0, 0, 0};
  u[static_cast<std::size_t>(axis)] = 1;
  return u;
}
inline V3 mat_vec(const M3& m, const V3& v) {
  return {m[0] * v[0] + m[1] * v[1] + m[2] * v[2], m[3] * v[0] + m[4] * v[1] + m[5] * v[2],
          m[6] * v[0] + m[7] * v[1] + m[8] * v[2]};
}

/// The two axes a rotation about `axis` mixes, in right-handed order.
inline std::pair<std::size_t, std::size_t> rotated_axes(int axis) {
  return axis == 0 ? std::pair<std::size_t, std::size_t>{1, 2}
                   : axis == 1 ? std::pair<std::size_t, std::size_t>{2, 0} : std::pair<std::size_t, std::size_t>{0, 1};
}

/// R v for the node's rotation (child-frame vector to parent frame).
inline V3 rotate(const TreeNode& n, const V3& v) {
  auto [i, j] = rotated_axes(n.axis);
  V3 r = v;
  r[i] = n.cos * v[i] - n.sin * v[j];
  r[j] = n.sin * v[i] + n.cos * v[j];
  return r;
}
/// R^T v (parent-frame vector to child frame).
inline V3 rotate_back(const TreeNode& n, const V3& v) {
  auto [i, j] = rotated_axes(n.axis);
  V3 r = v;
  r[i] = n.cos * v[i] + n.sin * v[j];
  r[j] = -n.sin * v[i] + n.cos * v[j];
  return r;
}

}  // namespace tripodyn::gen
