# Issue 20's race-craft failures, category "track limit": a plan the car cannot drive. Generated
# scenario seed 58 (`slipstream scenario generate --seed 58`), kept as it was drawn. Into turn 2 at
# 42 m/s the predictive strategy weaved between the outer lane and 2 m right of it (four short
# transitions in 1.5 s), the car went 2.8 m/s sideways, and the next plan asked it to slow from 42
# to 30 m/s for its bend while turning: it slid to 9.8 m right of the centreline, 2.7 s off the
# track (0.02 s latency, with `planning.predictive.rollout.overspeed_margin=100`). The rollout
# refuses a plan whose bend the car is too fast for (the default margin, 1 m/s), and the race is
# clean (docs/experiments/predictive.md, steps 8 and 9; src/race/race_craft_regression_test.cc).
# Seed 38 (the chute after turn 1) was this category's scenario until step 9's corridor change
# passed that car earlier and the slide no longer happened with or without the check.
name: craft-turn-entry-slide
map: builtin:ims
vehicle: builtin:dallara-av21
seed: 58
time_limit: 300
physics_rate: 500
contact_penalty: 5
odometry: {rate: 50, position_noise: 0, yaw_noise: 0, speed_noise: 0}
ego: {x: -15, y: -6}
npcs:
  - name: npc1
    lane:
      start_s: 202.35
      offset: 4.5
      laps: 1.3
      speed: [[0, 5], [100, 32.6], [2554.161, 32.6], [2654.161, 43.429]]
    length: 4.9
    width: 1.9
  - name: npc2
    lane:
      start_s: 202.35
      offset: 0
      laps: 1.3
      speed: [[0, 5], [100, 42.264], [869.999, 42.264], [969.999, 45.29]]
    length: 4.9
    width: 1.9
  - name: npc3
    lane:
      start_s: 202.35
      offset: -5
      laps: 1.3
      speed: [[0, 5], [100, 30.047]]
    length: 4.9
    width: 1.9
  - name: npc4
    lane:
      start_s: 187.55
      offset: 4.5
      laps: 1.3
      speed: [[0, 5], [100, 30.143]]
    length: 4.9
    width: 1.9
  - name: npc5
    lane:
      start_s: 187.55
      offset: 0
      laps: 1.3
      speed: [[0, 5], [100, 33.56]]
    length: 4.9
    width: 1.9
