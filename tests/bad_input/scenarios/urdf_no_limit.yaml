# expect: urdfdom could not parse the URDF: Joint [iiwa_joint_6] is of type REVOLUTE but it does not specify limits
case: T
robot:
  urdf: ../urdf/no_limit.urdf
  start_q_deg: [0, 58.9, 0, -82.35, 0, 38.75, 0]
tasks:
  - type: tip_position
