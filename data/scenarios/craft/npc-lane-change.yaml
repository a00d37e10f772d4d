# Issue 20's race-craft failures, category "lane change by the NPC". Generated scenario seed 36
# (`slipstream scenario generate --seed 36`), kept as it was drawn. At 57.9 s (0.7 s latency) the
# ego at 47 m/s in the outer lane had npc5 14 m ahead at 40 m/s in the center lane, predicted to
# move across into the outer one at about 2.2 m/s; with `planning.predictive.rollout.
# follow_moving_in=false` the car is followed only once it is in the ego's corridor, the gap
# keeping braked at 58.9 s and the ego hit it at 59.2 s. Followed from when it starts across
# (the default), the race is clean (docs/experiments/predictive.md step 11;
# src/race/race_craft_regression_test.cc).
name: craft-npc-lane-change
map: builtin:ims
vehicle: builtin:dallara-av21
seed: 36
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
      speed: [[0, 5], [100, 43.928]]
    length: 4.9
    width: 1.9
  - name: npc2
    lane:
      start_s: 202.35
      offset: 0
      laps: 1.3
      speed: [[0, 5], [100, 45.637]]
    length: 4.9
    width: 1.9
  - name: npc3
    lane:
      start_s: 202.35
      offset: -5
      laps: 1.3
      speed: [[0, 5], [100, 41.29]]
    length: 4.9
    width: 1.9
  - name: npc4
    lane:
      start_s: 187.55
      offset: 4.5
      laps: 1.3
      speed: [[0, 5], [100, 31.484]]
    length: 4.9
    width: 1.9
  - name: npc5
    lane:
      start_s: 187.55
      offset: 0
      laps: 1.3
      speed: [[0, 5], [100, 40.121]]
      lane_changes:
        - {at: 2130.508, offset: -5, length: 150}
    length: 4.9
    width: 1.9
