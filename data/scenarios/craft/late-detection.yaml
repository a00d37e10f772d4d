# Issue 20's race-craft failures, category "hidden car": a car the sensor sees late. Generated
# scenario seed 10 (`slipstream scenario generate --seed 10`), kept as it was drawn. At the exit of
# turn 2 npc5 runs at 33.8 m/s in the center lane while the ego comes at 47 m/s on the optimized
# line, which crosses into that lane there. With the ray-ground filter the detector found nothing on
# npc5 beyond 31 m in the banked turn, the tracker first had it 23 m ahead, and at 0.7 s of latency
# the predictive strategy hit it at 31.7 s; with the map's ground (what `perception.ground_method:
# auto` gives that strategy) it is tracked from 45 m and the race is clean
# (docs/experiments/predictive.md, step 7; src/race/race_craft_regression_test.cc).
name: craft-late-detection
map: builtin:ims
vehicle: builtin:dallara-av21
seed: 10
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
      speed: [[0, 5], [100, 40.823]]
      lane_changes:
        - {at: 2243.57, offset: 0, length: 150}
    length: 4.9
    width: 1.9
  - name: npc2
    lane:
      start_s: 202.35
      offset: 0
      laps: 1.3
      speed: [[0, 5], [100, 34.187]]
      lane_changes:
        - {at: 2542.825, offset: 4.5, length: 150}
    length: 4.9
    width: 1.9
  - name: npc3
    lane:
      start_s: 202.35
      offset: -5
      laps: 1.3
      speed: [[0, 5], [100, 36.197], [1312.609, 36.197], [1412.609, 40.241]]
    length: 4.9
    width: 1.9
  - name: npc4
    lane:
      start_s: 187.55
      offset: 4.5
      laps: 1.3
      speed: [[0, 5], [100, 39.819]]
      lane_changes:
        - {at: 2408.495, offset: 0, length: 150}
    length: 4.9
    width: 1.9
  - name: npc5
    lane:
      start_s: 187.55
      offset: 0
      laps: 1.3
      speed: [[0, 5], [100, 33.778]]
      lane_changes:
        - {at: 1715.178, offset: -5, length: 150}
    length: 4.9
    width: 1.9
