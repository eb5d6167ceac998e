# expect: 'circle.radius_m': the circle leaves the robot's reach
case: T
robot:
  urdf: ../../../models/iiwa14_pen.urdf
  start_q_deg: [0, 58.9, 0, -82.35, 0, 38.75, 0]
tasks:
  - type: tip_position
circle:
  radius_m: 1.5
