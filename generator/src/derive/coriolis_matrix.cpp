// Christoffel-form Coriolis matrix (docs/model-definitions.md, thesis eq. 2.15 and [37]):
// C_kj = sum_i 1/2 (dD_kj/dq_i + dD_ki/dq_j - dD_ij/dq_k) qd_i.
// dD/dq by forward differentiation through the program that built D.

#include "tripodyn/gen/algorithms.hpp"

#include <fmt/format.h>

namespace tripodyn::gen {

using GiNaC::ex;

std::vector<ex> coriolis_matrix(const SymbolicTree& tree, Program& prog, const std::vector<ex>& D) {
  const auto nq = static_cast<std::size_t>(tree.nq());
  // dD[i][(a,b)] = dD_ab / dq_i, symmetric in (a, b)
  std::vector<std::vector<ex>> dD(nq, std::vector<ex>(nq * nq, 0));
  for (std::size_t i = 0; i < nq; ++i) {
    const GiNaC::exmap rates = coordinate_rates(tree, static_cast<int>(i));
    const std::string key = fmt::format("q{}", i);
    for (std::size_t a = 0; a < nq; ++a)
      for (std::size_t b = a; b < nq; ++b)
        dD[i][a * nq + b] = dD[i][b * nq + a] = prog.define(prog.derivative(D[a * nq + b], key, rates));
  }
  std::vector<ex> C(nq * nq, 0);
  for (std::size_t k = 0; k < nq; ++k)
    for (std::size_t j = 0; j < nq; ++j) {
      ex sum = 0;
      for (std::size_t i = 0; i < nq; ++i) {
        const ex gamma = dD[i][k * nq + j] + dD[j][k * nq + i] - dD[k][i * nq + j];
        if (!gamma.is_zero()) sum += prog.define(gamma / 2) * tree.in.qd[i];
      }
      C[k * nq + j] = prog.define(sum);
    }
  return C;
}

}  // namespace tripodyn::gen
