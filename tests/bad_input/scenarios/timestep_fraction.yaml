# expect: 'simulation.physics_timestep_s': expected a whole fraction of control_period_s
case: T
robot:
  urdf: ../../../models/iiwa14_pen.urdf
  start_q_deg: [0, 58.9, 0, -82.35, 0, 38.75, 0]
tasks:
  - type: tip_position
simulation:
  physics_timestep_s: 0.0007
