#pragma once
/// @file analysis/posture_gravity.hpp
/// The passive row g_s of the gravity vector, and the gravity Jacobian, at a
/// reference posture with two coordinates set: q[passive] = s,
/// q[coordinate] = c, the others frozen. The static-balance curve
/// g_s(s, c) = 0 is written on it in either chart: by the tilt s
/// (balance_constraint.hpp) and by the constrained coordinate c
/// (regular_balance_curve.hpp).

#include <memory>
#include <stdexcept>
#include <string>

#include "tripodyn/data.hpp"
#include "tripodyn/linearization.hpp"

namespace tripodyn::analysis {

template <DifferentiableModel M>
class PostureGravity {
 public:
  using Vec = Vector<M>;
  using Mat = Matrix<M>;

  /// `who` names the curve in the error for bad indices.
  PostureGravity(const typename M::Params& p, int passive, const Vec& q_ref, int coordinate, const std::string& who)
      : data_(std::make_shared<Data<M>>(p)), passive_(passive), coordinate_(coordinate), q_(q_ref) {
    if (passive < 0 || passive >= M::nq || coordinate < 0 || coordinate >= M::nq || passive == coordinate)
      throw std::invalid_argument(who + ": bad passive or constrained coordinate index");
  }

  int passive() const noexcept { return passive_; }
  int coordinate() const noexcept { return coordinate_; }

  /// g_s with q[passive] = s, q[coordinate] = c.
  double g_s(double s, double c) const {
    const Vec q = configuration(s, c);
    Vec g;
    compute_trig(*data_, q);
    M::gravity(data_->trig, q.data(), data_->constants(), g.data());
    return g[passive_];
  }

 protected:
  /// The reference posture with q[passive] = s and q[coordinate] = c.
  Vec configuration(double s, double c) const {
    Vec q = q_;
    q[passive_] = s;
    q[coordinate_] = c;
    return q;
  }

  /// ∂g/∂q there (the emitted gravity_derivative).
  Mat gravity_jacobian(double s, double c) const {
    const Vec q = configuration(s, c);
    Mat dg;
    compute_trig(*data_, q);
    M::gravity_derivative(data_->trig, q.data(), data_->constants(), dg.data());
    return dg;
  }

  std::shared_ptr<Data<M>> data_;
  int passive_, coordinate_;
  Vec q_;
};

}  // namespace tripodyn::analysis
