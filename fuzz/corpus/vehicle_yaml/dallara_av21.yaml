# Dallara AV-21 (Indy Autonomous Challenge). Mass, inertia, axle positions, size, drag and downforce,
# power, steering travel/rate/delay: AWSIM racing documentation (DESIGN.md §6). Tires, friction,
# brakes and the speed governor are slipstream's choices, documented in the README ("Vehicle").
mass: 815
yaw_inertia: 800
cg_to_front_axle: 1.6785
cg_to_rear_axle: 1.2933
length: 4.9
width: 1.9
height: 1
air_density: 1.2
drag_area: 0.858
downforce_front: 0.65
downforce_rear: 1.18
rolling_resistance: 0.015
max_power: 352700
max_drive_force: 9000
max_brake_force: 16000
brake_front_share: 0.6
max_speed: 48
max_steering_angle: 0.279
max_steering_rate: 0.58
steering_delay: 0.04
steering_time_constant: 0.05
friction: 0.5
traction_margin: 0.95
kinematic_blend_low: 3
kinematic_blend_high: 6
front_tire:
  stiffness_b: 12
  shape_c: 1.5
  curvature_e: 0.3
rear_tire:
  stiffness_b: 12
  shape_c: 1.5
  curvature_e: 0.3
