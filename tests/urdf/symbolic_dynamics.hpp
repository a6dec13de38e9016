#pragma once
// D, C qd and g of a model file without compiling code for it: the generator
// derives the model in this process and GiNaC evaluates its program of
// intermediates at numbers (the emitted code is checked against exactly this
// in tests/models/test_ginac_evaluation.cpp).

#include <catch2/catch.hpp>

#include <Eigen/Dense>

#include <cmath>
#include <string>

#include "tripodyn/gen/derive.hpp"
#include "tripodyn/gen/model_parser.hpp"

namespace tripodyn::test {

struct SymbolicDynamics {
  gen::DerivedModel model;

  explicit SymbolicDynamics(const std::string& file) {
    auto parsed = gen::parse_model_file(file);
    for (const auto& d : parsed.diagnostics) UNSCOPED_INFO(d.format());
    REQUIRE(parsed.model);
    model = gen::derive(*parsed.model);
  }
  int nq() const { return static_cast<int>(model.spec.q.size()); }

  GiNaC::exmap inputs(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const {
    GiNaC::exmap m;
    const auto& in = model.tree.in;
    for (int k = 0; k < nq(); ++k) {
      const auto i = static_cast<std::size_t>(k);
      m[in.q[i]] = q[k];
      m[in.qd[i]] = qd[k];
      m[in.qdd[i]] = 0.0;
      const int t = in.trig_of_coordinate[i];
      if (t >= 0) {
        m[in.s[static_cast<std::size_t>(t)]] = std::sin(q[k]);
        m[in.c[static_cast<std::size_t>(t)]] = std::cos(q[k]);
      }
    }
    for (const auto& p : model.spec.parameters)  // baked ones too: they stay named symbols in the derivation
      m[p.symbol] = GiNaC::evalf(p.value);
    for (const auto& [symbol, v] : model.mount_values()) m[symbol] = v;  // repeated legs turn their mounts by symbols
    return m;
  }
  Eigen::VectorXd evaluate(const std::string& function, const GiNaC::exmap& values) const {
    const auto& outputs = model.function(function).outputs;
    Eigen::VectorXd out(static_cast<Eigen::Index>(outputs.size()));
    for (std::size_t k = 0; k < outputs.size(); ++k)
      out[static_cast<Eigen::Index>(k)] = model.program.evaluate(outputs[k].second, values);
    return out;
  }
  Eigen::MatrixXd D(const GiNaC::exmap& v) const { return evaluate("mass_matrix", v).reshaped(nq(), nq()); }
  Eigen::VectorXd Cqd(const GiNaC::exmap& v) const { return evaluate("coriolis_vector", v); }
  Eigen::VectorXd g(const GiNaC::exmap& v) const { return evaluate("gravity", v); }
};

inline double rel_err(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  REQUIRE(a.rows() == b.rows());
  REQUIRE(a.cols() == b.cols());
  const double scale = std::max(1.0, b.cwiseAbs().maxCoeff());
  return (a - b).cwiseAbs().maxCoeff() / scale;
}

}  // namespace tripodyn::test
