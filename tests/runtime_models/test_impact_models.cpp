// Impacts (runtime impact.hpp) on the generated tripods, checked against an
// independent dense solve of the KKT system of the impact map and of thesis
// eq. 3.28, and an independent enumeration of the consistent contact sets.
//
//   [D  -J_S^T] [qd+   ]   [ D qd-     ]
//   [J_S  0   ] [Lambda] = [-E J_S qd- ],   E = diag(0, 0, e) per foot.
//
// Energy: with v = J_S qd and W = (J_S D^-1 J_S^T)^-1,
//   K+ - K- = 1/2 (v+^T W v+ - v-^T W v-)      (exact, any e)
// which is <= 0 for e = 0 and for feet approaching along the normal, but
// may be > 0 for e > 0 with tangential approach velocity.
#include <catch2/catch.hpp>
#include <cstdio>
#include <string>

#include "runtime_models_support.hpp"
#include "tripodyn/impact.hpp"

namespace test_impact_models {

using namespace tripodyn;
using namespace tripodyn::rtm;

namespace {

template <class M>
Vector<M> standing(Rng& r) {
  if constexpr (std::is_same_v<M, tripod15>)
    return random_standing_tripod15(r);
  else
    return random_standing_tripod12(r);
}

/// A pre-impact velocity: foot `landing` moves down (with a tangential
/// part), every other foot is at rest (a stance foot) or moves anyhow; plus
/// a random motion that leaves the feet's velocities alone.
template <class M>
Vector<M> pre_impact_velocity(const Vector<M>& q, int landing, Rng& r, bool others_at_rest) {
  std::vector<int> feet;
  VectorXd target = VectorXd::Zero(3 * M::n_contacts);
  for (int k = 0; k < M::n_contacts; ++k) {
    feet.push_back(k);
    if (k == landing) {
      target.segment<3>(3 * k) = Vector3(r.u(-1, 1), r.u(-1, 1), -r.u(0.1, 1.5));
    } else if (!others_at_rest) {
      target.segment<3>(3 * k) = Vector3(r.u(-0.5, 0.5), r.u(-0.5, 0.5), r.u(-0.5, 0.5));
    }
  }
  return velocity_with_foot_velocities<M>(q, feet, target, r);
}

struct ImpactStats {
  int ok = 0, none = 0, ambiguous = 0, rises = 0;
  double worst_kkt = 0, worst_law = 0, worst_energy = 0, max_rise = 0;
};

/// Runs resolve_impact at (q, qdm) with all contacts as candidates and
/// checks everything against the dense references.
template <class M>
void check_impact(const Vector<M>& q, const Vector<M>& qdm, double e, Data<M>& data, ImpactStats& st,
                  const ImpactOptions& base = {}) {
  ImpactOptions opt = base;
  opt.restitution = e;
  const ContactSet<M> C = ContactSet<M>::all();
  const std::uint32_t cmask = C.mask();
  const auto r = resolve_impact<M>(data, q, qdm, C, opt);
  const Eval<M> ev(q);
  const Matrix<M> D = ev.D();
  INFO(M::name << " e = " << e << " q = " << csv(q) << " qd = " << csv(qdm));
  if (r.status == Status::no_consistent_contact_set) {
    // No subset is consistent, not even with a margin: confirmed independently.
    ++st.none;
    for (std::uint32_t S = 0; S <= cmask; ++S) CHECK_FALSE(reference_consistent<M>(q, qdm, cmask, S, e, -1e-7));
    return;
  }
  REQUIRE(r.ok());
  ++st.ok;
  if (r.consistent_sets > 1) ++st.ambiguous;
  const std::vector<int> S = members(r.active.mask());
  CHECK(r.active.is_subset_of(C));
  // Impacting feet and the stance before, from the model's J directly.
  for (int k = 0; k < M::n_contacts; ++k) {
    const Vector3 vm = ev.J(k) * qdm, vp = ev.J(k) * r.qd_plus;
    CHECK((r.velocity_before[static_cast<std::size_t>(k)] - vm).norm() <= 1e-12 * (1 + vm.norm()));
    CHECK((r.velocity_after[static_cast<std::size_t>(k)] - vp).norm() <= 1e-10 * (1 + vm.norm()));
    CHECK(r.impacting.contains(k) == (vm.z() < -opt.velocity_tolerance));
  }
  // The impact law at the feet of S: no slip, Newton's restitution.
  const double vscale = 1.0 + (ev.J(members(cmask)) * qdm).norm();
  for (int k : S) {
    const Vector3 vm = ev.J(k) * qdm, vp = ev.J(k) * r.qd_plus;
    const double law = std::max({std::abs(vp.x()), std::abs(vp.y()), std::abs(vp.z() + e * vm.z())}) / vscale;
    CHECK(law <= 1e-10);
    st.worst_law = std::max(st.worst_law, law);
  }
  // Momentum: D (qd+ - qd-) = J_S^T Lambda.
  VectorXd Lambda(3 * S.size());
  for (std::size_t i = 0; i < S.size(); ++i)
    Lambda.segment<3>(3 * static_cast<Eigen::Index>(i)) = r.impulse[static_cast<std::size_t>(S[i])];
  for (int k = 0; k < M::n_contacts; ++k)
    if (!r.active.contains(k)) CHECK(r.impulse[static_cast<std::size_t>(k)].isZero());
  if (!S.empty()) {
    const MatrixXd J = ev.J(S);
    CHECK((D * (r.qd_plus - qdm) - J.transpose() * Lambda).norm() <= 1e-10 * (1.0 + Lambda.norm()));
    // Dense reference of the same law.
    const ReferenceImpact ref = reference_impact<M>(q, qdm, S, e);
    REQUIRE(ref.regular);
    const double dk = std::max((ref.qd_plus - r.qd_plus).norm() / (1 + qdm.norm()),
                               (ref.Lambda - Lambda).norm() / (1 + Lambda.norm()));
    CHECK(dk <= 1e-9);
    st.worst_kkt = std::max(st.worst_kkt, dk);
    // e = 0 is thesis eq. 3.28, solved as printed.
    if (e == 0.0) {
      const ReferenceImpact th = thesis_eq_3_28<M>(q, qdm, S);
      CHECK((th.qd_plus - r.qd_plus).norm() <= 1e-9 * (1 + qdm.norm()));
      CHECK((th.Lambda - Lambda).norm() <= 1e-9 * (1 + Lambda.norm()));
      CHECK((J * r.qd_plus).norm() <= 1e-10 * vscale);  // the feet of S stop
    }
    // Exact energy balance with the apparent mass W at the feet.
    const MatrixXd A = J * testing::ldlt_solve(D, J.transpose());
    const MatrixXd W = testing::full_lu_inverse(A);
    const VectorXd vm = J * qdm, vp = J * r.qd_plus;
    const double dK_formula = 0.5 * (vp.dot(W * vp) - vm.dot(W * vm));
    const double Km = ev.K(qdm), Kp = ev.K(r.qd_plus);
    const double de = std::abs((Kp - Km) - dK_formula) / (1 + Km);
    CHECK(de <= 1e-9);
    st.worst_energy = std::max(st.worst_energy, de);
    CHECK(r.kinetic_energy_before == Approx(Km).epsilon(1e-12));
    CHECK(r.kinetic_energy_after == Approx(Kp).epsilon(1e-10).margin(1e-12));
    if (e == 0.0) CHECK(Kp <= Km * (1 + 1e-12) + 1e-14);
    if (Kp > Km * (1 + 1e-9)) {
      ++st.rises;
      st.max_rise = std::max(st.max_rise, (Kp - Km) / Km);
    }
  } else {
    CHECK(r.qd_plus == qdm);
  }
  // Consistency of the resolved set (runtime's own result)...
  for (int k : S) CHECK(r.impulse[static_cast<std::size_t>(k)].z() >= -opt.impulse_tolerance);
  for (int k : members(cmask & ~r.active.mask()))
    CHECK(r.velocity_after[static_cast<std::size_t>(k)].z() >= -opt.velocity_tolerance);
  // ... and independently: S is consistent, and no larger set is (with a margin).
  CHECK(reference_consistent<M>(q, qdm, cmask, r.active.mask(), e, 1e-7));
  for (std::uint32_t T = 0; T <= cmask; ++T)
    if (__builtin_popcount(T) > r.active.size()) CHECK_FALSE(reference_consistent<M>(q, qdm, cmask, T, e, -1e-7));
  // Feet of S that bounce leave; the others stay.
  for (int k : S) {
    const bool bounces = (ev.J(k) * r.qd_plus).z() > opt.velocity_tolerance;
    CHECK(r.contacts_after.contains(k) == !bounces);
  }
  CHECK(r.contacts_after.is_subset_of(r.active));
}

}  // namespace

TEMPLATE_TEST_CASE("impacts at random standing states: law, momentum, eq. 3.28, energy, resolved set", "[impact]",
                   tripod15, tripod12) {
  using M = TestType;
  Rng r(300 + M::nq);
  Data<M> data;
  ImpactOptions base;
  // tripod12's root foot A is in every classified stance: resolve_impact reads M::pinned_contacts
  ImpactStats st;
  for (int trial = 0; trial < 40; ++trial) {
    const Vector<M> q = standing<M>(r);
    const int landing = static_cast<int>(r.u(0, M::n_contacts - 1e-9));
    const Vector<M> qdm = pre_impact_velocity<M>(q, landing, r, trial % 2 == 0);
    for (double e : {0.0, 0.3, 1.0}) check_impact<M>(q, qdm, e, data, st, base);
  }
  std::printf(
      "%s impacts: %d resolved (%d not unique), %d with no consistent set (confirmed); max |dense KKT - "
      "runtime| %.2e, max impact-law residual %.2e, max energy-balance residual %.2e; K rose in %d (e > 0), "
      "by up to %.2f%%\n",
      M::name, st.ok, st.ambiguous, st.none, st.worst_kkt, st.worst_law, st.worst_energy, st.rises, 100 * st.max_rise);
  CHECK(st.ok >= 60);
}

TEMPLATE_TEST_CASE("impact map at a fixed set: every subset of feet, random states", "[impact]", tripod15, tripod12) {
  using M = TestType;
  Rng r(400 + M::nq);
  Data<M> data;
  for (int trial = 0; trial < 10; ++trial) {
    const Vector<M> q = random_q<M>(r), qdm = r.vec<M>(-1.0, 1.0);
    const Eval<M> ev(q);
    for (std::uint32_t mask = 1; mask < (1u << M::n_contacts); ++mask) {
      const std::vector<int> S = members(mask);
      for (double e : {0.0, 0.3, 1.0}) {
        const auto res = impact_map<M>(data, q, qdm, ContactSet<M>::from_mask(mask), e);
        REQUIRE(res.ok());
        const ReferenceImpact ref = reference_impact<M>(q, qdm, S, e);
        CHECK((ref.qd_plus - data.qd_plus).norm() <= 1e-9 * (1 + qdm.norm()));
        CHECK((ref.Lambda - VectorXd(data.Lambda)).norm() <= 1e-9 * (1 + ref.Lambda.norm()));
        for (int k : S) {
          const Vector3 vm = ev.J(k) * qdm, vp = ev.J(k) * data.qd_plus;
          CHECK(vp.head<2>().norm() <= 1e-10 * (1 + vm.norm()));
          CHECK(vp.z() == Approx(-e * vm.z()).margin(1e-10 * (1 + vm.norm())));
        }
      }
    }
  }
}

TEST_CASE("kinetic energy at impact: never rises for e = 0 or normal approach; may rise for e > 0", "[impact]") {
  using M = tripod15;
  Rng r(500);
  Data<M> data;
  // Normal approach (no tangential velocity at any foot of S): K+ <= K- for
  // every e in [0, 1], K+ = K- for e = 1.
  for (int trial = 0; trial < 20; ++trial) {
    const Vector<M> q = random_standing_tripod15(r);
    const std::vector<int> S = trial % 2 ? std::vector<int>{0, 1, 2} : std::vector<int>{static_cast<int>(trial % 3)};
    VectorXd target = VectorXd::Zero(3 * static_cast<Eigen::Index>(S.size()));
    for (Eigen::Index i = 0; i < target.size(); i += 3) target(i + 2) = -r.u(0.1, 1.0);
    const Vector<M> qdm = velocity_with_foot_velocities<M>(q, S, target, r);
    const double Km = Eval<M>(q).K(qdm);
    for (double e : {0.0, 0.3, 0.7, 1.0}) {
      REQUIRE(impact_map<M>(data, q, qdm, contact_set<M>(S), e).ok());
      const double Kp = Eval<M>(q).K(data.qd_plus);
      CHECK(Kp <= Km * (1 + 1e-12));
      if (e == 1.0) CHECK(Kp == Approx(Km).epsilon(1e-10));
    }
  }
  // With tangential approach velocity and e > 0, look for a rise (seeded,
  // bounded search over standing states and one landing foot); report the
  // largest.
  bool found = false;
  double best = 0.0;
  Vector<M> best_q, best_qd;
  int best_k = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Vector<M> q = random_standing_tripod15(r);
    const int k = trial % 3;
    VectorXd target(3);
    target << r.u(-2, 2), r.u(-2, 2), -r.u(0.05, 1.0);
    const Vector<M> qdm = velocity_with_foot_velocities<M>(q, {k}, target, r);
    REQUIRE(impact_map<M>(data, q, qdm, ContactSet<M>::of({k}), 1.0).ok());
    const Eval<M> ev(q);
    const double Km = ev.K(qdm), Kp = ev.K(data.qd_plus);
    if (Kp > Km * (1 + 1e-6)) {
      found = true;
      // The balance explains it: v- = (vt, vn) -> v+ = (0, 0, -e vn).
      const MatrixXd J = ev.J({k});
      const MatrixXd W = testing::full_lu_inverse(J * testing::ldlt_solve(ev.D(), J.transpose()));
      const VectorXd vm = J * qdm, vp = J * data.qd_plus;
      CHECK(Kp - Km == Approx(0.5 * (vp.dot(W * vp) - vm.dot(W * vm))).epsilon(1e-8));
      CHECK(std::abs(W(0, 2)) + std::abs(W(1, 2)) > 0.0);  // tangential-normal coupling
      if ((Kp - Km) / Km > best) {
        best = (Kp - Km) / Km;
        best_q = q;
        best_qd = qdm;
        best_k = k;
      }
    }
  }
  if (found) {
    REQUIRE(impact_map<M>(data, best_q, best_qd, ContactSet<M>::of({best_k}), 1.0).ok());
    const Eval<M> ev(best_q);
    const MatrixXd J = ev.J({best_k});
    const MatrixXd W = testing::full_lu_inverse(J * testing::ldlt_solve(ev.D(), J.transpose()));
    const VectorXd vm = J * best_qd, vp = J * data.qd_plus;
    const char* foot = M::contact_names[static_cast<std::size_t>(best_k)];
    std::printf(
        "largest K rise found, e = 1, tripod15, %s alone: K- = %.6f J, K+ = %.6f J (+%.1f%%); v- = (%.3f, "
        "%.3f, %.3f) m/s, v+ = (%.1e, %.1e, %.3f) m/s;\n  W = [%.4f %.4f %.4f; %.4f %.4f %.4f; %.4f %.4f "
        "%.4f] kg\n  tripodyn impact tripod15 --q %s --qd %s --contacts %s --e 1 --json\n",
        foot, ev.K(best_qd), ev.K(data.qd_plus), 100 * best, vm(0), vm(1), vm(2), vp(0), vp(1), vp(2), W(0, 0), W(0, 1),
        W(0, 2), W(1, 0), W(1, 1), W(1, 2), W(2, 0), W(2, 1), W(2, 2), csv(best_q).c_str(), csv(best_qd).c_str(), foot);
  }
  CHECK(found);
}

