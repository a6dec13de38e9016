// A function of more than SplitLimits::split_above statements is emitted as a
// chain of parts that pass their shared values through an array (so that
// g++ compiles a big model in bounded time and memory, docs/build-time.md).
// The parts hold the same statements in the same order, so every output must
// have the bits of the function in one piece: here leg3 and tripod12
// generated with --split-above 40 (every function of more than 40 statements
// in parts of 4) against the bundled build, every output, with ==. (A
// function with the legs in lanes, like most of tripod15's, is never split.)

#include <catch2/catch.hpp>

#include <bit>
#include <cstdint>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "all_outputs.hpp"
#include "leg3.hpp"
#include "tripod12.hpp"

namespace tripodyn::test {
std::vector<double> split_outputs_leg3(const double* q, const double* qd, const double* qdd);
std::vector<double> split_outputs_tripod12(const double* q, const double* qd, const double* qdd);
}  // namespace tripodyn::test

namespace {

template <class M, class Split>
void check_same_bits(Split split) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int trial = 0; trial < 20; ++trial) {
    double q[M::nq], qd[M::nq], qdd[M::nq];
    for (int i = 0; i < M::nq; ++i) {
      q[i] = u(rng);
      qd[i] = u(rng);
      qdd[i] = u(rng);
    }
    const std::vector<double> whole = tripodyn::test::all_outputs<M>(q, qd, qdd), parts = split(q, qd, qdd);
    REQUIRE(whole.size() == parts.size());
    int differing = 0;
    for (std::size_t i = 0; i < whole.size(); ++i)
      differing += std::bit_cast<std::uint64_t>(whole[i]) != std::bit_cast<std::uint64_t>(parts[i]);
    INFO(M::name << ", trial " << trial << ": " << whole.size() << " outputs");
    CHECK(differing == 0);
  }
}

std::string split_source(const std::string& model) {
  std::ifstream in(std::string(TRIPODYN_SPLIT_DIR) + "/" + model + "/" + model + ".cpp");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

TEST_CASE("functions written in parts give the bits of the functions in one piece", "[generated][split]") {
  check_same_bits<tripodyn::models::leg3>(tripodyn::test::split_outputs_leg3);
  check_same_bits<tripodyn::models::tripod12>(tripodyn::test::split_outputs_tripod12);
}

TEST_CASE("the split sources are split: the comparison above is not of two equal files", "[generated][split]") {
  const std::string leg3 = split_source("leg3"), tripod12 = split_source("tripod12");
  CHECK(leg3.find("leg3_inverse_dynamics_derivatives_part3(") != std::string::npos);
  CHECK(tripod12.find("tripod12_inverse_dynamics_derivatives_part100(") != std::string::npos);
  CHECK(tripod12.find("tripod12_coriolis_matrix_part100(") != std::string::npos);
  CHECK(tripod12.find("tripod12_kinetic_energy_part1(") != std::string::npos);  // a scalar result through live
  CHECK(tripod12.find("  return live[") != std::string::npos);
}
