#include "dense_linear_algebra.hpp"

#include <Eigen/Dense>

namespace tripodyn::testing {

double min_symmetric_eigenvalue(const Eigen::MatrixXd& A) {
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(A, Eigen::EigenvaluesOnly).eigenvalues().minCoeff();
}

Eigen::VectorXcd eigenvalues(const Eigen::MatrixXd& A) { return Eigen::EigenSolver<Eigen::MatrixXd>(A, false).eigenvalues(); }

Eigen::MatrixXd ldlt_solve(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) { return A.ldlt().solve(B); }

Eigen::MatrixXd partial_lu_solve(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) { return A.partialPivLu().solve(B); }

Eigen::MatrixXd full_lu_solve(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) { return A.fullPivLu().solve(B); }

FullLuSolution full_lu_solve_checked(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(A);
  return {lu.solve(B), lu.isInvertible()};
}

Eigen::MatrixXd full_lu_inverse(const Eigen::MatrixXd& A) { return A.fullPivLu().inverse(); }

Eigen::MatrixXd null_space(const Eigen::MatrixXd& A) { return Eigen::FullPivLU<Eigen::MatrixXd>(A).kernel(); }

Eigen::MatrixXd qr_solve(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) { return A.colPivHouseholderQr().solve(B); }

}  // namespace tripodyn::testing
