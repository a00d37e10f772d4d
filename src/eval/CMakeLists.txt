# Measuring the stack's parts against the simulator's ground truth.
slipstream_library(eval
  SOURCES perception_eval.cc sweep_summary.cc mot_metrics.cc
  DEPS slipstream_perception slipstream_sim slipstream_io)

slipstream_test(sweep_summary_test SOURCES sweep_summary_test.cc DEPS slipstream_eval)
slipstream_test(mot_metrics_test SOURCES mot_metrics_test.cc DEPS slipstream_eval)
