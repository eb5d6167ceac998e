# expect: malformed YAML
case: [T
robot: {urdf: x
