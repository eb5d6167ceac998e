# expect: 'controller.acceleration_limits_rad_s2': expected numbers > 0
case: T
robot:
  urdf: ../../../models/iiwa14_pen.urdf
  start_q_deg: [0, 58.9, 0, -82.35, 0, 38.75, 0]
tasks:
  - type: tip_position
controller:
  acceleration_limits_rad_s2: [1, 1, 1, 1, 1, 1, -1]
