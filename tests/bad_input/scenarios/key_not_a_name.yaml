# expect: key_not_a_name.yaml:6: a key must be a plain name, not a list or a mapping
case: T
robot:
  urdf: ../../../models/iiwa14_pen.urdf
  start_q_deg: [0, 58.9, 0, -82.35, 0, 38.75, 0]
[tasks]: 1
tasks:
  - type: tip_position
