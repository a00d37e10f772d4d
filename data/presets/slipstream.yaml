# This project's stack: the predictive planner on tracked cars (the map's ground under them)
# instead of the paper's lane-switch rules, speed profiles from the car's own g-g-v envelope (98 %
# of it), the dynamic bicycle MPC (allowed 5 m/s² of lateral correction around its feedforward, the
# paper's kinematic one 4), the lateral nudge (for planning.strategy=paper) and a filtered
# odometry. Every other key is the paper stack's (docs/config.md). Why each:
# docs/experiments/predictive.md, docs/vehicle-envelope.md, docs/experiments/dynamic-mpc.md,
# docs/experiments/lateral-nudge.md and docs/experiments/odometry-filter.md.
name: slipstream
planning:
  strategy: predictive
  lines:
    speed_model: envelope
    grip_scale: 0.98
  nudge:
    enabled: true
control:
  mpc:
    model: dynamic
    lateral_correction_accel: 5
perception:
  map_ground:
    faces:
      # A car's bottom in front of the road found at range (the default since the eleventh pass)
      # tracks more cars, but raced no better: seeds 1–200 at 0.02 and 0.7 s, 395 of 400 clean
      # against 395 and 1564 cars passed against 1562, while the training race at 0.02 s was
      # 100.548 s against 100.488 s (docs/experiments/tracking.md, "Eleventh pass").
      min_step: 0
  detector:
    # Two-point clusters track far cars better (the default) but the predictive planner raced
    # no better on them: seeds 1–200, 395 of 400 races clean against 395 and 1550 cars passed
    # against 1562 with three (docs/experiments/tracking.md, "Ninth pass").
    min_points: 3
  tracker:
    # A few points measuring the lateral offset loosely (the default since the tenth pass) track
    # better, but raced no better: seeds 1–200 at 0.02 and 0.7 s, 397 of 400 clean against 395
    # and 1563 cars passed against 1562, while the training race lost a pass (103.262 s, 3/5,
    # at 0.02 s; docs/experiments/tracking.md, "Tenth pass").
    sparse_points: 0
degraded:
  odometry_filter_gain: 0.3
