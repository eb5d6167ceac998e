# expect: hand_transient_limit.yaml:12: 'hands.0.transient_limit_n': expected a limit > 0 N, got -5
case: T
robot:
  urdf: ../../../models/iiwa14_pen.urdf
  start_q_deg: [0, 58.9, 0, -82.35, 0, 38.75, 0]
tasks:
  - type: tip_position
  - type: maxwell
hands:
  - {kind: press, body: iiwa_link_4, direction: [0, 1, 0], start_s: 1,
     quasi_static_limit_n: 140,
     transient_limit_n: -5}
