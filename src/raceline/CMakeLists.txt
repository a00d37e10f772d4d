slipstream_library(raceline
  SOURCES speed_profile.cc ggv_envelope.cc shifted_line.cc min_curvature.cc min_time.cc line_evaluation.cc trajectory_csv.cc lap_time_search.cc
  DEPS slipstream_track slipstream_optim slipstream_geometry slipstream_common fmt::fmt)

slipstream_test(speed_profile_test SOURCES speed_profile_test.cc DEPS slipstream_raceline)
slipstream_test(ggv_envelope_test SOURCES ggv_envelope_test.cc DEPS slipstream_raceline)
slipstream_test(min_curvature_test SOURCES min_curvature_test.cc
                DEPS slipstream_raceline slipstream_track_test_support)
slipstream_test(line_evaluation_test SOURCES line_evaluation_test.cc
                DEPS slipstream_raceline slipstream_track_test_support)
slipstream_test(trajectory_csv_test SOURCES trajectory_csv_test.cc DEPS slipstream_raceline)
slipstream_test(lap_time_search_test SOURCES lap_time_search_test.cc
                DEPS slipstream_raceline slipstream_track_test_support)
slipstream_test(min_time_test SOURCES min_time_test.cc
                DEPS slipstream_raceline slipstream_track_test_support)
