#pragma once
// A hand-written model with the API of the generated code (GeneratedModel):
// a ball, a point mass m at q = (x, y, z), z up, gravity (0, 0, -g), with
// one contact "ball" at the mass. D = m I, C = 0, g = (0, 0, m g), J = I,
// J̇ q̇ = 0. Its hybrid motion is closed-form (the tests' expected values):
// free fall z = z0 − g t²/2; on the ground with a force τ the contact force
// is λ = m ge₃ − τ (thesis eq. 2.5 with J = I, q̈ = 0); an impact at speed v
// with restitution e leaves at e v.

#include <array>

#include "point_mass_dynamics.hpp"

namespace tripodyn::testing {

struct ball : PointMassDynamics {
  static constexpr const char* name = "ball";
  static constexpr int n_contacts = 1;
  static constexpr std::array<const char*, n_contacts> contact_names{"ball"};
};

}  // namespace tripodyn::testing
