# This project's stack: the paper's with the dynamic bicycle MPC, more of the tires' grip in the
# speed profiles, the lateral nudge and a filtered odometry. Every other key is the paper stack's
# (docs/config.md). Why each: docs/experiments/dynamic-mpc.md, docs/experiments/lateral-nudge.md and
# docs/experiments/odometry-filter.md.
name: slipstream
planning:
  lines:
    grip_scale: 0.9
  nudge:
    enabled: true
control:
  mpc:
    model: dynamic
degraded:
  odometry_filter_gain: 0.3
