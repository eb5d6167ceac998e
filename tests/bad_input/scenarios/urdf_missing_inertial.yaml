# expect: body of joint 'iiwa_joint_3' (link 'iiwa_link_3') has no mass: missing <inertial>
case: T
robot:
  urdf: ../urdf/missing_inertial.urdf
  start_q_deg: [0, 58.9, 0, -82.35, 0, 38.75, 0]
tasks:
  - type: tip_position
