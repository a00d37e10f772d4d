# Issue 20's race-craft failures, category "hidden car": a car the sensor sees late. Generated
# scenario seed 11 (`slipstream scenario generate --seed 11`), kept as it was drawn. At the exit of
# turn 2 npc1 runs at 33 m/s 4.5 m left of the centreline, where the optimized line the ego follows
# at 45 m/s passes. With the ray-ground filter the planner first had a track of it 7.9 m ahead
# (the scan of 32.4 s, delivered at 33.1 s at 0.7 s of latency), every candidate failed, and the
# ego hit it at 33.4 s; with the map's ground (what `perception.ground_method: auto` gives the
# predictive strategy) the planner moved to the outer lane from the scan of 30.3 s and the race is
# clean (docs/experiments/predictive.md, steps 7 and 9; src/race/race_craft_regression_test.cc).
# Seed 10 was this category's scenario until step 9's planner raced it clean on either ground.
name: craft-late-detection
map: builtin:ims
vehicle: builtin:dallara-av21
seed: 11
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
      speed: [[0, 5], [100, 32.983]]
      lane_changes:
        - {at: 2535.61, offset: 0, length: 150}
    length: 4.9
    width: 1.9
  - name: npc2
    lane:
      start_s: 202.35
      offset: 0
      laps: 1.3
      speed: [[0, 5], [100, 45.695], [746.513, 45.695], [846.513, 45.928]]
      lane_changes:
        - {at: 1310.992, offset: 4.5, length: 150}
    length: 4.9
    width: 1.9
  - name: npc3
    lane:
      start_s: 202.35
      offset: -5
      laps: 1.3
      speed: [[0, 5], [100, 37.78], [719.655, 37.78], [819.655, 40.95]]
    length: 4.9
    width: 1.9
  - name: npc4
    lane:
      start_s: 187.55
      offset: 4.5
      laps: 1.3
      speed: [[0, 5], [100, 30.85]]
    length: 4.9
    width: 1.9
  - name: npc5
    lane:
      start_s: 187.55
      offset: 0
      laps: 1.3
      speed: [[0, 5], [100, 37.805]]
      lane_changes:
        - {at: 3230.062, offset: -5, length: 150}
    length: 4.9
    width: 1.9
