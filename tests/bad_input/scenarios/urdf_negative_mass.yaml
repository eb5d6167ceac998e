# expect: link 'iiwa_link_2' <inertial>: mass must be >= 0
case: T
robot:
  urdf: ../urdf/negative_mass.urdf
  start_q_deg: [0, 58.9, 0, -82.35, 0, 38.75, 0]
tasks:
  - type: tip_position
