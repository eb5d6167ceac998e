# expect: 'controller.observer_gain_per_s': expected a gain below 1 / control_period_s
case: T
robot:
  urdf: ../../../models/iiwa14_pen.urdf
  start_q_deg: [0, 58.9, 0, -82.35, 0, 38.75, 0]
tasks:
  - type: tip_position
controller:
  observer_gain_per_s: 1000
