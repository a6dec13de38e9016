#pragma once
/// @file urdf_import.hpp
/// URDF -> a model file in tripodyn's YAML format (docs/model-format.md,
/// "From and to URDF").
///
/// Each link a movable joint carries becomes a frame named after it, placed
/// by `steps`: the origins of the fixed joints between it and the link
/// above that moves, its joint's origin (Tx Ty Tz Rz(yaw) Ry(pitch)
/// Rx(roll), the angles as written), then the joint's motion about or along
/// its axis (an axis other than x, y, z is turned onto z and back). Each
/// revolute, continuous or prismatic joint is a coordinate, in the order of
/// the file; a mimic joint moves with the coordinate of the joint it mimics.
/// Links on fixed joints are merged into one body with the link carrying
/// them. Every error names the URDF's line and column.

#include <optional>
#include <string>
#include <vector>

#include "tripodyn/gen/diagnostics.hpp"

namespace tripodyn::gen {

struct UrdfImportOptions {
  /// Give the root link a 6-DOF floating placement (coordinates
  /// <root>_x, _y, _z, _yaw, _pitch, _roll; R = Rz Ry Rx) instead of fixing it to the world.
  bool floating_base = false;
  /// Gravity, along -z of the world, unless the file has a <tripodyn gravity="x y z"/> (as --to-urdf writes).
  double gravity = 9.81;
  /// Refuse a link whose inertia no rigid body has (not positive definite,
  /// or beyond the triangle inequality) instead of warning and using it.
  bool strict = false;
  /// The model file's `functions` list (empty: the key is left out, every function is generated).
  std::vector<std::string> functions;
};

struct UrdfImportResult {
  std::optional<std::string> yaml;  ///< set if and only if diagnostics is empty
  Diagnostics diagnostics;          ///< errors
  Diagnostics warnings;             ///< one per link whose inertia is used although no rigid body has it
};

/// Reads a URDF file and writes the model file's text. `display_name` is
/// used in diagnostics and the model's description (defaults to `path`).
UrdfImportResult import_urdf_file(const std::string& path, const UrdfImportOptions& options = {},
                                  const std::string& display_name = "");

/// The same on the text of a URDF file; `display_name` is the file name in diagnostics.
UrdfImportResult import_urdf_text(const std::string& text, const UrdfImportOptions& options, const std::string& display_name);

}  // namespace tripodyn::gen
