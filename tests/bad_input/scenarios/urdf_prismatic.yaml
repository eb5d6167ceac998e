# expect: joint 'iiwa_joint_4' on the chain to 'pen_tip' is not revolute
case: T
robot:
  urdf: ../urdf/prismatic.urdf
  start_q_deg: [0, 58.9, 0, -82.35, 0, 38.75, 0]
tasks:
  - type: tip_position
