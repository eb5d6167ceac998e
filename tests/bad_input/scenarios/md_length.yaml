# expect: md_length.yaml:9: 'tasks.1.Md': expected 7 numbers (one per joint of iiwa14_pen.urdf) or one number; got 2
case: T
robot:
  urdf: ../../../models/iiwa14_pen.urdf
  start_q_deg: [0, 58.9, 0, -82.35, 0, 38.75, 0]
tasks:
  - type: tip_position
  - type: maxwell
    Md: [2, 2]
