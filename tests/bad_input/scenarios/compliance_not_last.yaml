# expect: a compliance level (voigt, maxwell) must be the last level
case: T
robot:
  urdf: ../../../models/iiwa14_pen.urdf
  start_q_deg: [0, 58.9, 0, -82.35, 0, 38.75, 0]
tasks:
  - type: tip_position
  - type: voigt
  - type: joint_tracking
    joint: 1
