slipstream_library(geometry
  SOURCES cyclic_tridiagonal.cc periodic_spline.cc closed_curve.cc frenet_frame.cc polyline.cc
          sampled_frenet.cc smoothing_spline.cc
  DEPS slipstream_common nanoflann::nanoflann Eigen3::Eigen)

slipstream_test(cyclic_tridiagonal_test SOURCES cyclic_tridiagonal_test.cc DEPS slipstream_geometry)
slipstream_test(periodic_spline_test SOURCES periodic_spline_test.cc DEPS slipstream_geometry)
slipstream_test(closed_curve_test SOURCES closed_curve_test.cc DEPS slipstream_geometry)
slipstream_test(frenet_frame_test SOURCES frenet_frame_test.cc DEPS slipstream_geometry)
slipstream_test(polyline_test SOURCES polyline_test.cc DEPS slipstream_geometry)
slipstream_test(smoothing_spline_test SOURCES smoothing_spline_test.cc DEPS slipstream_geometry)
slipstream_test(sampled_frenet_test SOURCES sampled_frenet_test.cc DEPS slipstream_geometry)
