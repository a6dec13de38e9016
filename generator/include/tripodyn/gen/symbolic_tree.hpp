#pragma once
/// @file symbolic_tree.hpp
/// The kinematic tree the algorithms walk: every frame placement split into
/// elementary steps (rotation about / translation along one axis), joints
/// marked, sines and cosines of joint angles written with one symbol pair
/// (s_k, c_k) per revolute coordinate so that everything stays polynomial.

#include <ginac/ginac.h>

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "tripodyn/gen/model_spec.hpp"

namespace tripodyn::gen {

using V3 = std::array<GiNaC::ex, 3>;
using M3 = std::array<GiNaC::ex, 9>;  ///< row-major

struct TreeJoint {
  int coordinate = -1;
  int sign = 1;  ///< the step amount is sign * q + offset
};

/// One elementary step. Frame of a node = frame of its parent moved by it.
struct TreeNode {
  int parent = -1;  ///< -1: the world
  Step::Kind kind = Step::Kind::Rotation;
  int axis = 2;
  std::optional<TreeJoint> joint;
  GiNaC::ex sin, cos;  ///< rotations: sine and cosine of the angle
  GiNaC::ex distance;  ///< translations: the distance
  std::string label;   ///< "frame.step" for comments and errors
  /// Name in the emitted code: the frame's name for its last step (the
  /// frame itself), frame_step ("A_hip_rx") for the steps before it.
  std::string code_name;
  std::string comment;  ///< "A_thigh (q8, leg A hip pitch)" for the emitted code
};

struct TreeBody {
  std::string name;
  int node = -1;
  GiNaC::ex mass;
  V3 first_moment;  ///< h = m c about the node origin
  M3 inertia_origin;  ///< rotational inertia about the node origin
  V3 com;
  M3 inertia_com;
};

struct TreeContact {
  std::string name;
  int node = -1;
  V3 point;
};

/// The symbols a generated function reads.
struct Inputs {
  std::vector<GiNaC::symbol> q, qd, qdd;
  std::vector<GiNaC::symbol> s, c;      ///< per revolute coordinate, trig order
  std::vector<int> trig_of_coordinate;  ///< coordinate -> index in s/c, or -1
  std::vector<GiNaC::symbol> params;    ///< runtime parameters
};

struct SymbolicTree {
  std::vector<TreeNode> nodes;  ///< every parent before its children
  std::vector<TreeBody> bodies;
  std::vector<TreeContact> contacts;
  V3 gravity;
  Inputs in;
  std::vector<int> coordinate_parent;  ///< nearest ancestor coordinate, -1 at the root
  bool has_tree_parents = true;        ///< coordinate_parent[k] < k for all k, consistent
  int nq() const { return static_cast<int>(in.q.size()); }
};

SymbolicTree build_tree(const ModelSpec& spec);

}  // namespace tripodyn::gen
