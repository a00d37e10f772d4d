# The composition root: what a race takes (RaceConfig), the car's limits as the stack's
# parameters, running a race and its free lap, the result, the recorder and the sweep.
slipstream_library(race
  SOURCES vehicle_limits.cc
  DEPS slipstream_stack slipstream_sim slipstream_io slipstream_control slipstream_raceline)

slipstream_test(vehicle_limits_test SOURCES vehicle_limits_test.cc DEPS slipstream_race)
