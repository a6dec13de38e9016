#pragma once
/// @file urdf_export.hpp
/// A parsed model -> URDF, so that a tripodyn model opens in any URDF tool
/// (docs/model-format.md, "From and to URDF").
///
/// Every parameter takes its default value (URDF has numbers only). Each
/// frame becomes a link of its name; each step driven by a coordinate a
/// joint named after the coordinate (continuous for a rotation, prismatic for
/// a translation), whose origin holds the constant steps before it; a frame
/// with several coordinate steps (a floating base) gets massless links in
/// between ("<frame>_<coordinate>"). Movable joints are written in the
/// order of q, so that importing the file again gives the same coordinates.
/// A body becomes its frame's <inertial> (or a link "<frame>_<body>" of its
/// own when a frame has several); a contact a massless link
/// "<frame>_contact_<name>". A coordinate driving more than one step (a
/// mimic joint in URDF terms) is an error.

#include <optional>
#include <string>

#include "tripodyn/gen/diagnostics.hpp"
#include "tripodyn/gen/model_spec.hpp"

namespace tripodyn::gen {

struct UrdfExportResult {
  std::optional<std::string> urdf;  ///< set if and only if diagnostics is empty
  Diagnostics diagnostics;
};

UrdfExportResult export_urdf(const ModelSpec& spec);

}  // namespace tripodyn::gen
