# expect: urdf_no_tool.yaml:4: 'robot.tool_link': 
case: T
robot:
  urdf: ../urdf/no_tool.urdf
  start_q_deg: [0, 58.9, 0, -82.35, 0, 38.75, 0]
tasks:
  - type: tip_position
