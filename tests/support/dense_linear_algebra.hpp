#pragma once
// Dense linear algebra for the tests' independent references, on dynamic-size
// matrices and compiled once (dense_linear_algebra.cpp, in tripodyn_catch_main).
// Eigen's decompositions are heavy templates: instantiated for every fixed
// size a test uses (12x12, 15x15, 3x3, ...) in every file, they were half of
// a test file's compile time. A fixed-size argument converts to MatrixXd,
// and the result assigns back to a fixed-size one.

#include <Eigen/Core>

namespace tripodyn::testing {

/// Smallest eigenvalue of the symmetric matrix A (its lower triangle is read).
double min_symmetric_eigenvalue(const Eigen::MatrixXd& A);
/// Eigenvalues of a general square matrix.
Eigen::VectorXcd eigenvalues(const Eigen::MatrixXd& A);

/// A⁻¹ B for a symmetric A by LDLᵀ (Eigen's LDLT: positive or negative semidefinite A).
Eigen::MatrixXd ldlt_solve(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B);
/// A⁻¹ B by LU with partial pivoting (A invertible).
Eigen::MatrixXd partial_lu_solve(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B);
/// A⁻¹ B by LU with full pivoting (the most robust square solve).
Eigen::MatrixXd full_lu_solve(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B);
/// A X = B by LU with full pivoting, and whether A is invertible (Eigen's rank threshold).
struct FullLuSolution {
  Eigen::MatrixXd x;
  bool invertible = false;
};
FullLuSolution full_lu_solve_checked(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B);
/// A⁻¹ by LU with full pivoting.
Eigen::MatrixXd full_lu_inverse(const Eigen::MatrixXd& A);
/// A basis of A's null space (columns), by LU with full pivoting.
Eigen::MatrixXd null_space(const Eigen::MatrixXd& A);
/// The least-squares (or exact) solution of A X = B by QR with column pivoting.
Eigen::MatrixXd qr_solve(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B);

}  // namespace tripodyn::testing
