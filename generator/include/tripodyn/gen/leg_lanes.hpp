#pragma once
/// @file leg_lanes.hpp
/// Repeated legs: branches of the tree that hang from one node and are the
/// same chain of links after a constant rotation (tripod15's three legs,
/// placed at 2 pi / 3, -2 pi / 3 and 0 on the platform). The emitter computes
/// such legs once, leg l in lane l of one vector (docs/legs-as-lanes.md).
///
/// For that, the functions are derived a second time on a copy of the tree
/// whose mount rotations have symbols for their sine and cosine: the legs'
/// expressions are then the same up to a renaming of their inputs (leg A's
/// q7 is leg B's q10), which the expression graph turns into lanes.

#include <ginac/ginac.h>

#include <string>
#include <vector>

#include "tripodyn/gen/symbolic_tree.hpp"

namespace tripodyn::gen {

struct LegLanes {
  /// Each leg's first node in the tree, one leg per lane: its mount rotation,
  /// or, for a leg mounted without one (tripod15's leg C, at angle 0, whose
  /// zero rotation the model reader drops), the first node after the mount.
  std::vector<int> mounts;
  std::vector<bool> implied;  ///< the leg's mount rotation is the identity, not a node
  int axis = 2;               ///< of the mount rotations
  std::vector<std::string> frames;  ///< the frame of each leg's first node ("A_mount")
  /// coordinates[l][j]: the j-th coordinate of leg l (the same joint in every leg).
  std::vector<std::vector<int>> coordinates;
  /// The mount rotations' sine and cosine as symbols, per lane, and their values.
  std::vector<GiNaC::symbol> mount_sin, mount_cos;
  std::vector<double> mount_sin_value, mount_cos_value;
  int lanes() const { return static_cast<int>(mounts.size()); }
  bool empty() const { return mounts.size() < 2; }
};

/// The largest set (2 to 4) of repeated legs of `tree`, or an empty LegLanes.
/// Legs match when, below the mount rotation, they have the same steps (kind,
/// axis, joint sign, equal constants and offsets), bodies of equal mass, first
/// moment and inertia, and coordinates of their own (driving no joint outside
/// the leg).
LegLanes find_leg_lanes(const SymbolicTree& tree);

/// `tree` with the mounts of `legs` turned by the symbols legs.mount_sin/cos
/// (an implied mount becomes a rotation node of its own).
SymbolicTree with_symbolic_mounts(const SymbolicTree& tree, const LegLanes& legs);

}  // namespace tripodyn::gen
