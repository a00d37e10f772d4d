#pragma once

#include <Eigen/Core>

namespace slipstream {

/// Solves L Lᵀ v = b in place, for the lower-triangular factor L of a Cholesky factorization
/// (column-major, as Eigen::LLT::matrixLLT() keeps it; only its lower triangle is read) and the
/// reciprocals of its diagonal. The ADMM QP solver calls this once per iteration on a factor it
/// reuses for many iterations, so the divisions are taken out of the substitutions once.
///
/// Both substitutions go four columns of L at a time: forward, the 4 × 4 diagonal block is solved
/// and the four columns below it are subtracted in one pass over v; backward, four dot products
/// with the solved part share their reads of v, then the 4 × 4 block. At n = 60 (the MPC's
/// horizon of 30) this ran in 0.80 µs against 1.6 µs for Eigen's LLT::solveInPlace, whose blocked
/// kernels are tuned for large n and divide on the critical path.
void SolveCholesky(const Eigen::MatrixXd& l, const Eigen::VectorXd& inverse_diagonal,
                   Eigen::VectorXd& v);

}  // namespace slipstream
