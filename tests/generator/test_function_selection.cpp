// `functions:` in a model file (docs/model-format.md): a controller that needs only tau
// and g carries only those. leg3_tau_g is models/leg3.yaml with
// `functions: [inverse_dynamics, gravity]` (made by tests/generator/CMakeLists.txt);
// it must declare exactly those two (plus trig and constants, which every
// function needs) and compute what leg3's full code computes.

#include <catch2/catch.hpp>

#include <Eigen/Core>

#include <cstring>
#include <random>
#include <string_view>

#include "leg3.hpp"
#include "leg3_tau_g.hpp"

namespace test_function_selection {

using tripodyn::models::leg3;
using tripodyn::models::leg3_tau_g;

namespace {
template <class M> concept has_mass_matrix = requires { &M::mass_matrix; };
template <class M> concept has_nonlinear_effects = requires { &M::nonlinear_effects; };
template <class M> concept has_kinetic_energy = requires { &M::kinetic_energy; };
template <class M> concept has_contact_jacobian = requires { &M::contact_jacobian; };
template <class M> concept has_foot_jacobian = requires { &M::contact_foot_jacobian; };
template <class M> concept has_derivatives = requires { &M::inverse_dynamics_derivatives; };
template <class M> concept has_inverse_dynamics = requires { &M::inverse_dynamics; };
template <class M> concept has_gravity = requires { &M::gravity; };
}  // namespace

// The full model has them all: the concepts above can tell.
static_assert(has_mass_matrix<leg3> && has_nonlinear_effects<leg3> && has_kinetic_energy<leg3> &&
              has_contact_jacobian<leg3> && has_foot_jacobian<leg3> && has_derivatives<leg3>);
static_assert(has_inverse_dynamics<leg3_tau_g> && has_gravity<leg3_tau_g>);
static_assert(!has_mass_matrix<leg3_tau_g> && !has_nonlinear_effects<leg3_tau_g> && !has_kinetic_energy<leg3_tau_g>);
static_assert(!has_contact_jacobian<leg3_tau_g> && !has_foot_jacobian<leg3_tau_g> && !has_derivatives<leg3_tau_g>);

TEST_CASE("a model file's functions: list is what the header counts", "[generator][functions]") {
  // in the generator's fixed order (docs/model-format.md), not the list's
  REQUIRE(leg3_tau_g::operation_counts.size() == 2);
  CHECK(std::string_view(leg3_tau_g::operation_counts[0].function) == "gravity");
  CHECK(std::string_view(leg3_tau_g::operation_counts[1].function) == "inverse_dynamics");
  // the rest of the model's description is unchanged
  STATIC_REQUIRE(leg3_tau_g::nq == leg3::nq);
  STATIC_REQUIRE(leg3_tau_g::n_contacts == leg3::n_contacts);
}

TEST_CASE("the selected functions compute what the full model computes", "[generator][functions]") {
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  leg3::Params p;
  p.m3 = 0.7;  // a changed runtime parameter reaches both the same way
  leg3_tau_g::Params pg;
  pg.m3 = 0.7;
  const auto k = leg3::constants(p);
  const auto kg = leg3_tau_g::constants(pg);
  for (int trial = 0; trial < 100; ++trial) {
    double q[3], qd[3], qdd[3];
    for (int i = 0; i < 3; ++i) q[i] = u(rng), qd[i] = u(rng), qdd[i] = u(rng);
    leg3::Trig t;
    leg3::trig(q, t);
    leg3_tau_g::Trig tg;
    leg3_tau_g::trig(q, tg);
    Eigen::Vector3d tau, tau_g, g, g_g;
    leg3::inverse_dynamics(t, q, qd, qdd, k, tau.data());
    leg3_tau_g::inverse_dynamics(tg, q, qd, qdd, kg, tau_g.data());
    leg3::gravity(t, q, k, g.data());
    leg3_tau_g::gravity(tg, q, kg, g_g.data());
    // the same expressions, possibly factored differently by the common-subexpression pass
    CHECK((tau - tau_g).norm() <= 1e-13 * (1.0 + tau.norm()));
    CHECK((g - g_g).norm() <= 1e-13 * (1.0 + g.norm()));
    CHECK(g.norm() > 0.1);  // not trivially zero
  }
}

}  // namespace test_function_selection
