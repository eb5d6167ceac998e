# expect: path_misspelt.yaml:8: 'lemniscat': unknown key (did you mean 'lemniscate'?); known keys here: board, case, circle, controller, description, hands, interface, lemniscate,
case: T
robot:
  urdf: ../../../models/iiwa14_pen.urdf
  start_q_deg: [0, 58.9, 0, -82.35, 0, 38.75, 0]
tasks:
  - type: tip_position
lemniscat: {half_width_m: 0.05}
