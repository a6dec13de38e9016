#pragma once
// A hand-written model with the API of the generated code (GeneratedModel):
// a free point mass m, q = (x, y, z) its world position, z up, gravity
// (0, 0, -g). D = m I, C = 0, g = (0, 0, m g), P = m g z.
// Two contacts, both at the mass: "mass" and "mass_again" (the second one
// exists to make redundant contact sets: J_S = [I; I] is rank-deficient).
// J = I, Jdot qd = 0.
// Closed-form impact at "mass" with restitution e, velocity v = (vx, vy, vz),
// vz < 0: v+ = (0, 0, -e vz), impulse Lambda = m (v+ - v) = -m (vx, vy, (1+e) vz),
// kinetic energy after = e^2 m vz^2 / 2.
// Coordinate tree: three independent roots (parent = -1): D is diagonal.

#include <array>

#include "point_mass_dynamics.hpp"

namespace tripodyn::testing {

struct point_mass3 : PointMassDynamics {
  static constexpr const char* name = "point_mass3";
  static constexpr int n_contacts = 2;
  static constexpr std::array<const char*, n_contacts> contact_names{"mass", "mass_again"};

  // The metadata a generated header carries (docs/generated-code.md), as if
  // the model file had made `k` and a long-valued `w` baked.
  static constexpr const char* description = "a free point mass";
  static constexpr const char* model_file = "point_mass3.yaml";  // as a generated header carries it
  static constexpr std::array<const char*, nq> coordinate_docs{"world x", "", "world z, up"};
  static constexpr std::array<int, 0> passive_coordinates{};  // no passive coordinate: no two-leg-stance analysis
  struct ParameterInfo {
    const char* name;
    const char* value_text;
    double value;
    bool baked;
    const char* doc;
  };
  static constexpr std::array<ParameterInfo, 4> parameters{{{"g", "9.81", 9.81, false, "gravity"},
                                                            {"k", "3.5", 3.5, true, "spring constant"},
                                                            {"m", "2.0", 2.0, false, "point mass"},
                                                            {"w", "sqrt(2)/2 + pi/12 + 1/1000", 0.9651, true, "a long value"}}};
};

}  // namespace tripodyn::testing
