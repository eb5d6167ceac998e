# expect: timestep_fraction.yaml:9: 'simulation.physics_timestep_s': the physics timestep (0.0007 s) must divide control_period_s (0.002 s) a whole number of times
case: T
robot:
  urdf: ../../../models/iiwa14_pen.urdf
  start_q_deg: [0, 58.9, 0, -82.35, 0, 38.75, 0]
tasks:
  - type: tip_position
simulation:
  physics_timestep_s: 0.0007
