#pragma once
/// @file mass_matrix_factorization.hpp
/// The L^T D L factorisation of a model's mass matrix, for solves with D
/// (forward and constrained dynamics, the impact map, the linearisation)
/// and their halves L^-T and L^-1 diag(1/d) (the contact Schur complement):
/// the model's own where it emits one (M::mass_matrix_factorize,
/// M::mass_matrix_solve and its halves: tripodyn-gen emits them for every model with a mass
/// matrix, as straight-line code fixed by its coordinate tree, with its
/// lanes and its layout of D inside the generated code), else the generic
/// TreeLtdl of sparse_ltdl.hpp on D itself, over M::parent when
/// M::has_tree_parents and the chain (dense) otherwise. Both test the
/// pivots alike (sparse_ltdl.hpp's file comment) and report the first
/// singular one, from the last coordinate down, with its coordinate.

#include <array>
#include <cstddef>
#include <type_traits>

#include <Eigen/Core>

#include "tripodyn/model_concept.hpp"
#include "tripodyn/sparse_ltdl.hpp"
#include "tripodyn/types.hpp"

namespace tripodyn {

namespace detail {
/// M::MassMatrixFactor where the model emits its factorisation.
template <class M>
struct EmittedFactor {
  struct type {};
};
template <EmitsMassMatrixFactorization M>
struct EmittedFactor<M> {
  using type = typename M::MassMatrixFactor;
};
}  // namespace detail

template <GeneratedModel M>
class MassMatrixFactorization {
 public:
  /// Whether the factorisation is the model's own (else TreeLtdl on D).
  static constexpr bool emitted = EmitsMassMatrixFactorization<M>;

  /// The parent array of the generic factorisation (the chain, dense, when
  /// the model's coordinates are not numbered from the root).
  static constexpr std::array<int, M::nq> tree() noexcept {
    if constexpr (M::has_tree_parents) {
      std::array<int, M::nq> p{};
      for (std::size_t k = 0; k < p.size(); ++k) p[k] = M::parent[k];
      return p;
    } else {
      return chain_parents<M::nq>();
    }
  }
  static_assert(!M::has_tree_parents || is_topological(M::parent),
                "M::has_tree_parents is true but M::parent is not topologically numbered (parent[k] < k)");

  /// The model's factorisation of D(q) (trig: the sines and cosines of q).
  FactorizationInfo factorize(const typename M::Trig& trig, const Vector<M>& q, const typename M::Constants& k,
                              const PivotOptions& opt = {})
    requires emitted
  {
    const int index = M::mass_matrix_factorize(trig, q.data(), k, opt.relative_tolerance, opt.reference_diagonal, factor_);
    info_ = FactorizationInfo{};
    if (index >= 0) {
      info_.status = Status::singular_mass_matrix;
      info_.index = index;
    }
    info_.pivot = factor_.pivot;
    info_.min_pivot_ratio = factor_.min_pivot_ratio;
    return info_;
  }
  /// The generic factorisation of D (its lower triangle is read).
  FactorizationInfo factorize(const Matrix<M>& D, const PivotOptions& opt = {})
    requires(!emitted)
  {
    info_ = ltdl_.factorize(D, opt);
    return info_;
  }

  /// B := D^-1 B, column by column, with a successful factorisation.
  template <class Derived>
  void solve_in_place(const Eigen::MatrixBase<Derived>& B) const {
    if constexpr (emitted) {
      emitted_in_place<&M::mass_matrix_solve>(B);
    } else {
      ltdl_.solve_in_place(B);
    }
  }
  /// D = L^T diag(d) L, so D^-1 = L^-1 diag(1/d) L^-T: B := L^-T B (the solve's first half), column by
  /// column. b^T D^-1 c = (L^-T b)^T diag(1/d) (L^-T c): a product with D^-1 between two matrices takes
  /// one half per column (the contact Schur complement, contact_schur.hpp).
  template <class Derived>
  void half_solve_in_place(const Eigen::MatrixBase<Derived>& B) const {
    if constexpr (emitted) {
      emitted_in_place<&M::mass_matrix_half_solve>(B);
    } else {
      ltdl_.half_solve_in_place(B);
    }
  }
  /// B := L^-1 diag(1/d) B (the solve's second half): after half_solve_in_place, the solve's bits.
  template <class Derived>
  void finish_solve_in_place(const Eigen::MatrixBase<Derived>& B) const {
    if constexpr (emitted) {
      emitted_in_place<&M::mass_matrix_finish_solve>(B);
    } else {
      ltdl_.finish_solve_in_place(B);
    }
  }
  /// 1 / d_k, the diagonal between the halves, of a successful factorisation.
  Vector<M> inverse_pivots() const {
    if constexpr (emitted) {
      Vector<M> v;
      M::mass_matrix_inverse_pivots(factor_, v.data());
      return v;
    } else {
      return ltdl_.inverse_pivots();
    }
  }
  Vector<M> solve(const Vector<M>& b) const {
    Vector<M> x = b;
    solve_in_place(x);
    return x;
  }
  const FactorizationInfo& info() const noexcept { return info_; }

 private:
  /// A matrix of nq rows whose columns lie contiguous in memory (col-major, unit inner stride).
  template <class Derived>
  static constexpr bool contiguous_columns = requires(Derived& d) { d.data(); } && !Derived::IsRowMajor &&
                                             Derived::InnerStrideAtCompileTime == 1 && Derived::RowsAtCompileTime == M::nq;

  /// B := f(B), column by column, for one of the model's solves f(factor, x) (in place on x).
  template <auto Solve, class Derived>
  void emitted_in_place(const Eigen::MatrixBase<Derived>& B_) const {
    auto& B = const_cast<Eigen::MatrixBase<Derived>&>(B_);  // Eigen's idiom for writable expressions
    if constexpr (std::is_same_v<Derived, Vector<M>>) {
      Solve(factor_, B.derived().data());
    } else if constexpr (contiguous_columns<Derived>) {  // in place, column by column
      for (Eigen::Index c = 0; c < B.cols(); ++c) Solve(factor_, B.derived().data() + c * B.outerStride());
    } else {
      for (Eigen::Index c = 0; c < B.cols(); ++c) {
        std::array<double, M::nq> x;
        for (int i = 0; i < M::nq; ++i) x[static_cast<std::size_t>(i)] = B(i, c);
        Solve(factor_, x.data());
        for (int i = 0; i < M::nq; ++i) B(i, c) = x[static_cast<std::size_t>(i)];
      }
    }
  }

  struct None {};
  [[no_unique_address]] std::conditional_t<emitted, None, TreeLtdl<M::nq, tree()>> ltdl_{};
  [[no_unique_address]] typename detail::EmittedFactor<M>::type factor_{};
  FactorizationInfo info_{};
};

}  // namespace tripodyn
