#include <catch2/catch.hpp>

#include <string>

#include "runtime_test_helpers.hpp"
#include "tripodyn/contacts.hpp"

using namespace tripodyn;
using namespace tripodyn::testing;
using T12 = telescopic_tripod12;

TEST_CASE("contact sets resolve names and reject unknown ones clearly", "[contacts]") {
  STATIC_REQUIRE(find_contact<T12>("foot_B").value() == 1);
  STATIC_REQUIRE(!find_contact<T12>("foot_D").has_value());
  const auto S = ContactSet<T12>::from_names({"foot_C", "foot_A"});
  CHECK(S.size() == 2);
  CHECK(S.contains(0));
  CHECK(!S.contains(1));
  CHECK(S.contains(2));
  CHECK(S.index(0) == 0);
  CHECK(S.index(1) == 2);
  CHECK(S.rank(2) == 1);
  CHECK(S.rank(1) == -1);
  CHECK(std::string(S.name(1)) == "foot_C");
  CHECK(S.to_string() == "{foot_A, foot_C}");
  CHECK(S.mask() == 0b101u);
  CHECK((ContactSet<T12>::all() - S) == ContactSet<T12>::of({1}));
  CHECK(ContactSet<T12>::all().size() == 3);
  CHECK(ContactSet<T12>::from_mask(0xffu).size() == 3);  // bits beyond n_contacts dropped

  int n = 0, last = -1;
  for (int k : ContactSet<T12>::all()) {
    CHECK(k > last);
    last = k;
    ++n;
  }
  CHECK(n == 3);

  try {
    (void)ContactSet<T12>::from_names({"foot_A", "foot_D"});
    FAIL("no exception for an unknown contact");
  } catch (const UnknownContact& e) {
    const std::string msg = e.what();
    CHECK(msg.find("'foot_D'") != std::string::npos);
    CHECK(msg.find("telescopic_tripod12") != std::string::npos);
    CHECK(msg.find("foot_A, foot_B, foot_C") != std::string::npos);
  }
  std::string err;
  CHECK(!ContactSet<T12>::try_from_names({"knee"}, &err).has_value());
  CHECK(err.find("unknown contact 'knee'") != std::string::npos);
  CHECK_THROWS_AS(ContactSet<T12>::of({3}), std::out_of_range);
}

TEST_CASE("stacked J_S and Jdot_S qd are the per-contact blocks in index order", "[contacts]") {
  StateSampler<T12> s(3);
  const T12::Params p{};
  const Vector<T12> q = s.q(), qd = s.qd();
  T12::Trig t;
  T12::trig(q.data(), t);
  const auto S = ContactSet<T12>::of({2, 0});
  StackedJacobian<T12> J;
  StackedVector<T12> a, x;
  stacked_jacobian<T12>(t, q, p, S, J);
  stacked_jdot_qd<T12>(t, q, qd, p, S, a);
  stacked_positions<T12>(t, q, p, S, x);
  REQUIRE(J.rows() == 6);
  REQUIRE(a.rows() == 6);
  CHECK((J.topRows<3>() - contact_jacobian_at<T12>(p, q, 0)).norm() == 0.0);
  CHECK((J.bottomRows<3>() - contact_jacobian_at<T12>(p, q, 2)).norm() == 0.0);
  CHECK((a.tail<3>() - contact_jdot_qd_at<T12>(p, q, qd, 2)).norm() == 0.0);
  CHECK((x.head<3>() - contact_position_at<T12>(p, q, 0)).norm() == 0.0);
  // The empty set stacks nothing.
  stacked_jacobian<T12>(t, q, p, ContactSet<T12>{}, J);
  CHECK(J.rows() == 0);
}
