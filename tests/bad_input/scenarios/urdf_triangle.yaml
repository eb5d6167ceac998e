# expect: link 'iiwa_link_5' <inertial>: principal moments violate the triangle inequality
case: T
robot:
  urdf: ../urdf/triangle.urdf
  start_q_deg: [0, 58.9, 0, -82.35, 0, 38.75, 0]
tasks:
  - type: tip_position
