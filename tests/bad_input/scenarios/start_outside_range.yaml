# expect: 'robot.start_q_deg': joint 2 at 130 deg is outside its range
case: T
robot:
  urdf: ../../../models/iiwa14_pen.urdf
  start_q_deg: [0, 130, 0, -82.35, 0, 38.75, 0]
tasks:
  - type: tip_position
