# Quadratic programming: the raceline's box-constrained active set and the MPC's ADMM, with the
# triangular solves they share.
slipstream_library(optim SOURCES box_qp.cc cholesky_solve.cc admm_qp.cc DEPS Eigen3::Eigen fmt::fmt)

slipstream_test(box_qp_test SOURCES box_qp_test.cc DEPS slipstream_optim)
slipstream_test(cholesky_solve_test SOURCES cholesky_solve_test.cc DEPS slipstream_optim)
slipstream_test(admm_qp_test SOURCES admm_qp_test.cc DEPS slipstream_optim)
