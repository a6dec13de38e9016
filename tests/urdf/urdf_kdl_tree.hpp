#pragma once
// An Orocos KDL tree from urdfdom's reading of a URDF file, written here as
// kdl_parser (not in Debian) does it, sharing nothing with tripodyn-gen's
// importer: each link a segment whose joint is the URDF joint (origin, axis)
// and whose inertia is the URDF inertial (its origin's offset and rotation
// applied). Movable joints are named "q<k>" (k from 1) in the order of
// `joint_order`, the tripodyn coordinate order; with `floating_base` the
// root link hangs from "world" through six joints q1..q6 = Tx Ty Tz Rz Ry Rx
// (tripodyn's `floating`), and the URDF joints come after.

#include <catch2/catch.hpp>

#include <kdl/tree.hpp>
#include <urdf_parser/urdf_parser.h>

#include <map>
#include <string>
#include <vector>

namespace tripodyn::test {

inline KDL::Frame to_kdl(const urdf::Pose& p) {
  return KDL::Frame(KDL::Rotation::Quaternion(p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w),
                    KDL::Vector(p.position.x, p.position.y, p.position.z));
}

inline KDL::RigidBodyInertia to_kdl(const urdf::InertialSharedPtr& i) {
  if (!i) return KDL::RigidBodyInertia::Zero();
  const KDL::Frame origin = to_kdl(i->origin);
  const KDL::RotationalInertia in_own_axes(i->ixx, i->iyy, i->izz, i->ixy, i->ixz, i->iyz);
  const KDL::RotationalInertia in_link_axes = (origin.M * KDL::RigidBodyInertia(0, KDL::Vector::Zero(), in_own_axes)).getRotationalInertia();
  return KDL::RigidBodyInertia(i->mass, origin.p, in_link_axes);
}

struct UrdfKdlTree {
  KDL::Tree tree{"world"};
  urdf::ModelInterfaceSharedPtr urdf;
  int movable = 0;

  UrdfKdlTree(const std::string& file, const std::vector<std::string>& joint_order, bool floating_base) {
    urdf = urdf::parseURDFFile(file);
    REQUIRE(urdf);
    for (std::size_t k = 0; k < joint_order.size(); ++k) number_[joint_order[k]] = static_cast<int>(k) + 1 + (floating_base ? 6 : 0);
    const urdf::LinkConstSharedPtr root = urdf->getRoot();
    std::string parent = "world";
    if (floating_base) {
      const KDL::Joint::JointType types[6] = {KDL::Joint::TransX, KDL::Joint::TransY, KDL::Joint::TransZ,
                                              KDL::Joint::RotZ,   KDL::Joint::RotY,   KDL::Joint::RotX};
      for (int k = 0; k < 6; ++k) {
        const std::string name = "base" + std::to_string(k);
        REQUIRE(tree.addSegment(KDL::Segment(name, KDL::Joint(std::string("q").append(std::to_string(k + 1)), types[k])), parent));
        parent = name;
      }
      movable = 6;
      REQUIRE(tree.addSegment(KDL::Segment(root->name, KDL::Joint(KDL::Joint::Fixed), KDL::Frame::Identity(), to_kdl(root->inertial)), parent));
      parent = root->name;
    } else if (root->name != "world") {  // a fixed root: the world itself (its mass does not move)
      REQUIRE(tree.addSegment(KDL::Segment(root->name, KDL::Joint(KDL::Joint::Fixed)), parent));
      parent = root->name;
    }
    add_children(root, parent);
  }

 private:
  std::map<std::string, int> number_;

  void add_children(const urdf::LinkConstSharedPtr& link, const std::string& kdl_parent) {
    for (const auto& child : link->child_links) {
      const urdf::JointSharedPtr& j = child->parent_joint;
      const KDL::Frame origin = to_kdl(j->parent_to_joint_origin_transform);
      const KDL::Vector axis(j->axis.x, j->axis.y, j->axis.z);
      KDL::Joint joint(KDL::Joint::Fixed);
      if (j->type != urdf::Joint::FIXED) {
        REQUIRE(number_.count(j->name));
        const std::string name = std::string("q").append(std::to_string(number_.at(j->name)));
        const auto type = j->type == urdf::Joint::PRISMATIC ? KDL::Joint::TransAxis : KDL::Joint::RotAxis;
        joint = KDL::Joint(name, origin.p, origin.M * axis, type);
        ++movable;
      }
      REQUIRE(tree.addSegment(KDL::Segment(child->name, joint, origin, to_kdl(child->inertial)), kdl_parent));
      add_children(child, child->name);
    }
  }
};

}  // namespace tripodyn::test
