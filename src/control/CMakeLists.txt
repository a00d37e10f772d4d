slipstream_library(control
  SOURCES kinematic_bicycle.cc dynamic_bicycle.cc mpc.cc pure_pursuit.cc tracking_error.cc
  DEPS slipstream_raceline slipstream_optim slipstream_msgs slipstream_geometry Eigen3::Eigen fmt::fmt)

slipstream_test(kinematic_bicycle_test SOURCES kinematic_bicycle_test.cc DEPS slipstream_control)
slipstream_test(dynamic_bicycle_test SOURCES dynamic_bicycle_test.cc DEPS slipstream_control)
slipstream_test(mpc_test SOURCES mpc_test.cc DEPS slipstream_control)
slipstream_test(pure_pursuit_test SOURCES pure_pursuit_test.cc DEPS slipstream_control)
slipstream_test(tracking_error_test SOURCES tracking_error_test.cc DEPS slipstream_control)
