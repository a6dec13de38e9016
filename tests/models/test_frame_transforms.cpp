// frame_transforms (every frame's world pose, for viewers) against
// independent computations: leg3's poses as products of its standard D-H
// rows A = Rz(theta) Tz(d) Tx(a) Rx(alpha) (models/leg3.yaml), computed here
// with Eigen; for every bundled model, rotations orthonormal with det +1,
// and each contact fixed in its frame (contact_frames): R^T (p - o) the same
// at every state, p the generated contact_position, and equal to o for a
// contact at its frame's origin.

#include <Eigen/Geometry>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "model_test_support.hpp"

namespace test_frame_transforms {

namespace {

template <class M>
struct Poses {
  std::array<double, 12 * M::n_frames> T{};
  std::array<double, 3 * (M::n_contacts > 0 ? M::n_contacts : 1)> p{};
  explicit Poses(const Eigen::Matrix<double, M::nq, 1>& q) {
    const typename M::Constants k = M::constants(typename M::Params{});
    typename M::Trig t{};
    M::trig(q.data(), t);
    M::frame_transforms(t, q.data(), k, T.data());
    for (int c = 0; c < M::n_contacts; ++c) M::contact_position(c, t, q.data(), k, p.data() + 3 * c);
  }
  Eigen::Matrix3d R(int f) const { return Eigen::Map<const Eigen::Matrix3d>(T.data() + 12 * f); }
  Eigen::Vector3d o(int f) const { return Eigen::Map<const Eigen::Vector3d>(T.data() + 12 * f + 9); }
  Eigen::Vector3d contact(int c) const { return Eigen::Map<const Eigen::Vector3d>(p.data() + 3 * c); }
};

template <class M>
Eigen::Matrix<double, M::nq, 1> random_q(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  Eigen::Matrix<double, M::nq, 1> q;
  for (int i = 0; i < M::nq; ++i) q(i) = u(rng);
  return q;
}

template <class M>
void check_rotations_and_contacts() {
  std::mt19937 rng(7);
  const auto q0 = random_q<M>(rng);
  const Poses<M> first(q0);
  for (int trial = 0; trial < 20; ++trial) {
    const Poses<M> now(random_q<M>(rng));
    for (int f = 0; f < M::n_frames; ++f) {
      const Eigen::Matrix3d R = now.R(f);
      CHECK((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-12);
      CHECK(std::abs(R.determinant() - 1.0) < 1e-12);
    }
    for (int c = 0; c < M::n_contacts; ++c) {
      const int f = M::contact_frames[static_cast<std::size_t>(c)];
      REQUIRE(f >= 0);
      const Eigen::Vector3d local0 = first.R(f).transpose() * (first.contact(c) - first.o(f));
      const Eigen::Vector3d local = now.R(f).transpose() * (now.contact(c) - now.o(f));
      CHECK((local - local0).norm() < 1e-12);
      if (local0.norm() < 1e-12) CHECK((now.contact(c) - now.o(f)).norm() < 1e-12);
    }
  }
}

Eigen::Matrix4d dh(double theta, double d, double a, double alpha) {
  Eigen::Affine3d A = Eigen::Affine3d::Identity();
  A.rotate(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()));
  A.translate(Eigen::Vector3d(0, 0, d));
  A.translate(Eigen::Vector3d(a, 0, 0));
  A.rotate(Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitX()));
  return A.matrix();
}

}  // namespace

TEST_CASE("frame_transforms: rotations orthonormal, contacts fixed in their frames, every bundled model") {
  using namespace tripodyn::models;
  check_rotations_and_contacts<leg3>();
  check_rotations_and_contacts<pendulum2>();
  check_rotations_and_contacts<semisimple>();
  check_rotations_and_contacts<tripod12>();
  check_rotations_and_contacts<tripod15>();
}

TEST_CASE("frame_transforms: leg3's frames are the products of its D-H rows") {
  using tripodyn::models::leg3;
  REQUIRE(leg3::n_frames == 4);
  CHECK(std::string(leg3::frame_names[3]) == "shank");
  CHECK(leg3::frame_parents == std::array<int, 4>{-1, 0, 1, 2});
  const double r = 0.12, d1 = 0.1, d2 = 0.4, d3 = 0.4;  // models/leg3.yaml
  std::mt19937 rng(3);
  for (int trial = 0; trial < 10; ++trial) {
    const auto q = random_q<leg3>(rng);
    const Poses<leg3> poses(q);
    const std::array<Eigen::Matrix4d, 4> rows{dh(0, 0, r, 0), dh(q(0), 0, d1, -M_PI / 2), dh(q(1), 0, d2, 0),
                                              dh(q(2), 0, d3, 0)};
    Eigen::Matrix4d A = Eigen::Matrix4d::Identity();
    for (int f = 0; f < 4; ++f) {
      A = A * rows[static_cast<std::size_t>(f)];
      CHECK((poses.R(f) - A.topLeftCorner<3, 3>()).norm() < 1e-12);
      CHECK((poses.o(f) - A.topRightCorner<3, 1>()).norm() < 1e-12);
    }
  }
}

}  // namespace test_frame_transforms
