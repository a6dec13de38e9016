#pragma once
/// @file urdf_import.hpp
/// URDF (read by urdfdom) -> a model file in tripodyn's YAML format
/// (docs/model-format.md, "From and to URDF").
///
/// Each URDF link becomes a frame named after it, placed by `steps`: the
/// joint origin (Tx Ty Tz Rz(yaw) Ry(pitch) Rx(roll)), then the joint's
/// motion about or along its axis (an axis other than x, y, z is turned onto
/// z and back). Each revolute, continuous or prismatic joint is a
/// coordinate, in the order of the file; fixed joints add no coordinate.
/// Each link's inertial becomes a body (its origin's offset and rotation
/// applied: com and the full tensor in the link's axes). Mimic joints,
/// planar and floating joints and kinematic loops are errors with the
/// URDF line.

#include <optional>
#include <string>

#include "tripodyn/gen/diagnostics.hpp"

namespace tripodyn::gen {

struct UrdfImportOptions {
  /// Give the root link a 6-DOF floating placement (coordinates
  /// <root>_x, _y, _z, _yaw, _pitch, _roll; R = Rz Ry Rx) instead of fixing it to the world.
  bool floating_base = false;
  /// Gravity, along -z of the world (URDF does not say).
  double gravity = 9.81;
};

struct UrdfImportResult {
  std::optional<std::string> yaml;  ///< set if and only if diagnostics is empty
  Diagnostics diagnostics;
};

/// Reads a URDF file and writes the model file's text. `display_name` is
/// used in diagnostics and the model's description (defaults to `path`).
UrdfImportResult import_urdf_file(const std::string& path, const UrdfImportOptions& options = {},
                                  const std::string& display_name = "");

}  // namespace tripodyn::gen
