# expect: tasks_misspelt.yaml:2: 'tasks': required key is missing; the scenario has 'task' (line 6): a misspelling?
case: T
robot:
  urdf: ../../../models/iiwa14_pen.urdf
  start_q_deg: [0, 58.9, 0, -82.35, 0, 38.75, 0]
task:
  - type: tip_position
