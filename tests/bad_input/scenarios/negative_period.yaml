# expect: 'simulation.control_period_s': expected a period in [0.0001, 0.1] s
case: T
robot:
  urdf: ../../../models/iiwa14_pen.urdf
  start_q_deg: [0, 58.9, 0, -82.35, 0, 38.75, 0]
tasks:
  - type: tip_position
simulation:
  control_period_s: -0.002
