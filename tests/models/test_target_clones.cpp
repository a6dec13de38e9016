// The emitted functions exist twice, for the baseline ISA and for AVX2, and
// the loader picks one by the CPU (generated code, TRIPODYN_EMITTED). Both
// must give the same bits: the AVX2 clone does the same IEEE operations in
// the same order (no FMA). Here the dispatched build (the AVX2 clone on a CPU
// that has AVX2) is compared with a build of the same generated source
// without clones (baseline_model.cpp), every output, with ==.

#include <catch2/catch.hpp>

#include <bit>
#include <cstdint>
#include <random>
#include <vector>

#include "all_outputs.hpp"
#include "leg3.hpp"
#include "tripod12.hpp"
#include "tripod15.hpp"

namespace tripodyn::test {
std::vector<double> baseline_outputs_leg3(const double* q, const double* qd, const double* qdd);
std::vector<double> baseline_outputs_tripod15(const double* q, const double* qd, const double* qdd);
std::vector<double> baseline_outputs_tripod12(const double* q, const double* qd, const double* qdd);
}  // namespace tripodyn::test

namespace {

using tripodyn::test::all_outputs;

template <class M, class Baseline>
void check_same_bits(Baseline baseline) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int trial = 0; trial < 50; ++trial) {
    double q[M::nq], qd[M::nq], qdd[M::nq];
    for (int i = 0; i < M::nq; ++i) {
      q[i] = u(rng);
      qd[i] = u(rng);
      qdd[i] = u(rng);
    }
    const std::vector<double> dispatched = all_outputs<M>(q, qd, qdd), reference = baseline(q, qd, qdd);
    REQUIRE(dispatched.size() == reference.size());
    int differing = 0;
    for (std::size_t i = 0; i < dispatched.size(); ++i)
      differing += std::bit_cast<std::uint64_t>(dispatched[i]) != std::bit_cast<std::uint64_t>(reference[i]);
    INFO(M::name << ", trial " << trial << ": " << dispatched.size() << " outputs");
    CHECK(differing == 0);
  }
}

}  // namespace

TEST_CASE("the AVX2 clones of the emitted functions give the baseline's bits", "[generated]") {
#if defined(__GNUC__) && defined(__x86_64__)
  if (!__builtin_cpu_supports("avx2")) WARN("this CPU has no AVX2: both builds run the baseline, the check is vacuous");
#endif
  check_same_bits<tripodyn::models::leg3>(tripodyn::test::baseline_outputs_leg3);
  check_same_bits<tripodyn::models::tripod15>(tripodyn::test::baseline_outputs_tripod15);
  check_same_bits<tripodyn::models::tripod12>(tripodyn::test::baseline_outputs_tripod12);
}
