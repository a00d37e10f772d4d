# The paper's failure case (§IV, "a frequent fail case"): the lane the ego switches into is blocked by
# a car it cannot see, hidden behind the car right in front of it. The ego comes down the front
# straight at 40 m/s in the outer lane (d = -3.2 m) onto car A, 20 m ahead at 30 m/s. Car B is in the
# center lane (d = +1.2 m) 85 m ahead at 30 m/s: seen from the ego's LiDAR it lies 3.4 degrees to
# the left, inside the 3.6 degrees that A's 1.9 m-wide tail covers at 15 m, so the center lane reads
# empty and the paper's rule switches into it — onto B.
name: blind-zone
map: builtin:ims
vehicle: builtin:dallara-av21
seed: 0
time_limit: 300
ego: {s: 300, d: -3.2, speed: 40}
npcs:
  - {name: A, lane: {start_s: 320, offset: -3.2, laps: 1.3, speed: 30}}
  - {name: B, lane: {start_s: 385, offset: 1.2, laps: 1.3, speed: 30}}
