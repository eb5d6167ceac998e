# expect: 'robot.start_q_deg': expected a list of numbers, got "58.9" in quotes
case: T
robot:
  urdf: ../../../models/iiwa14_pen.urdf
  start_q_deg: [0, '58.9', 0, -82.35, 0, 38.75, 0]
tasks:
  - type: tip_position
