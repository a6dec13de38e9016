// Moving and merging rigid-body inertias for the URDF importer (urdf_inertia.hpp).

#include "urdf_inertia.hpp"

#include <cmath>

namespace tripodyn::gen::urdf_detail {
namespace {

Mat3 product(const Mat3& a, const Mat3& b) {
  Mat3 c{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) c[static_cast<std::size_t>(3 * i + j)] += a[static_cast<std::size_t>(3 * i + k)] * b[static_cast<std::size_t>(3 * k + j)];
  return c;
}

/// R I Rᵀ, made exactly symmetric (the model format checks symmetry exactly).
Mat3 rotated(const Mat3& R, const Mat3& I) {
  Mat3 Rt{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) Rt[static_cast<std::size_t>(3 * i + j)] = R[static_cast<std::size_t>(3 * j + i)];
  Mat3 L = product(product(R, I), Rt);
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j) L[static_cast<std::size_t>(3 * j + i)] = L[static_cast<std::size_t>(3 * i + j)];
  return L;
}

Vec3 moved(const Mat3& R, const Vec3& p, const Vec3& x) {
  Vec3 y = p;
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) y[static_cast<std::size_t>(i)] += R[static_cast<std::size_t>(3 * i + k)] * x[static_cast<std::size_t>(k)];
  return y;
}

bool is_zero(const Vec3& v) { return v[0] == 0 && v[1] == 0 && v[2] == 0; }

}  // namespace

Mat3 rotation_from_rpy(const Vec3& rpy) {
  const double cr = std::cos(rpy[0]), sr = std::sin(rpy[0]), cp = std::cos(rpy[1]), sp = std::sin(rpy[1]);
  const double cy = std::cos(rpy[2]), sy = std::sin(rpy[2]);
  return {cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,  //
          sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,  //
          -sp,     cp * sr,                cp * cr};
}

PlacedInertial place_inertial(const Inertial& in, const std::vector<const Origin*>& chain) {
  PlacedInertial b{in.mass, in.origin.xyz, in.inertia};
  if (!is_zero(in.origin.rpy)) b.inertia = rotated(rotation_from_rpy(in.origin.rpy), in.inertia);
  for (auto o = chain.rbegin(); o != chain.rend(); ++o) {
    const Mat3 R = rotation_from_rpy((*o)->rpy);
    b.com = moved(R, (*o)->xyz, b.com);
    if (!is_zero((*o)->rpy)) b.inertia = rotated(R, b.inertia);
  }
  return b;
}

PlacedInertial merge_inertials(const std::vector<PlacedInertial>& parts) {
  if (parts.size() == 1) return parts.front();
  PlacedInertial b;
  for (const auto& p : parts) b.mass += p.mass;
  if (b.mass > 0) {
    for (const auto& p : parts)
      for (std::size_t i = 0; i < 3; ++i) b.com[i] += p.mass * p.com[i];
    for (auto& c : b.com) c /= b.mass;
  } else {
    b.com = parts.front().com;  // no mass: the point does not matter
  }
  for (const auto& p : parts) {
    const Vec3 d = {p.com[0] - b.com[0], p.com[1] - b.com[1], p.com[2] - b.com[2]};
    const double dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t j = 0; j < 3; ++j)
        b.inertia[3 * i + j] += p.inertia[3 * i + j] + p.mass * ((i == j ? dd : 0.0) - d[i] * d[j]);
  }
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = i + 1; j < 3; ++j) b.inertia[3 * j + i] = b.inertia[3 * i + j];
  return b;
}

}  // namespace tripodyn::gen::urdf_detail
