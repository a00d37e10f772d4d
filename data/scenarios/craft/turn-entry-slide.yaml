# Issue 20's race-craft failures, category "track limit": a plan the car cannot drive. Generated
# scenario seed 31 (`slipstream scenario generate --seed 31`), kept as it was drawn. In turn 1,
# 30 m behind a car at 33 m/s, the predictive strategy moved between the inner lane and the
# optimized line (switches at 24.9, 25.3 and 27.1 s), the car went 3.6 m/s sideways at 34 m/s,
# and with `planning.predictive.rollout.overspeed_margin=100` (the check off) it ran 2.9 s beyond
# the inner limit from 27.7 s (0.02 s latency). The rollout refuses a plan whose bend the car is
# too fast for (the default margin, 1 m/s), and the race is clean (docs/experiments/predictive.md,
# steps 8, 9 and 11; src/race/race_craft_regression_test.cc). Seed 58 was this category's
# scenario until step 11's following of cars moving into the ego's corridor kept it clean without
# the check, and seed 38 before it until step 9.
name: craft-turn-entry-slide
map: builtin:ims
vehicle: builtin:dallara-av21
seed: 31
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
      speed: [[0, 5], [100, 37.625], [1677.827, 37.625], [1777.827, 33.065]]
    length: 4.9
    width: 1.9
  - name: npc2
    lane:
      start_s: 202.35
      offset: 0
      laps: 1.3
      speed: [[0, 5], [100, 47.466], [1473.456, 47.466], [1573.456, 41.596]]
    length: 4.9
    width: 1.9
  - name: npc3
    lane:
      start_s: 202.35
      offset: -5
      laps: 1.3
      speed: [[0, 5], [100, 41.164], [2402.574, 41.164], [2502.574, 41.272]]
    length: 4.9
    width: 1.9
  - name: npc4
    lane:
      start_s: 187.55
      offset: 4.5
      laps: 1.3
      speed: [[0, 5], [100, 33.294]]
    length: 4.9
    width: 1.9
  - name: npc5
    lane:
      start_s: 187.55
      offset: 0
      laps: 1.3
      speed: [[0, 5], [100, 32.948], [770.423, 32.948], [870.423, 35.076]]
    length: 4.9
    width: 1.9
