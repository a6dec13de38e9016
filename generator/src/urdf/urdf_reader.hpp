#pragma once
// What the URDF importer reads from a file, before it becomes a model:
//   urdf_xml_scan.cpp  the XML's structure checked before TinyXML builds a
//                      tree of it (nesting, element count, one root,
//                      entities), so no input makes the parser recurse
//                      without bound or allocate without bound
//   urdf_read.cpp      the robot's links and joints, every number read
//                      from its attribute text (finite, in range, complete)
//                      with the line and column of the element
//   urdf_import.cpp    the tree made a model file (fixed links merged)

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "tripodyn/gen/diagnostics.hpp"

namespace tripodyn::gen::urdf_detail {

inline constexpr std::size_t kMaxUrdfBytes = 8 << 20;       ///< 8 MiB: a URDF of thousands of links
inline constexpr std::size_t kMaxXmlDepth = 32;             ///< nested elements (a URDF needs 4)
inline constexpr std::size_t kMaxXmlElements = 100000;      ///< elements in the file

struct Place {
  int line = 0, column = 0;
};

/// A URDF <origin>: R = Rz(yaw) Ry(pitch) Rx(roll) from rpy = (roll, pitch, yaw), then xyz.
struct Origin {
  std::array<double, 3> xyz{};
  std::array<double, 3> rpy{};
};

struct Inertial {
  double mass = 0;
  Origin origin;
  std::array<double, 9> inertia{};  ///< about the centre of mass, in the origin's axes, row-major
  Place where;                      ///< the <inertial> element
};

struct Link {
  std::string name;
  std::optional<Inertial> inertial;
  Place where;
};

struct Mimic {
  std::string joint;
  double multiplier = 1, offset = 0;
  Place where;
};

struct Joint {
  std::string name, type, parent, child;
  Origin origin;
  std::array<double, 3> axis{1, 0, 0};  ///< unit length
  std::optional<Mimic> mimic;           ///< only for a movable joint (a fixed joint's is ignored)
  Place where;
};

struct Robot {
  std::string name;
  std::vector<Link> links;    ///< in the order of the file
  std::vector<Joint> joints;  ///< in the order of the file
  std::optional<std::array<double, 3>> gravity;  ///< <tripodyn gravity="x y z"/>, as --to-urdf writes it
  Place root_where;
};

/// The first structural problem of `text` as XML (or nullopt): nesting
/// deeper than kMaxXmlDepth, more than kMaxXmlElements elements, a second
/// root element, an entity other than the five of XML and character
/// references, an unclosed comment, CDATA section or tag.
std::optional<Diagnostic> xml_structure_problem(const std::string& text, const std::string& file);

/// The robot of a URDF text whose structure passed xml_structure_problem().
/// Appends every error to `diags` (nullopt if there is one) and every
/// warning to `warnings`.
std::optional<Robot> read_urdf_robot(const std::string& text, const std::string& file, Diagnostics& diags);

}  // namespace tripodyn::gen::urdf_detail
