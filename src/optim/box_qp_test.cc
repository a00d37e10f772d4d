#include "optim/box_qp.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>
#include <vector>

namespace slipstream {
namespace {

Eigen::SparseMatrix<double> ToSparse(const Eigen::MatrixXd& dense) {
  Eigen::SparseMatrix<double> s = dense.sparseView(0.0, 0.0);
  for (Eigen::Index i = 0; i < dense.rows(); ++i) s.coeffRef(i, i) = dense(i, i);
  s.makeCompressed();
  return s;
}

// The KKT conditions of a box QP: for each i, the gradient is zero (free), ≥ 0 (on the lower
// bound) or ≤ 0 (on the upper bound).
void ExpectKkt(const BoxQpProblem& p, const Eigen::VectorXd& x, double tolerance) {
  const Eigen::VectorXd g = p.hessian * x + p.linear;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    ASSERT_GE(x[i], p.lower[i]);
    ASSERT_LE(x[i], p.upper[i]);
    if (x[i] <= p.lower[i]) {
      EXPECT_GE(g[i], -tolerance) << i;
    } else if (x[i] >= p.upper[i]) {
      EXPECT_LE(g[i], tolerance) << i;
    } else {
      EXPECT_NEAR(g[i], 0.0, tolerance) << i;
    }
  }
}

TEST(BoxQpTest, UnconstrainedMinimumWhenBoundsAreLoose) {
  Eigen::MatrixXd h(2, 2);
  h << 4, 1, 1, 3;
  BoxQpProblem p{ToSparse(h), Eigen::Vector2d(-1, -2), Eigen::Vector2d(-10, -10),
                 Eigen::Vector2d(10, 10)};
  Eigen::VectorXd x = Eigen::Vector2d::Zero();
  BoxQpSolver solver;
  const BoxQpSummary summary = solver.Solve(p, x);
  ASSERT_EQ(summary.status, BoxQpStatus::kConverged) << summary.message;
  const Eigen::Vector2d expected = h.ldlt().solve(Eigen::Vector2d(1, 2));
  EXPECT_NEAR(x[0], expected[0], 1e-12);
  EXPECT_NEAR(x[1], expected[1], 1e-12);
  EXPECT_EQ(summary.active_bounds, 0);
}

TEST(BoxQpTest, ClampsToTheNearestCornerOfASeparableProblem) {
  // Separable: the solution is the unconstrained one clamped per coordinate.
  Eigen::MatrixXd h = Eigen::Vector3d(1, 2, 3).asDiagonal();
  BoxQpProblem p{ToSparse(h), Eigen::Vector3d(-5, 4, 0.3), Eigen::Vector3d(-1, -1, -1),
                 Eigen::Vector3d(1, 1, 1)};
  Eigen::VectorXd x = Eigen::Vector3d(0.5, 0.5, 0.5);
  BoxQpSolver solver;
  ASSERT_EQ(solver.Solve(p, x).status, BoxQpStatus::kConverged);
  EXPECT_DOUBLE_EQ(x[0], 1.0);
  EXPECT_DOUBLE_EQ(x[1], -1.0);
  EXPECT_NEAR(x[2], -0.1, 1e-12);
}

TEST(BoxQpTest, RandomProblemsSatisfyKktAndMatchActiveSetEnumeration) {
  std::mt19937 rng(7);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 50; ++trial) {
    const int n = 5;
    Eigen::MatrixXd a(n, n);
    for (int i = 0; i < n * n; ++i) a.data()[i] = normal(rng);
    const Eigen::MatrixXd h = a.transpose() * a + 0.1 * Eigen::MatrixXd::Identity(n, n);
    Eigen::VectorXd f(n);
    for (int i = 0; i < n; ++i) f[i] = 3.0 * normal(rng);
    BoxQpProblem p{ToSparse(h), f, Eigen::VectorXd::Constant(n, -0.5),
                   Eigen::VectorXd::Constant(n, 0.7)};
    Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
    BoxQpSolver solver;
    const BoxQpSummary summary = solver.Solve(p, x);
    ASSERT_EQ(summary.status, BoxQpStatus::kConverged) << summary.message;
    ExpectKkt(p, x, 1e-8);

    // Brute force: every assignment of each variable to lower / free / upper; the best feasible
    // stationary point of its face is the optimum of the convex problem.
    double best = 1e300;
    for (int code = 0; code < 243; ++code) {
      std::vector<int> kind(n);
      for (int i = 0, c = code; i < n; ++i, c /= 3) kind[i] = c % 3;
      Eigen::VectorXd y = Eigen::VectorXd::Zero(n);
      std::vector<int> free;
      for (int i = 0; i < n; ++i) {
        if (kind[i] == 0) y[i] = p.lower[i];
        if (kind[i] == 2) y[i] = p.upper[i];
        if (kind[i] == 1) free.push_back(i);
      }
      if (!free.empty()) {
        const int m = static_cast<int>(free.size());
        Eigen::MatrixXd hff(m, m);
        Eigen::VectorXd rhs(m);
        for (int r = 0; r < m; ++r) {
          rhs[r] = -f[free[r]];
          for (int i = 0; i < n; ++i) {
            if (kind[i] != 1) rhs[r] -= h(free[r], i) * y[i];
          }
          for (int c = 0; c < m; ++c) hff(r, c) = h(free[r], free[c]);
        }
        const Eigen::VectorXd yf = hff.ldlt().solve(rhs);
        bool feasible = true;
        for (int r = 0; r < m; ++r) {
          feasible = feasible && yf[r] >= p.lower[free[r]] && yf[r] <= p.upper[free[r]];
          y[free[r]] = yf[r];
        }
        if (!feasible) continue;
      }
      best = std::min(best, 0.5 * y.dot(h * y) + f.dot(y));
    }
    EXPECT_NEAR(summary.objective, best, 1e-9 * (1.0 + std::abs(best))) << "trial " << trial;
  }
}

