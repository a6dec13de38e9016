#pragma once
// Inertials of URDF links moved into the axes of the link that carries them
// and merged into one body (the parallel-axis theorem): see urdf_inertia.cpp.

#include <array>
#include <vector>

#include "urdf_reader.hpp"

namespace tripodyn::gen::urdf_detail {

using Mat3 = std::array<double, 9>;  ///< row-major
using Vec3 = std::array<double, 3>;

/// A body in the axes of its host link: mass, centre of mass, tensor about it.
struct PlacedInertial {
  double mass = 0;
  Vec3 com{};
  Mat3 inertia{};
};

/// R = Rz(yaw) Ry(pitch) Rx(roll), rpy = (roll, pitch, yaw), as URDF defines it.
Mat3 rotation_from_rpy(const Vec3& rpy);

/// The link's inertial in its host's axes: `chain` the fixed joints' origins
/// from the host down to the link (empty: the link is its own host).
PlacedInertial place_inertial(const Inertial& in, const std::vector<const Origin*>& chain);

/// One body of several in the same axes: the masses added, the centre of
/// mass their mean, each tensor moved to it (I + m (|d|² 1 - d dᵀ)) and added.
/// One part is returned as it is.
PlacedInertial merge_inertials(const std::vector<PlacedInertial>& parts);

}  // namespace tripodyn::gen::urdf_detail
