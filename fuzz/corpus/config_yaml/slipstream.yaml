# This project's stack: the paper's with the dynamic bicycle MPC, more of the tires' grip in the
# speed profiles, and the lateral nudge. Every other key is the paper stack's (docs/config.md).
# Why each: docs/experiments/dynamic-mpc.md and docs/experiments/lateral-nudge.md.
name: slipstream
planning:
  lines:
    grip_scale: 0.9
  nudge:
    enabled: true
control:
  mpc:
    model: dynamic
