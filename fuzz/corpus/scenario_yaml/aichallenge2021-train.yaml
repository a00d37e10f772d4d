# The local/training scenario of the 3rd Japan Automotive AI Challenge (scenario.train.py beside this
# file): the ego starts last, outermost in the rear row, at Unity (-15, 0, -6) = map (-15, -6), at
# rest; five NPCs follow the competition's own recorded routes and speeds (npc1..5.csv).
name: aichallenge2021-train
map: builtin:ims
vehicle: builtin:dallara-av21
seed: 0
time_limit: 300
physics_rate: 500
contact_penalty: 5
odometry: {rate: 50, position_noise: 0, yaw_noise: 0, speed_noise: 0}
ego: {x: -15, y: -6}
npcs:
  - {name: npc1, csv: npc1.csv}
  - {name: npc2, csv: npc2.csv}
  - {name: npc3, csv: npc3.csv}
  - {name: npc4, csv: npc4.csv}
  - {name: npc5, csv: npc5.csv}
