# expect: 'hands.0.force_n': a press of 30 N into 500 N/m (stiffness_n_m) needs 60 mm of the hand's tissue; at most 50 mm
case: T
robot:
  urdf: ../../../models/iiwa14_pen.urdf
  start_q_deg: [0, 58.9, 0, -82.35, 0, 38.75, 0]
tasks:
  - type: tip_position
  - type: maxwell
hands:
  - {kind: press, body: iiwa_link_4, direction: [0, 1, 0], start_s: 1, force_n: 30,
     stiffness_n_m: 500}
