slipstream_library(stack
  SOURCES agent.cc stack_params.cc degraded_mode.cc
  DEPS slipstream_perception slipstream_planning slipstream_control slipstream_raceline
       slipstream_track slipstream_msgs slipstream_common fmt::fmt)

slipstream_test(delay_queue_test SOURCES delay_queue_test.cc DEPS slipstream_stack)
slipstream_test(degraded_mode_test SOURCES degraded_mode_test.cc DEPS slipstream_stack)
