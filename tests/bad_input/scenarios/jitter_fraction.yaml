# expect: 'repetitions.jitter.amplitude_fraction': expected a fraction in [0, 0.99]
case: T
robot:
  urdf: ../../../models/iiwa14_pen.urdf
  start_q_deg: [0, 58.9, 0, -82.35, 0, 38.75, 0]
tasks:
  - type: tip_position
repetitions:
  jitter:
    amplitude_fraction: 1.5
