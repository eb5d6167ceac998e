# expect: 'pushes.0.profile': expected half_sine or constant; got 'square'
case: T
robot:
  urdf: ../../../models/iiwa14_pen.urdf
  start_q_deg: [0, 58.9, 0, -82.35, 0, 38.75, 0]
tasks:
  - type: tip_position
  - type: maxwell
pushes:
  - {start_s: 1, body: iiwa_link_4, force_n: [0, 50, 0], profile: square}
