# expect: 'tasks.1.joint': expected a joint number from 1 to 7
case: T
robot:
  urdf: ../../../models/iiwa14_pen.urdf
  start_q_deg: [0, 58.9, 0, -82.35, 0, 38.75, 0]
tasks:
  - type: tip_position
  - type: joint_tracking
    joint: 0
