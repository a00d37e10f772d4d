#include "optim/admm_qp.h"

#include <gtest/gtest.h>

#include <random>

namespace slipstream {
namespace {

TEST(AdmmQpTest, MatchesTheClosedFormOfABoxProblem) {
  // Separable: x_i = clamp(−f_i / h_i, l_i, u_i).
  SparseQp qp;
  qp.hessian = Eigen::Vector3d(1.0, 4.0, 100.0).asDiagonal();
  qp.linear = Eigen::Vector3d(-3.0, 2.0, -50.0);
  qp.constraints = Eigen::Matrix3d::Identity().sparseView();
  qp.lower = Eigen::Vector3d(-1.0, -1.0, -1.0);
  qp.upper = Eigen::Vector3d(1.0, 1.0, 1.0);
  AdmmQpSolver solver({.max_iterations = 5000, .tolerance = 1e-8});
  Eigen::VectorXd x, z, y;
  const AdmmSummary s = solver.Solve(qp, x, z, y);
  ASSERT_EQ(s.status, AdmmStatus::kSolved) << s.message;
  EXPECT_NEAR(x[0], 1.0, 1e-6);
  EXPECT_NEAR(x[1], -0.5, 1e-6);
  EXPECT_NEAR(x[2], 0.5, 1e-6);
}

TEST(AdmmQpTest, SatisfiesKktOnRandomProblemsWithGeneralRows) {
  std::mt19937 rng(3);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 20; ++trial) {
    const int n = 6, m = 9;
    Eigen::MatrixXd a(n, n), c(m, n);
    for (int i = 0; i < n * n; ++i) a.data()[i] = normal(rng);
    for (int i = 0; i < m * n; ++i) c.data()[i] = normal(rng);
    SparseQp qp;
    qp.hessian = a.transpose() * a + Eigen::MatrixXd::Identity(n, n);
    qp.linear = Eigen::VectorXd::NullaryExpr(n, [&] { return 3.0 * normal(rng); });
    qp.constraints = c.sparseView();
    qp.lower = Eigen::VectorXd::Constant(m, -1.0);
    qp.upper = Eigen::VectorXd::Constant(m, 1.0);
    AdmmQpSolver solver({.max_iterations = 20000, .tolerance = 1e-9});
    Eigen::VectorXd x, z, y;
    const AdmmSummary s = solver.Solve(qp, x, z, y);
    ASSERT_EQ(s.status, AdmmStatus::kSolved) << trial;
    // Stationarity, feasibility, complementarity (y > 0 only on the upper bound, < 0 on the lower).
    const Eigen::VectorXd cx = c * x;
    EXPECT_LT((qp.hessian * x + qp.linear + c.transpose() * y).lpNorm<Eigen::Infinity>(), 1e-5);
    for (int i = 0; i < m; ++i) {
      EXPECT_LE(cx[i], 1.0 + 1e-5);
      EXPECT_GE(cx[i], -1.0 - 1e-5);
      if (y[i] > 1e-6) {
        EXPECT_NEAR(cx[i], 1.0, 1e-4);
      }
      if (y[i] < -1e-6) {
        EXPECT_NEAR(cx[i], -1.0, 1e-4);
      }
    }
  }
}

TEST(AdmmQpTest, AWarmStartFromTheSolutionStopsAtOnce) {
  SparseQp qp;
  qp.hessian = Eigen::Matrix2d::Identity() * 2.0;
  qp.linear = Eigen::Vector2d(-10.0, 1.0);
  qp.constraints = Eigen::Matrix2d::Identity().sparseView();
  qp.lower = Eigen::Vector2d(-1.0, -1.0);
  qp.upper = Eigen::Vector2d(1.0, 1.0);
  AdmmQpSolver solver;
  Eigen::VectorXd x, z, y;
  const AdmmSummary cold = solver.Solve(qp, x, z, y);
  const AdmmSummary warm = solver.Solve(qp, x, z, y);
  ASSERT_EQ(warm.status, AdmmStatus::kSolved);
  EXPECT_LE(warm.iterations, 5);
  EXPECT_LT(warm.iterations, cold.iterations);
}

TEST(AdmmQpTest, OneSolverFollowsAChangedConstraintMatrix) {
  // The solver keeps C's sparsity from one solve to the next; a different C must be read anew.
  SparseQp qp;
  qp.hessian = Eigen::Matrix2d::Identity();
  qp.linear = Eigen::Vector2d(-4.0, -4.0);
  qp.constraints = Eigen::Matrix2d::Identity().sparseView();
  qp.lower = Eigen::Vector2d(-1.0, -1.0);
  qp.upper = Eigen::Vector2d(1.0, 1.0);
  AdmmQpSolver solver({.max_iterations = 5000, .tolerance = 1e-8});
  Eigen::VectorXd x, z, y;
  ASSERT_EQ(solver.Solve(qp, x, z, y).status, AdmmStatus::kSolved);
  EXPECT_NEAR(x[0], 1.0, 1e-5);
  EXPECT_NEAR(x[1], 1.0, 1e-5);
  // Now x0 + x1 ≤ 1 and x1 ≥ −1: the optimum is (0.5, 0.5).
  qp.constraints = (Eigen::Matrix2d() << 1.0, 1.0, 0.0, 1.0).finished().sparseView();
  x.resize(0);
  ASSERT_EQ(solver.Solve(qp, x, z, y).status, AdmmStatus::kSolved);
  EXPECT_NEAR(x[0], 0.5, 1e-5);
  EXPECT_NEAR(x[1], 0.5, 1e-5);
}

TEST(AdmmQpTest, StoredZerosAndAnUncompressedMatrixGiveTheSameSolution) {
  // C's stored entries are its pattern; an explicit zero in it must not change the answer, nor
  // must a matrix that is not in compressed form.
  SparseQp qp;
  qp.hessian = Eigen::Matrix3d::Identity();
  qp.linear = Eigen::Vector3d(-4.0, -4.0, 1.0);
  qp.lower = Eigen::Vector3d::Constant(-1.0);
  qp.upper = Eigen::Vector3d::Constant(1.0);
  // Rows x0 + x1, x1, x2 (and a stored 0 for x2 in the first row, inserted out of order).
  Eigen::SparseMatrix<double, Eigen::RowMajor> c(3, 3);
  c.insert(0, 0) = 1.0;
  c.insert(0, 2) = 0.0;
  c.insert(0, 1) = 1.0;
  c.insert(1, 1) = 1.0;
  c.insert(2, 2) = 1.0;
  ASSERT_FALSE(c.isCompressed());
  qp.constraints = c;
  AdmmQpSolver with_zero({.max_iterations = 5000, .tolerance = 1e-9});
  Eigen::VectorXd x, z, y;
  ASSERT_EQ(with_zero.Solve(qp, x, z, y).status, AdmmStatus::kSolved);
  qp.constraints = Eigen::Matrix3d(c).sparseView();
  ASSERT_EQ(qp.constraints.nonZeros(), 4);
  AdmmQpSolver without({.max_iterations = 5000, .tolerance = 1e-9});
  Eigen::VectorXd x2, z2, y2;
  ASSERT_EQ(without.Solve(qp, x2, z2, y2).status, AdmmStatus::kSolved);
  // x0 + x1 ≤ 1 with x0 = x1 by symmetry; x2 = −1 at its bound.
  EXPECT_NEAR(x[0], 0.5, 1e-6);
  EXPECT_NEAR(x[1], 0.5, 1e-6);
  EXPECT_NEAR(x[2], -1.0, 1e-6);
  EXPECT_LT((x - x2).lpNorm<Eigen::Infinity>(), 1e-6);
}

TEST(AdmmQpTest, RejectsInconsistentProblems) {
  SparseQp qp;
  qp.hessian = Eigen::Matrix2d::Identity();
  qp.linear = Eigen::Vector2d::Zero();
  qp.constraints = Eigen::Matrix2d::Identity().sparseView();
  qp.lower = Eigen::Vector2d(1.0, 0.0);
  qp.upper = Eigen::Vector2d(0.0, 1.0);
  AdmmQpSolver solver;
  Eigen::VectorXd x, z, y;
  const AdmmSummary s = solver.Solve(qp, x, z, y);
  EXPECT_EQ(s.status, AdmmStatus::kInvalidInput);
  EXPECT_EQ(s.message, "lower bound above upper bound in constraint row 0");
  qp.lower = Eigen::Vector2d(0.0, 0.0);
  qp.constraints.coeffRef(1, 1) = NAN;
  const AdmmSummary nan = solver.Solve(qp, x, z, y);
  EXPECT_EQ(nan.status, AdmmStatus::kInvalidInput);
  EXPECT_EQ(nan.message, "non-finite entry in H, f or C");
  qp.constraints.resize(3, 2);
  EXPECT_EQ(solver.Solve(qp, x, z, y).message, "dimensions of H, f, C and the bounds differ");
}

}  // namespace
}  // namespace slipstream