TEST_CASE("tripod12 and tripod15 agree on an impact with foot A pinned", "[impact]") {
  // The same robot: tripod12 is tripod15 with foot A at rest at the origin.
  // Map a standing tripod12 state to tripod15 (leg angles: A = (-q6, q5, q4),
  // B and C unchanged; base pose and velocity found by matching the feet),
  // check the energies agree, and that the impact with B and C (tripod12)
  // equals the impact with A, B and C (tripod15) in foot velocities and
  // impulses at B and C, for e = 0.
  Rng r(600);
  int compared = 0;
  for (int trial = 0; trial < 10; ++trial) {
    const Vector<tripod12> q12 = random_standing_tripod12(r);
    const Eval<tripod12> e12(q12);
    Vector<tripod15> q15 = Vector<tripod15>::Zero();
    q15(6) = -q12(5);
    q15(7) = q12(4);
    q15(8) = q12(3);
    q15.segment<6>(9) = q12.segment<6>(6);
    // Base pose: Gauss-Newton on the 9 foot coordinates (A at the origin).
    VectorXd target(9);
    target << 0, 0, 0, e12.pos(0), e12.pos(1);
    q15(2) = 0.5;
    q15(3) = q12(0);  // heading: a start near the solution
    for (int it = 0; it < 100; ++it) {
      const Eval<tripod15> e15(q15);
      VectorXd res(9);
      res << e15.pos(0), e15.pos(1), e15.pos(2);
      res -= target;
      if (res.norm() < 1e-13) break;
      const MatrixXd Jb = e15.J({0, 1, 2}).leftCols(6);
      q15.head<6>() -= testing::qr_solve(Jb, res);
    }
    const Eval<tripod15> e15(q15);
    VectorXd feet15(9);
    feet15 << e15.pos(0), e15.pos(1), e15.pos(2);
    if ((feet15 - target).norm() > 1e-10 || std::abs(q15(4)) > 1.2) continue;  // another branch: skip
    // Same potential energy (same bodies at the same places).
    CHECK(e15.P() == Approx(e12.P()).epsilon(1e-10));
    // Velocities: tripod12's qd; tripod15's leg rates mapped, base twist from foot A at rest.
    const Vector<tripod12> qd12 = r.vec<tripod12>(-1.0, 1.0);
    Vector<tripod15> qd15 = Vector<tripod15>::Zero();
    qd15(6) = -qd12(5);
    qd15(7) = qd12(4);
    qd15(8) = qd12(3);
    qd15.segment<6>(9) = qd12.segment<6>(6);
    VectorXd vfeet(9);
    vfeet << Vector3::Zero(), e12.J(0) * qd12, e12.J(1) * qd12;
    const MatrixXd J15 = e15.J({0, 1, 2});
    qd15.head<6>() = testing::qr_solve(J15.leftCols(6), vfeet - J15.rightCols(9) * qd15.tail<9>());
    REQUIRE((J15 * qd15 - vfeet).norm() <= 1e-9);
    CHECK(e15.K(qd15) == Approx(e12.K(qd12)).epsilon(1e-10));
    // The impact at B and C (foot A at rest and pinned in both).
    Data<tripod12> d12;
    Data<tripod15> d15;
    REQUIRE(impact_map<tripod12>(d12, q12, qd12, ContactSet<tripod12>::all(), 0.0).ok());
    REQUIRE(impact_map<tripod15>(d15, q15, qd15, ContactSet<tripod15>::all(), 0.0).ok());
    CHECK((VectorXd(d15.Lambda).tail(6) - VectorXd(d12.Lambda)).norm() <= 1e-9 * (1 + d12.Lambda.norm()));
    CHECK(e15.K(d15.qd_plus) == Approx(e12.K(d12.qd_plus)).epsilon(1e-9));
    ++compared;
  }
  std::printf("tripod12 vs tripod15: %d standing states mapped, energies and impulses agree\n", compared);
  CHECK(compared >= 5);
}

}  // namespace test_impact_models
