# expect: 'robot.start_q_deg': required key is missing
case: T
robot:
  urdf: ../../../models/iiwa14_pen.urdf
tasks:
  - type: tip_position
