# The smallest scenario with every section's list item once: the required keys and nothing else.
# `testbed scenario scenarios/minimal.yaml` prints it with every default (the README's format
# section is that output). It is not one of the paper's cases: those also set the servo gains,
# the command's acceleration limits and the pushes' durations (see the README).
case: minimal
robot:
  urdf: ../models/iiwa14_pen.urdf
  start_q_deg: [0, 58.8988137565, 0, -82.3506486010, 0, 38.7505376424, 0]
tasks:
  - {type: tip_position}
  - {type: joint_tracking, joint: 1}
  - {type: maxwell}
pushes:
  - {start_s: 2, body: iiwa_link_4, force_n: [0, -100, 0]}
hands:
  - {kind: press, body: iiwa_link_4, direction: [0, 1, 0], start_s: 8}
