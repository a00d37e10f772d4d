slipstream_library(optim SOURCES box_qp.cc DEPS Eigen3::Eigen fmt::fmt)

slipstream_test(box_qp_test SOURCES box_qp_test.cc DEPS slipstream_optim)
