#pragma once
/// @file python/periodic_orbit_fields.hpp
/// What find_gait and find_travelling_gait say alike about the periodic
/// orbit Newton found: whether it converged and why not, its steps and
/// residual, the section state s* (and the robot's q, q̇ there), the Floquet
/// multipliers and the Jacobian they are of, under the names of
/// `tripodyn gait --json`.

#include <pybind11/complex.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include "tripodyn/analysis/fixed_point_newton.hpp"
#include "tripodyn/gait/gait_section.hpp"
#include "tripodyn/python/results.hpp"

namespace tripodyn::python {

/// Into d: periodic, newton_reason, newton_steps, residual, section, section_q, section_qd (None where s* does
/// not lift to a stance), floquet_multipliers, stable (converged, every multiplier inside the unit circle),
/// jacobian (the multipliers' matrix, rows by rows).
template <GeneratedModel M>
void add_periodic_orbit_fields(py::dict& d, const FixedPointResult& newton, const gait::SectionCoordinates& section,
                               const Eigen::VectorXcd& multipliers, const Eigen::MatrixXd& jacobian,
                               const typename M::Params& params) {
  const auto vec = [](const auto& v) { return to_array(std::vector<double>(v.data(), v.data() + v.size())); };
  d["periodic"] = newton.converged;
  d["newton_reason"] = std::string(newton.reason);
  d["newton_steps"] = newton.iterations;
  d["residual"] = newton.residual;
  d["section"] = vec(section);
  Vector<M> q, qd;
  Data<M> data(params);
  const bool lifted = gait::section_lift<M>(section, q, qd, data);
  d["section_q"] = lifted ? py::object(vec(q)) : py::none();
  d["section_qd"] = lifted ? py::object(vec(qd)) : py::none();
  py::array_t<std::complex<double>> mu(multipliers.size());
  bool inside = multipliers.size() > 0;
  for (Eigen::Index i = 0; i < multipliers.size(); ++i) {
    mu.mutable_at(i) = multipliers(i);
    inside = inside && std::abs(multipliers(i)) < 1.0;
  }
  d["floquet_multipliers"] = mu;
  d["stable"] = newton.converged && inside;
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  py::array_t<double> dp({jacobian.rows(), jacobian.cols()});
  Eigen::Map<RowMajor>(dp.mutable_data(), jacobian.rows(), jacobian.cols()) = jacobian;
  d["jacobian"] = dp;
}

}  // namespace tripodyn::python
