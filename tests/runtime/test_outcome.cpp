// One result type: every algorithm that can fail returns an Outcome (or a
// type derived from it) whose status, index and what() say what failed and
// where, on the hand-written models with known singular configurations.
#include <catch2/catch.hpp>

#include <string>
#include <type_traits>

#include "runtime_test_helpers.hpp"
#include "tripodyn/tripodyn.hpp"

using namespace tripodyn;
using namespace tripodyn::testing;

static_assert(std::is_base_of_v<Outcome, FactorizationInfo>);
static_assert(std::is_base_of_v<Outcome, ConstraintInfo>);
static_assert(std::is_base_of_v<Outcome, ForwardDynamicsResult>);
static_assert(std::is_base_of_v<Outcome, ConstrainedDynamicsResult>);
static_assert(std::is_base_of_v<Outcome, ImpactMapResult>);
static_assert(std::is_base_of_v<Outcome, ImpactResult<closed_form_pendulum2>>);
static_assert(std::is_base_of_v<Outcome, SimulationResult<closed_form_pendulum2>>);

TEST_CASE("an Outcome says what failed and where", "[outcome]") {
  CHECK(Outcome{}.ok());
  CHECK(std::string(Outcome{}.what()) == "ok");
  CHECK(Outcome{}.index == -1);
  const Outcome singular{Status::singular_mass_matrix, 1};
  CHECK(!singular.ok());
  CHECK(std::string(singular.what()) == "singular mass matrix");
  for (Status s : {Status::singular_contact_constraints, Status::invalid_restitution, Status::no_consistent_contact_set,
                   Status::non_finite_state, Status::invalid_argument, Status::integration_failed,
                   Status::step_budget_exhausted, Status::zeno_sequence, Status::slip, Status::fall,
                   Status::joint_limit, Status::torque_limit, Status::event_budget_exhausted})
    CHECK(std::string(Outcome{s, -1}.what()) == to_string(s));
}

TEST_CASE("forward, constrained dynamics and the impact map name the failing pivot's coordinate", "[outcome]") {
  using M = closed_form_pendulum2;
  Data<M> data;
  const Vector<M> q(0.0, 0.1), qd(-1.0, 0.0);  // d = 0: D_11 = m d^2 = 0, the pivot of phi1
  const Outcome fd = forward_dynamics(data, q, qd, Vector<M>::Zero());
  CHECK(fd.status == Status::singular_mass_matrix);
  CHECK(fd.index == 1);
  const ConstrainedDynamicsResult cd = constrained_dynamics(data, q, qd, Vector<M>::Zero(), ContactSet<M>{});
  CHECK(cd.status == Status::singular_mass_matrix);
  CHECK(cd.index == 1);
  CHECK(cd.mass.index == 1);
  CHECK(cd.constraints.ok());
  const ImpactMapResult im = impact_map(data, q, qd, ContactSet<M>::all(), 0.0);
  CHECK(im.status == Status::singular_mass_matrix);
  CHECK(im.index == 1);
  const ImpactResult<M> ri = resolve_impact(data, q, qd, ContactSet<M>::all());
  CHECK(ri.status == Status::singular_mass_matrix);
  CHECK(ri.index == 1);
  CHECK(std::string(ri.what()) == "singular mass matrix");
}

TEST_CASE("constrained dynamics names the contact of a singular J D^-1 J^T", "[outcome]") {
  using M = closed_form_pendulum2;
  Data<M> data;
  // the tip never moves along x: J_S has a zero row
  const auto res = constrained_dynamics(data, Vector<M>(1.0, 0.2), Vector<M>::Zero(), Vector<M>::Zero(), ContactSet<M>::all());
  CHECK(res.status == Status::singular_contact_constraints);
  CHECK(res.index == 0);
  CHECK(res.constraints.index == 0);
  CHECK(res.mass.ok());
  CHECK(std::string(res.what()) == to_string(Status::singular_contact_constraints));
  const auto im = impact_map(data, Vector<M>(1.0, 0.2), Vector<M>::Zero(), ContactSet<M>::all(), 0.5);
  CHECK(im.status == Status::singular_contact_constraints);
  CHECK(im.index == 0);
  CHECK(impact_map(data, Vector<M>(1.0, 0.2), Vector<M>::Zero(), ContactSet<M>{}, 1.5).status ==
        Status::invalid_restitution);
}

TEST_CASE("simulate's Outcome: the pivot's coordinate and the reason in words", "[outcome]") {
  using M = closed_form_pendulum2;
  Data<M> data;
  const auto bad = simulate(data, Vector<M>(1.0, 0.1), Vector<M>::Zero(), Vector<M>::Zero(), 1.0, 0.0);
  CHECK(bad.status == Status::invalid_argument);
  CHECK(std::string(bad.what()).find("invalid time interval") != std::string::npos);
  const auto singular = simulate(data, Vector<M>(0.0, 0.1), Vector<M>::Zero(), Vector<M>::Zero(), 0.0, 0.1);
  CHECK(singular.status == Status::singular_mass_matrix);
  CHECK(singular.index == 1);
  CHECK(std::string(singular.what()) == "singular mass matrix at the initial state");
  const auto fine = simulate(data, Vector<M>(1.0, 0.1), Vector<M>::Zero(), Vector<M>::Zero(), 0.0, 0.01);
  CHECK(fine.ok());
  CHECK(std::string(fine.what()) == "reached the end time");
}
