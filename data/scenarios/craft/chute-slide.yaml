# Issue 20's race-craft failures, category "track limit": a plan the car cannot drive. Generated
# scenario seed 38 (`slipstream scenario generate --seed 38`), kept as it was drawn. npc3 brakes
# from 46 to 31.8 m/s before turn 1 (a braking NPC); behind it in the short chute the predictive
# strategy tried one side, then the other: at 27 s a transition reversed a sideways move at 35 m/s,
# the car slid (vy 4.8 m/s), was replanned from where it was heading and ran 3 m past the inner
# limit (2.2 s off the track at 0.02 s latency). The rollout now refuses a plan whose bend the car
# is too fast for, `planning.predictive.rollout.overspeed_margin` (docs/experiments/predictive.md,
# step 8; src/race/race_craft_regression_test.cc).
name: craft-chute-slide
map: builtin:ims
vehicle: builtin:dallara-av21
seed: 38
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
      speed: [[0, 5], [100, 41.139]]
    length: 4.9
    width: 1.9
  - name: npc2
    lane:
      start_s: 202.35
      offset: 0
      laps: 1.3
      speed: [[0, 5], [100, 44.208]]
    length: 4.9
    width: 1.9
  - name: npc3
    lane:
      start_s: 202.35
      offset: -5
      laps: 1.3
      speed: [[0, 5], [100, 46.094], [669.745, 46.094], [769.745, 31.761]]
    length: 4.9
    width: 1.9
  - name: npc4
    lane:
      start_s: 187.55
      offset: 4.5
      laps: 1.3
      speed: [[0, 5], [100, 32.238]]
    length: 4.9
    width: 1.9
  - name: npc5
    lane:
      start_s: 187.55
      offset: 0
      laps: 1.3
      speed: [[0, 5], [100, 31.761]]
      lane_changes:
        - {at: 1553.674, offset: -5, length: 150}
    length: 4.9
    width: 1.9