TEST(BoxQpTest, ReusesTheSymbolicFactorizationAcrossCalls) {
  // Two QPs with one pattern, solved by one solver: both must be right (the second reuses the
  // analysed pattern, the third has a new one and must re-analyse).
  Eigen::MatrixXd h1(3, 3), h2(3, 3);
  h1 << 2, -1, 0, -1, 2, -1, 0, -1, 2;
  h2 << 5, 1, 0, 1, 5, 1, 0, 1, 5;
  BoxQpSolver solver;
  for (const Eigen::MatrixXd& h :
       {h1, h2, Eigen::MatrixXd(Eigen::Vector3d(1, 1, 1).asDiagonal())}) {
    BoxQpProblem p{ToSparse(h), Eigen::Vector3d(1, -2, 3), Eigen::Vector3d::Constant(-0.4),
                   Eigen::Vector3d::Constant(0.4)};
    Eigen::VectorXd x = Eigen::Vector3d::Zero();
    ASSERT_EQ(solver.Solve(p, x).status, BoxQpStatus::kConverged);
    ExpectKkt(p, x, 1e-9);
  }
}

// The raceline's class of problem: a cyclic fourth-difference (bending) Hessian, condition ~N⁴,
// pushed hard against a band of bounds.
BoxQpProblem BendingProblem(int n) {
  std::vector<Eigen::Triplet<double>> t;
  const double stencil[5] = {1, -4, 6, -4, 1};
  for (int i = 0; i < n; ++i) {
    for (int k = -2; k <= 2; ++k) t.emplace_back(i, (i + k + n) % n, stencil[k + 2]);
  }
  BoxQpProblem p;
  p.hessian.resize(n, n);
  p.hessian.setFromTriplets(t.begin(), t.end());
  p.hessian += 1e-9 * Eigen::SparseMatrix<double>(Eigen::VectorXd::Ones(n).asDiagonal());
  p.linear.resize(n);
  for (int i = 0; i < n; ++i) p.linear[i] = 1e-3 * std::sin(6.283185307179586 * 3 * i / n);
  p.lower = Eigen::VectorXd::Constant(n, -1.0);
  p.upper = Eigen::VectorXd::Constant(n, 1.0);
  return p;
}

TEST(BoxQpTest, SolvesIllConditionedBendingProblemsExactly) {
  const BoxQpProblem p = BendingProblem(300);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(300);
  BoxQpSolver solver;
  const BoxQpSummary cold = solver.Solve(p, x);
  ASSERT_EQ(cold.status, BoxQpStatus::kConverged) << cold.message;
  EXPECT_GT(cold.active_bounds, 0);
  ExpectKkt(p, x, 1e-12);
  // A warm start from the solution needs one factorization to confirm it.
  const BoxQpSummary warm = solver.Solve(p, x);
  ASSERT_EQ(warm.status, BoxQpStatus::kConverged);
  EXPECT_EQ(warm.iterations, 1);
  EXPECT_NEAR(warm.objective, cold.objective, 1e-12 * std::abs(cold.objective));
}

TEST(BoxQpTest, RejectsInconsistentInputWithAMessage) {
  Eigen::MatrixXd h = Eigen::Matrix2d::Identity();
  BoxQpProblem p{ToSparse(h), Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1)};
  Eigen::VectorXd x = Eigen::Vector2d::Zero();
  BoxQpSolver solver;
  const BoxQpSummary summary = solver.Solve(p, x);
  EXPECT_EQ(summary.status, BoxQpStatus::kInvalidInput);
  EXPECT_NE(summary.message.find("lower bound above upper bound at index 0"), std::string::npos);
}

TEST(BoxQpTest, ReportsAnIndefiniteHessian) {
  Eigen::MatrixXd h(2, 2);
  h << 1, 0, 0, -1;
  BoxQpProblem p{ToSparse(h), Eigen::Vector2d(0.1, 0.1), Eigen::Vector2d(-1, -1),
                 Eigen::Vector2d(1, 1)};
  Eigen::VectorXd x = Eigen::Vector2d::Zero();
  BoxQpSolver solver;
  EXPECT_EQ(solver.Solve(p, x).status, BoxQpStatus::kNotPositiveDefinite);
}

}  // namespace
}  // namespace slipstream
