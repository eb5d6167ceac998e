# expect: 'tasks.1.Cd': expected a number, got "60" in quotes, which YAML reads as text
case: T
robot:
  urdf: ../../../models/iiwa14_pen.urdf
  start_q_deg: [0, 58.9, 0, -82.35, 0, 38.75, 0]
tasks:
  - type: tip_position
  - type: maxwell
    Cd: "60"
