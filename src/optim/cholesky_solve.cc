#include "optim/cholesky_solve.h"

namespace slipstream {

void SolveCholesky(const Eigen::MatrixXd& l, const Eigen::VectorXd& inverse_diagonal,
                   Eigen::VectorXd& v_in_out) {
  const Eigen::Index n = l.rows();
  double* v = v_in_out.data();
  const double* d = inverse_diagonal.data();
  const auto column = [&](Eigen::Index j) { return l.data() + j * n; };
  // Forward: L w = b.
  Eigen::Index j = 0;
  for (; j + 3 < n; j += 4) {
    const double* c0 = column(j);
    const double* c1 = column(j + 1);
    const double* c2 = column(j + 2);
    const double* c3 = column(j + 3);
    const double w0 = v[j] * d[j];
    const double w1 = (v[j + 1] - w0 * c0[j + 1]) * d[j + 1];
    const double w2 = (v[j + 2] - w0 * c0[j + 2] - w1 * c1[j + 2]) * d[j + 2];
    const double w3 = (v[j + 3] - w0 * c0[j + 3] - w1 * c1[j + 3] - w2 * c2[j + 3]) * d[j + 3];
    v[j] = w0;
    v[j + 1] = w1;
    v[j + 2] = w2;
    v[j + 3] = w3;
    for (Eigen::Index i = j + 4; i < n; ++i) {
      v[i] -= (w0 * c0[i] + w1 * c1[i]) + (w2 * c2[i] + w3 * c3[i]);
    }
  }
  for (; j < n; ++j) {
    const double wj = v[j] * d[j];
    v[j] = wj;
    const double* c = column(j);
    for (Eigen::Index i = j + 1; i < n; ++i) v[i] -= wj * c[i];
  }
  // Backward: Lᵀ x = w (row j of Lᵀ is column j of L), from the last row up.
  j = n - 1;
  for (; j >= 3; j -= 4) {
    const double* c0 = column(j);
    const double* c1 = column(j - 1);
    const double* c2 = column(j - 2);
    const double* c3 = column(j - 3);
    double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
    for (Eigen::Index i = j + 1; i < n; ++i) {
      const double x = v[i];
      s0 += c0[i] * x;
      s1 += c1[i] * x;
      s2 += c2[i] * x;
      s3 += c3[i] * x;
    }
    const double x0 = (v[j] - s0) * d[j];
    const double x1 = (v[j - 1] - s1 - c1[j] * x0) * d[j - 1];
    const double x2 = (v[j - 2] - s2 - c2[j] * x0 - c2[j - 1] * x1) * d[j - 2];
    const double x3 = (v[j - 3] - s3 - c3[j] * x0 - c3[j - 1] * x1 - c3[j - 2] * x2) * d[j - 3];
    v[j] = x0;
    v[j - 1] = x1;
    v[j - 2] = x2;
    v[j - 3] = x3;
  }
  for (; j >= 0; --j) {
    const double* c = column(j);
    double s = 0.0;
    for (Eigen::Index i = j + 1; i < n; ++i) s += c[i] * v[i];
    v[j] = (v[j] - s) * d[j];
  }
}

}  // namespace slipstream
