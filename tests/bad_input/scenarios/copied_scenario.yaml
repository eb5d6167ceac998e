# expect: does not exist (No such file or directory); '../models/iiwa14_pen.urdf' is relative to the scenario file's folder (testbed scenario FILE > copy.yaml
# (case_1.yaml copied out of scenarios/ as it is: its model's path is scenarios/' own)
# Case I (paper, Table 2): circle tracking only.
case: I
description: "Circle tracking task only (Table 2, case I; Fig. 5)"

robot:
  urdf: ../models/iiwa14_pen.urdf
  tool_link: pen_tip
  # elbow-up posture in the x-z plane, pen vertical: the tip at (0.610, 0.000, 0.008) m
  start_q_deg: [0.0, 58.8988137565, 0.0, -82.3506486010, 0.0, 38.7505376424, 0.0]
  servo:
    # stiff joint servo, about 20 Hz, critically damped with the joints' rotor inertia
    kp: [79000, 79000, 63000, 63000, 22000, 19000, 19000]   # N m/rad
    kd: [1260, 1260, 1000, 1000, 350, 300, 300]             # N m s/rad

simulation:
  duration_s: 17.3
  control_period_s: 0.002
  physics_timestep_s: 0.0005
  seed: 1
  noise:
    q_std_rad: 2.0e-6
    q_quantum_rad: 1.0e-6
    qd_std_rad_s: 1.0e-4
    tau_std_nm: 0.05
    tau_quantum_nm: 0.01

circle:
  radius_m: 0.100
  heading: [1, 0, 0]
  counter_clockwise: true
  duration_s: 17.3

controller:
  observer_gain_per_s: 100
  velocity_limit_fraction: 0.95
  # joint accelerations of the command (Drake's iiwa14 figures, from Larsen 2019)
  acceleration_limits_rad_s2: [8.57, 8.57, 8.74, 11.36, 12.23, 15.72, 15.72]
  dls: {epsilon: 0.04, lambda_max: 0.04}

tasks:   # highest priority first
  - type: tip_position
    gain_per_s: 50
