# expect: tool_link_misspelt.yaml:6: 'robot.tool_link': 
case: T
robot:
  urdf: ../../../models/iiwa14_pen.urdf
  start_q_deg: [0, 58.9, 0, -82.35, 0, 38.75, 0]
  tool_link: pen_tipp
tasks:
  - type: tip_position
