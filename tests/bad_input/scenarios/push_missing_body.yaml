# expect: 'pushes.0.body': required key is missing
case: T
robot:
  urdf: ../../../models/iiwa14_pen.urdf
  start_q_deg: [0, 58.9, 0, -82.35, 0, 38.75, 0]
tasks:
  - type: tip_position
  - type: maxwell
pushes:
  - {start_s: 1, force_n: [0, 50, 0]}
