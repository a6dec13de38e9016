// The emitted C++ against GiNaC evaluating the same symbolic results: the
// generator derives the model again in this process, and GiNaC substitutes
// numbers into its program of intermediates (subs + evalf). This checks the
// expression graph, the common-subexpression elimination and the emission
// (a lost term, a wrong sign or a wrong index would show here).

#include <catch2/catch.hpp>

#include "model_test_support.hpp"
#include "tripodyn/gen/derive.hpp"
#include "tripodyn/gen/model_parser.hpp"

namespace test_ginac_evaluation {

using namespace tripodyn;
using namespace tripodyn::test;

namespace {

template <class M>
struct Symbolic {
  gen::DerivedModel model;
  explicit Symbolic(const std::string& file, const gen::DeriveOptions& options = {}) {
    auto parsed = gen::parse_model_file(file);
    REQUIRE(parsed.model);
    model = gen::derive(*parsed.model, {}, options);
  }
  GiNaC::exmap inputs(const Vec<M>& q, const Vec<M>& qd, const Vec<M>& qdd) const {
    GiNaC::exmap m;
    const auto& in = model.tree.in;
    for (int k = 0; k < M::nq; ++k) {
      m[in.q[static_cast<std::size_t>(k)]] = q[k];
      m[in.qd[static_cast<std::size_t>(k)]] = qd[k];
      m[in.qdd[static_cast<std::size_t>(k)]] = qdd[k];
      const int t = in.trig_of_coordinate[static_cast<std::size_t>(k)];
      if (t >= 0) {
        m[in.s[static_cast<std::size_t>(t)]] = std::sin(q[k]);
        m[in.c[static_cast<std::size_t>(t)]] = std::cos(q[k]);
      }
    }
    for (const auto& p : model.spec.parameters)
      m[p.symbol] = GiNaC::evalf(p.value);  // baked ones are symbols of the derivation too
    for (const auto& [symbol, v] : model.mount_values()) m[symbol] = v;  // repeated legs turn their mounts by symbols
    return m;
  }
  std::vector<double> evaluate(const std::string& function, const GiNaC::exmap& values) const {
    std::vector<double> out;
    for (const auto& [target, e] : model.function(function).outputs) out.push_back(model.program.evaluate(e, values));
    return out;
  }
};

template <class M>
void compare_with_ginac(const std::string& file, int trials) {
  Symbolic<M> sym(file);
  States<M> s(17);
  for (int trial = 0; trial < trials; ++trial) {
    const Vec<M> q = s.q(), qd = s.qd(), qdd = s.qd();
    const auto values = sym.inputs(q, qd, qdd);
    const Eval<M> e(q);
    const auto tau = sym.evaluate("inverse_dynamics", values);
    const auto D = sym.evaluate("mass_matrix", values);
    const auto C = sym.evaluate("coriolis_matrix", values);
    const auto g = sym.evaluate("gravity", values);
    REQUIRE(rel_err(e.tau(qd, qdd), Eigen::Map<const Vec<M>>(tau.data())) < 1e-12);
    REQUIRE(rel_err(e.D(), Eigen::Map<const Mat<M>>(D.data())) < 1e-12);
    REQUIRE(rel_err(e.C(qd), Eigen::Map<const Mat<M>>(C.data())) < 1e-12);
    REQUIRE(rel_err(e.g(), Eigen::Map<const Vec<M>>(g.data())) < 1e-12);
    REQUIRE(e.K(qd) == Approx(sym.evaluate("kinetic_energy", values)[0]).epsilon(1e-12));
    REQUIRE(e.P() == Approx(sym.evaluate("potential_energy", values)[0]).epsilon(1e-12).margin(1e-13));
    for (int k = 0; k < M::n_contacts; ++k) {
      const std::string name = std::string("contact_") + M::contact_names[static_cast<std::size_t>(k)];
      const auto J = sym.evaluate(name + "_jacobian", values);
      const auto jd = sym.evaluate(name + "_jdot_qd", values);
      REQUIRE(rel_err(e.J(k), Eigen::Map<const Jac<M>>(J.data())) < 1e-12);
      REQUIRE(rel_err(e.Jdot_qd(k, qd), Eigen::Map<const Eigen::Vector3d>(jd.data())) < 1e-12);
    }
  }
}

}  // namespace

TEST_CASE("leg3: emitted code equals GiNaC evaluating the derivation", "[ginac][leg3]") {
  compare_with_ginac<models::leg3>("models/leg3.yaml", 20);
}
TEST_CASE("pendulum2: emitted code equals GiNaC evaluating the derivation", "[ginac][pendulum2]") {
  compare_with_ginac<models::pendulum2>("models/pendulum2.yaml", 20);
}
TEST_CASE("semisimple: emitted code equals GiNaC evaluating the derivation", "[ginac][semisimple]") {
  compare_with_ginac<models::semisimple>("models/semisimple.yaml", 10);
}
TEST_CASE("tripod15: emitted code equals GiNaC evaluating the derivation", "[ginac][tripod15]") {
  compare_with_ginac<models::tripod15>("models/tripod15.yaml", 2);
}

TEST_CASE("leg3: the fully expanded expression (the thesis' way) gives the same tau", "[ginac][leg3]") {
  using M = models::leg3;
  Symbolic<M> sym("models/leg3.yaml");
  std::vector<GiNaC::ex> expanded;
  for (const auto& [target, e] : sym.model.function("inverse_dynamics").outputs) expanded.push_back(sym.model.program.inline_all(e));
  States<M> s(23);
  for (int trial = 0; trial < 5; ++trial) {
    const Vec<M> q = s.q(), qd = s.qd(), qdd = s.qd();
    const auto values = sym.inputs(q, qd, qdd);
    Vec<M> tau;
    for (int i = 0; i < M::nq; ++i) {
      const GiNaC::ex v = GiNaC::evalf(expanded[static_cast<std::size_t>(i)].subs(values));
      REQUIRE(GiNaC::is_a<GiNaC::numeric>(v));
      tau[i] = GiNaC::ex_to<GiNaC::numeric>(v).to_double();
    }
    REQUIRE(rel_err(Eval<M>(q).tau(qd, qdd), tau) < 1e-12);
  }
}

TEST_CASE("tripod15: the derivatives, emitted with the legs in lanes, equal GiNaC evaluating both derivations",
          "[ginac][tripod15][lanes]") {
  // with lanes: the legs' mounts turned by symbols (generator/include/tripodyn/gen/leg_lanes.hpp);
  // without: the mounts' numbers folded in, leg C's identity mount gone
  using M = models::tripod15;
  const Symbolic<M> lanes("models/tripod15.yaml"), plain("models/tripod15.yaml", gen::DeriveOptions{.legs_in_lanes = false});
  REQUIRE(lanes.model.legs.lanes() == 3);
  REQUIRE(plain.model.legs.empty());
  States<M> s(31);
  for (int trial = 0; trial < 2; ++trial) {
    const Vec<M> q = s.q(), qd = s.qd(), qdd = s.qd();
    const auto from_lanes = lanes.evaluate("inverse_dynamics_derivatives", lanes.inputs(q, qd, qdd));
    const auto from_plain = plain.evaluate("inverse_dynamics_derivatives", plain.inputs(q, qd, qdd));
    const Eval<M> e(q);
    Mat<M> dq, dqd;
    M::inverse_dynamics_derivatives(e.t, q.data(), qd.data(), qdd.data(), e.consts, dq.data(), dqd.data());
    const auto n = static_cast<std::ptrdiff_t>(M::nq * M::nq);
    const Eigen::Map<const Eigen::VectorXd> lanes_all(from_lanes.data(), 2 * n), plain_all(from_plain.data(), 2 * n);
    REQUIRE(rel_err(lanes_all, plain_all) < 1e-12);
    REQUIRE(rel_err(dq, Eigen::Map<const Mat<M>>(from_plain.data())) < 1e-12);
    REQUIRE(rel_err(dqd, Eigen::Map<const Mat<M>>(from_plain.data() + n)) < 1e-12);
  }
}

}  // namespace test_ginac_evaluation
