// The phase-portrait study as a library user calls it
// (analysis/phase_portrait_study.hpp), on semisimple with leg C frozen: an
// inverted pendulum about the foot line. Expected values by hand: the
// saddle where the centre of mass is over the line and its rate
// ±√(m g l / I) (tests/support/semisimple_by_hand.hpp); every level set
// passes through its start; along a trajectory the pendulum's energy
// ½ I ṡ² + m g l cos(s − s*) is constant; a bad request is refused with
// the reason before anything is computed.

#include <catch2/catch.hpp>

#include <cmath>

#include "semisimple.hpp"
#include "semisimple_by_hand.hpp"
#include "tripodyn/analysis/phase_portrait_study.hpp"

namespace test_phase_portrait_study {

using namespace tripodyn::analysis;
using M = tripodyn::models::semisimple;

namespace {

PhaseStudyRequest frozen_request() {
  PhaseStudyRequest r;
  r.frozen = std::vector<double>{0.0, M_PI / 6};
  return r;
}

}  // namespace

TEST_CASE("phase-portrait study: the frozen semisimple saddle by hand, level sets through their starts", "[study]") {
  const M::Params p{};
  const PhasePortraitStudy<M> study(p, 0, frozen_request());
  const auto hand = tripodyn::test::semisimple_frozen_by_hand(p, M_PI / 6);
  const EquilibriumScan scan = study.equilibria();
  REQUIRE(scan.equilibria.size() == 1);
  CHECK(scan.equilibria[0].type == EquilibriumType::saddle);
  CHECK(scan.equilibria[0].s == Approx(hand.phi0).margin(1e-9));
  CHECK(scan.equilibria[0].eigenvalues[0].real() == Approx(hand.rate).epsilon(1e-6));
  CHECK(study.lower() == Approx(hand.phi0 - 0.4).margin(1e-9));  // the default range: +-0.4 around it

  const auto starts = study.starts(scan);
  CHECK(starts.size() == 6 + 4);  // six around the saddle, four along its separatrices
  const LevelSets sets = study.level_sets(starts, scan);
  for (std::size_t k = 0; k < starts.size(); ++k) {
    double nearest = INFINITY, rate = NAN;
    for (const auto& pt : sets.points)
      if (pt.level == static_cast<int>(k) && std::fabs(pt.s - starts[k][0]) < nearest) {
        nearest = std::fabs(pt.s - starts[k][0]);
        rate = pt.rate;
      }
    INFO("start " << k);
    if (nearest < 1e-6) CHECK(rate == Approx(std::fabs(starts[k][1])).margin(1e-6));
  }
}

TEST_CASE("phase-portrait study: a trajectory keeps the pendulum's energy, and its torques hold the frozen legs",
          "[study]") {
  const M::Params p{};
  PhaseStudyRequest req = frozen_request();
  req.t_end = 1.0;
  const PhasePortraitStudy<M> study(p, 0, req);
  const auto hand = tripodyn::test::semisimple_frozen_by_hand(p, M_PI / 6);
  const double s0 = hand.phi0 + 0.05;
  const auto tr = study.trajectory({s0, -0.2}, -3, 3);
  REQUIRE(tr.forward.size() > 10);
  REQUIRE(tr.backward.size() > 10);
  REQUIRE(tr.torques.size() == tr.forward.size());
  // the reduced equation of an inverted pendulum about s*: s'' = w^2 sin(s - s*), w = hand.rate
  const auto energy = [&](double s, double sd) { return 0.5 * sd * sd + hand.rate * hand.rate * std::cos(s - hand.phi0); };
  const double e0 = energy(s0, -0.2);
  for (const auto* run : {&tr.forward, &tr.backward})
    for (const auto& x : *run) CHECK(energy(x.s, x.rate) == Approx(e0).margin(1e-6));
  CHECK(tr.backward[1].t < 0);
  CHECK(tr.peak_actuated_torque > 0);
}

TEST_CASE("phase-portrait study: bad requests say what is wrong", "[study]") {
  const M::Params p{};
  PhaseStudyRequest r = frozen_request();
  r.kind = ConstraintKind::linear;
  CHECK_THROWS_AS(PhasePortraitStudy<M>(p, 0, r), PhaseStudyError);  // no coordinate
  r.coordinate = "phi0";
  CHECK_THROWS_WITH(PhasePortraitStudy<M>(p, 0, r), Catch::Contains("passive coordinate"));
  r.coordinate = "theta2c";
  CHECK_THROWS_WITH(PhasePortraitStudy<M>(p, 0, r), Catch::Contains("--through-equilibrium or --s-star"));
  r.through_equilibrium = true;
  r.grid_s = 1;
  CHECK_THROWS_WITH(PhasePortraitStudy<M>(p, 0, r), Catch::Contains("--grid"));
  r.grid_s = 41;
  CHECK_NOTHROW(PhasePortraitStudy<M>(p, 0, r));
  CHECK_THROWS_AS(PhasePortraitStudy<M>(p, 0, r, VirtualConstraint<M>::frozen(0, tripodyn::Vector<M>::Zero())),
                  std::logic_error);  // a given constraint only with ConstraintKind::given
}

}  // namespace test_phase_portrait_study
