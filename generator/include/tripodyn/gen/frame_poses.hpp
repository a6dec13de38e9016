#pragma once
/// @file frame_poses.hpp
/// Every frame of the model file in world coordinates, for viewers:
/// frame_transforms(t, q, k, poses) writes frame f's pose as a 3 x 4 column-major
/// block poses[12 f .. 12 f + 11] (the rotation's columns, then the origin), and
/// the header lists frame_names and frame_parents (-1: the world).

#include <ostream>
#include <vector>

#include "tripodyn/gen/model_spec.hpp"
#include "tripodyn/gen/program.hpp"
#include "tripodyn/gen/symbolic_tree.hpp"

namespace tripodyn::gen {

/// Index of each model-file frame's node in `tree` (-1: the world itself,
/// for a frame without steps placed on the world).
std::vector<int> frame_nodes(const ModelSpec& spec);

/// 12 expressions per frame of spec.frames, in order: R(:,0), R(:,1), R(:,2), origin.
std::vector<GiNaC::ex> frame_transform_outputs(const ModelSpec& spec, const SymbolicTree& tree, Program& prog);

/// The header's n_frames, frame_names, frame_parents and contact_frames.
void emit_frame_names(std::ostream& h, const ModelSpec& spec);

}  // namespace tripodyn::gen
