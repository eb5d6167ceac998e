# expect: malformed YAML
case: T
robot:
  urdf: a
   start_q_deg: [1]
  x: : :
