#include "optim/cholesky_solve.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <random>

namespace slipstream {
namespace {

// Every size from 1 to 13 (each remainder of the four-column blocks, with and without a full
// block) and the MPC's 60 and 100: the same solution as Eigen's LLT, and K v = b.
TEST(CholeskySolveTest, SolvesTheFactoredSystemAtEverySize) {
  std::mt19937 rng(7);
  std::normal_distribution<double> normal;
  for (const int n : {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 60, 100}) {
    Eigen::MatrixXd a(n, n);
    for (int i = 0; i < n * n; ++i) a.data()[i] = normal(rng);
    const Eigen::MatrixXd k = a.transpose() * a + 0.5 * Eigen::MatrixXd::Identity(n, n);
    const Eigen::VectorXd b = Eigen::VectorXd::NullaryExpr(n, [&] { return normal(rng); });
    const Eigen::LLT<Eigen::MatrixXd> llt(k);
    ASSERT_EQ(llt.info(), Eigen::Success);
    // Garbage above the diagonal must not be read.
    Eigen::MatrixXd l = llt.matrixLLT();
    l.triangularView<Eigen::StrictlyUpper>().setConstant(1e300);
    Eigen::VectorXd v = b;
    SolveCholesky(l, l.diagonal().cwiseInverse(), v);
    const Eigen::VectorXd expected = llt.solve(b);
    EXPECT_LT((v - expected).lpNorm<Eigen::Infinity>(),
              1e-10 * (1.0 + expected.lpNorm<Eigen::Infinity>()))
        << "n = " << n;
    EXPECT_LT((k * v - b).lpNorm<Eigen::Infinity>(), 1e-9 * (1.0 + b.lpNorm<Eigen::Infinity>()))
        << "n = " << n;
  }
}

}  // namespace
}  // namespace slipstream
