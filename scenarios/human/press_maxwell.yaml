# A hand on the arm (press), Maxwell (30)/(32): the arm yields and the force relaxes (README, "A hand on the arm").
# The hand is ISO/TS 15066's body model of the hand: a 75 N/mm spring (Table A.2).
case: press_maxwell
description: "press on the elbow, maxwell"

robot:
  urdf: ../../models/iiwa14_pen.urdf
  tool_link: pen_tip
  # elbow-up posture in the x-z plane, pen vertical: the tip at (0.610, 0.000, 0.008) m
  start_q_deg: [0.0, 58.8988137565, 0.0, -82.3506486010, 0.0, 38.7505376424, 0.0]
  servo:
    # stiff joint servo, about 20 Hz, critically damped with the joints' rotor inertia
    kp: [79000, 79000, 63000, 63000, 22000, 19000, 19000]   # N m/rad
    kd: [1260, 1260, 1000, 1000, 350, 300, 300]             # N m s/rad

simulation:
  duration_s: 8.0
  control_period_s: 0.002
  physics_timestep_s: 0.0005
  seed: 1
  noise:
    q_std_rad: 2.0e-6
    q_quantum_rad: 1.0e-6
    qd_std_rad_s: 1.0e-4
    tau_std_nm: 0.05
    tau_quantum_nm: 0.01

circle:   # the pen held still (a 0.1 mm circle over an hour): only the hand moves the arm
  radius_m: 0.0001
  heading: [1, 0, 0]
  counter_clockwise: true
  duration_s: 3600

controller:
  observer_gain_per_s: 100
  velocity_limit_fraction: 0.95
  # joint accelerations of the command (Drake's iiwa14 figures, from Larsen 2019)
  acceleration_limits_rad_s2: [8.57, 8.57, 8.74, 11.36, 12.23, 15.72, 15.72]
  dls: {epsilon: 0.04, lambda_max: 0.04}

tasks:   # highest priority first
  - type: tip_position
    gain_per_s: 50
  - type: maxwell
    Md: 2
    Cd: 60
    Kd: 100
    joint_limit_spring: true
    spring_sigma_deg: 10

hands:   # a hand presses the elbow (link 4) sideways to 30 N and holds it there for 3 s
# The hand holds its position, the arm yields away from it: the contact opens and closes during
# the hold, so the time series' hand_force1 is zero at most samples after the first touch and
# non-zero where the arm comes back against the hand ("returns" in the README's table of presses).
  - {kind: press, body: iiwa_link_4, point_m: [0, 0, 0], direction: [0, 1, 0],
     start_s: 2.0,
     gap_m: 0.02, speed_m_s: 0.05, force_n: 30, hold_s: 3.0, region: hand,
     stiffness_n_m: 75000, quasi_static_limit_n: 140, transient_limit_n: 280}

repetitions:
  jitter: {time_s: 0, amplitude_fraction: 0, direction_deg: 0}
