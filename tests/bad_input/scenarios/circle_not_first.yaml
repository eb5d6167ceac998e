# expect: the first level must be tip_position or tip_pose
case: T
robot:
  urdf: ../../../models/iiwa14_pen.urdf
  start_q_deg: [0, 58.9, 0, -82.35, 0, 38.75, 0]
tasks:
  - type: joint_tracking
    joint: 1
  - type: tip_position
