// Repeated legs (generator/include/tripodyn/gen/leg_lanes.hpp): which
// branches of a tree are found to be the same leg, and the packs the
// expression graph makes of them (lane_plan.hpp). The numbers the lanes
// compute are tested on the emitted code (tests/models: complex step, KDL,
// GiNaC); here, what is and is not a leg.

#include <catch2/catch.hpp>

#include "process_helpers.hpp"
#include "tripodyn/gen/derive.hpp"
#include "tripodyn/gen/emit_cpp.hpp"
#include "tripodyn/gen/leg_lanes.hpp"
#include "tripodyn/gen/model_parser.hpp"

namespace test_leg_lanes {

using namespace tripodyn::gen;

namespace {
/// models/<name>.yaml (the tests run in the project's folder), with `edit` replaced by `with`.
SymbolicTree tree_of(const std::string& name, const std::string& edit = "", const std::string& with = "") {
  std::string text = tripodyn::test::slurp("models/" + name + ".yaml");
  REQUIRE(!text.empty());
  if (!edit.empty()) {
    const auto at = text.find(edit);
    REQUIRE(at != std::string::npos);
    text.replace(at, edit.size(), with);
  }
  const auto parsed = parse_model_text(text, name + ".yaml");
  REQUIRE(parsed.model);
  return build_tree(*parsed.model);
}
std::string frame_of(const SymbolicTree& tree, int node) {
  const std::string& label = tree.nodes[static_cast<std::size_t>(node)].label;
  return label.substr(0, label.find('.'));
}
}  // namespace

TEST_CASE("tripod15's three legs are found, leg C mounted at angle 0 without a rotation step", "[generator][lanes]") {
  const SymbolicTree tree = tree_of("tripod15");
  const LegLanes legs = find_leg_lanes(tree);
  REQUIRE(legs.lanes() == 3);
  CHECK(frame_of(tree, legs.mounts[0]) == "A_mount");
  CHECK(frame_of(tree, legs.mounts[1]) == "B_mount");
  CHECK(frame_of(tree, legs.mounts[2]) == "C_mount");
  CHECK(legs.implied == std::vector<bool>{false, false, true});
  // q7..q9, q10..q12, q13..q15: hip yaw, hip pitch, knee in every leg
  CHECK(legs.coordinates == std::vector<std::vector<int>>{{6, 7, 8}, {9, 10, 11}, {12, 13, 14}});
  // mounts at 2 pi / 3, -2 pi / 3 and 0 (models/tripod15.yaml)
  CHECK(legs.mount_cos_value[0] == Approx(-0.5).margin(1e-15));
  CHECK(legs.mount_sin_value[0] == Approx(std::sqrt(3.0) / 2).margin(1e-15));
  CHECK(legs.mount_cos_value[1] == Approx(-0.5).margin(1e-15));
  CHECK(legs.mount_sin_value[1] == Approx(-std::sqrt(3.0) / 2).margin(1e-15));
  CHECK(legs.mount_cos_value[2] == 1.0);
  CHECK(legs.mount_sin_value[2] == 0.0);

  // the lanes' tree: leg C gets its identity rotation as a node, turned by symbols like the others
  const SymbolicTree lanes = with_symbolic_mounts(tree, legs);
  CHECK(lanes.nodes.size() == tree.nodes.size() + 1);
  CHECK(lanes.bodies.size() == tree.bodies.size());
  int symbolic = 0;
  for (const auto& n : lanes.nodes)
    for (const auto& s : legs.mount_sin) symbolic += n.sin.is_equal(s) ? 1 : 0;
  CHECK(symbolic == 3);
}

TEST_CASE("a leg that differs in one body, or models without repeated legs, get no lanes for it", "[generator][lanes]") {
  SECTION("leg B's shank has its centre of mass elsewhere: legs A and C only") {
    const SymbolicTree tree = tree_of("tripod15", "{name: B_shank,    frame: B_shank, mass: m3, com: [-d3/2, 0, 0]",
                                      "{name: B_shank,    frame: B_shank, mass: m3, com: [-d3/3, 0, 0]");
    const LegLanes legs = find_leg_lanes(tree);
    REQUIRE(legs.lanes() == 2);
    CHECK(frame_of(tree, legs.mounts[0]) == "A_mount");
    CHECK(frame_of(tree, legs.mounts[1]) == "C_mount");
  }
  SECTION("one leg") { CHECK(find_leg_lanes(tree_of("leg3")).empty()); }
  SECTION("tripod12: legs B and C carry opposite joint offsets, q7 - pi/6 and q10 + pi/6") {
    CHECK(find_leg_lanes(tree_of("tripod12")).empty());
  }
  SECTION("chains") {
    CHECK(find_leg_lanes(tree_of("semisimple")).empty());
    CHECK(find_leg_lanes(tree_of("pendulum2")).empty());
  }
}

TEST_CASE("tripod15's dynamics are emitted with the legs in lanes, and without them on request", "[generator][lanes]") {
  const auto parsed = parse_model_file("models/tripod15.yaml");
  REQUIRE(parsed.model);
  const EmittedModel lanes = emit_cpp(derive(*parsed.model), "tripod15.yaml");
  const EmittedModel plain = emit_cpp(derive(*parsed.model, {}, DeriveOptions{.legs_in_lanes = false}), "tripod15.yaml");
  CHECK(lanes.source.find("typedef double tripodyn_lanes4 __attribute__((vector_size(32)));") != std::string::npos);
  CHECK(plain.source.find("tripodyn_lanes4") == std::string::npos);
  // the legs once instead of three times: the base's rows and about one leg's
  for (const std::string f : {"mass_matrix", "coriolis_matrix", "coriolis_vector", "gravity", "nonlinear_effects",
                              "inverse_dynamics", "inverse_dynamics_derivatives", "gravity_derivative"}) {
    const long with_lanes = lanes.counts.at(f).flops(), without = plain.counts.at(f).flops();
    INFO(f << ": flops with lanes " << with_lanes << ", without " << without);
    CHECK(with_lanes < 0.6 * static_cast<double>(without));
  }
  // a contact's terms concern one leg: plain double either way
  const auto at = lanes.source.find("void tripod15::contact_foot_A_jacobian(");
  REQUIRE(at != std::string::npos);
  CHECK(lanes.source.substr(at, lanes.source.find("\n}\n", at) - at).find("tripodyn_lanes4") == std::string::npos);
}

}  // namespace test_leg_lanes
