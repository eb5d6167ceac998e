# expect: 'tasks.1.type': expected one of tip_position, tip_pose, joint_tracking, voigt, maxwell; got 'spring'
case: T
robot:
  urdf: ../../../models/iiwa14_pen.urdf
  start_q_deg: [0, 58.9, 0, -82.35, 0, 38.75, 0]
tasks:
  - type: tip_position
  - type: spring
