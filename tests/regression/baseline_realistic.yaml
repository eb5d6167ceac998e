# Regression baseline of the testbed (testbed check --update). Per case and figure: mean,
# the mean over the repetitions (value), its standard deviation over the `reps` it was
# measured from (spread) and the tolerance derived from it (max(4 spread, 5 % of the
# value, a floor)): worse when the mean leaves value +/- tolerance; each, a bound every run
# must keep (worse when a run's figure is above value + tolerance).
cases:
  I:
    circle_error_rms_m: {statistic: mean, value: 3.40012e-06, tolerance: 1.70006e-07, spread: 1.25799e-08, reps: 10}
    circle_error_max_m: {statistic: mean, value: 9.96156e-06, tolerance: 2.57653e-06, spread: 6.44132e-07, reps: 10}
    radial_error_rms_m: {statistic: mean, value: 0.000303195, tolerance: 1.51598e-05, spread: 5.14039e-07, reps: 10}
    observer_rms_error_run_nm: {statistic: mean, value: 1.75235, tolerance: 0.0876174, spread: 0.000776578, reps: 10}
    max_torque_ratio: {statistic: mean, value: 0.224141, tolerance: 0.0112071, spread: 0.000118192, reps: 10}
    max_velocity_ratio: {statistic: each, value: 0.95, tolerance: 1e-09}
    max_measured_velocity_ratio: {statistic: each, value: 1, tolerance: 1e-09}
  II:
    circle_error_rms_m: {statistic: mean, value: 0.000121852, tolerance: 6.09262e-06, spread: 4.8857e-09, reps: 10}
    circle_error_max_m: {statistic: mean, value: 0.000309355, tolerance: 1.54677e-05, spread: 1.79229e-06, reps: 10}
    radial_error_rms_m: {statistic: mean, value: 0.000763991, tolerance: 3.81996e-05, spread: 3.37657e-07, reps: 10}
    observer_rms_error_run_nm: {statistic: mean, value: 6.18026, tolerance: 0.309013, spread: 0.00162587, reps: 10}
    max_torque_ratio: {statistic: mean, value: 0.401344, tolerance: 0.0200672, spread: 3.95755e-05, reps: 10}
    max_velocity_ratio: {statistic: each, value: 0.95, tolerance: 1e-09}
    max_measured_velocity_ratio: {statistic: each, value: 1, tolerance: 1e-09}
  III:
    circle_error_rms_m: {statistic: mean, value: 1.20813e-05, tolerance: 1.14062e-06, spread: 2.85154e-07, reps: 10}
    circle_error_max_m: {statistic: mean, value: 6.02082e-05, tolerance: 1.49274e-05, spread: 3.73185e-06, reps: 10}
    radial_error_rms_m: {statistic: mean, value: 0.000536363, tolerance: 4.80909e-05, spread: 1.20227e-05, reps: 10}
    observer_rms_error_run_nm: {statistic: mean, value: 2.02018, tolerance: 0.101009, spread: 0.0140951, reps: 10}
    max_observer_rms_error_fraction: {statistic: mean, value: 0.0938552, tolerance: 0.0134312, spread: 0.0033578, reps: 10}
    max_torque_ratio: {statistic: mean, value: 0.307136, tolerance: 0.0166549, spread: 0.00416372, reps: 10}
    max_velocity_ratio: {statistic: each, value: 0.95, tolerance: 1e-09}
    max_measured_velocity_ratio: {statistic: each, value: 1, tolerance: 1e-09}
  IV:
    circle_error_rms_m: {statistic: mean, value: 0.000860835, tolerance: 8.82886e-05, spread: 2.20721e-05, reps: 10}
    circle_error_max_m: {statistic: mean, value: 0.0018936, tolerance: 0.000190561, spread: 4.76404e-05, reps: 10}
    radial_error_rms_m: {statistic: mean, value: 0.00831483, tolerance: 0.000631762, spread: 0.00015794, reps: 10}
    observer_rms_error_run_nm: {statistic: mean, value: 100.847, tolerance: 9.51657, spread: 2.37914, reps: 10}
    max_observer_rms_error_fraction: {statistic: mean, value: 4.42021, tolerance: 1.43307, spread: 0.358266, reps: 10}
    max_torque_ratio: {statistic: mean, value: 0.870622, tolerance: 0.0435311, spread: 0.00634228, reps: 10}
    max_velocity_ratio: {statistic: each, value: 0.95, tolerance: 1e-09}
    max_measured_velocity_ratio: {statistic: each, value: 1, tolerance: 1e-09}
  V:
    circle_error_rms_m: {statistic: mean, value: 0.000122701, tolerance: 6.13507e-06, spread: 5.06461e-07, reps: 10}
    circle_error_max_m: {statistic: mean, value: 0.000298915, tolerance: 2.53138e-05, spread: 6.32844e-06, reps: 10}
    radial_error_rms_m: {statistic: mean, value: 0.000796642, tolerance: 4.34169e-05, spread: 1.08542e-05, reps: 10}
    observer_rms_error_run_nm: {statistic: mean, value: 6.31146, tolerance: 0.644646, spread: 0.161162, reps: 10}
    max_torque_ratio: {statistic: mean, value: 0.410373, tolerance: 0.0328802, spread: 0.00822006, reps: 10}
    max_velocity_ratio: {statistic: each, value: 0.95, tolerance: 1e-09}
    max_measured_velocity_ratio: {statistic: each, value: 1, tolerance: 1e-09}
  VI:
    circle_error_rms_m: {statistic: mean, value: 0.000131741, tolerance: 7.45495e-06, spread: 1.86374e-06, reps: 10}
    circle_error_max_m: {statistic: mean, value: 0.000320101, tolerance: 1.60051e-05, spread: 3.50001e-06, reps: 10}
    radial_error_rms_m: {statistic: mean, value: 0.000899012, tolerance: 6.15469e-05, spread: 1.53867e-05, reps: 10}
    observer_rms_error_run_nm: {statistic: mean, value: 7.96865, tolerance: 1.21643, spread: 0.304108, reps: 10}
    max_torque_ratio: {statistic: mean, value: 0.433637, tolerance: 0.0216819, spread: 0.00460564, reps: 10}
    max_velocity_ratio: {statistic: each, value: 0.95, tolerance: 1e-09}
    max_measured_velocity_ratio: {statistic: each, value: 1, tolerance: 1e-09}
measured:
  I:
    duration_s: 17.3
    setup: &setup_I
      board.contact: false
      board.friction: 0.3
      board.preload_m: 0.0015
      board.slip_speed_m_s: 0.001
      board.tip_damping_n_s_m: 1
      board.tip_radius_m: 0.0025
      board.tip_stiffness_n_m: 1500
      interface.command_delay_periods: 1
      interface.feedforward: own_model
      interface.joint_damping_nm_s_rad: 20
      interface.joint_stiffness_nm_rad: 10000
      plant.friction_scale: 1.5
      plant.link_mass_scale: [1.05, 0.95, 1.05, 0.95, 1.05, 0.95, 1.05]
      plant.tool_mass_scale: 1.2
      plant.urdf: iiwa14_pen.urdf
      robot.servo.kd: [1260, 1260, 1000, 1000, 350, 300, 300]
      robot.servo.kp: [79000, 79000, 63000, 63000, 22000, 19000, 19000]
      robot.tool_link: pen_tip
      robot.urdf: iiwa14_pen.urdf
      simulation.control_period_s: 0.002
      simulation.noise.q_quantum_rad: 1e-06
      simulation.noise.q_std_rad: 2e-06
      simulation.noise.qd_std_rad_s: 1e-04
      simulation.noise.tau_offset_nm: [0.64, -0.64, 0.35, -0.35, 0.22, -0.08, 0.08]
      simulation.noise.tau_quantum_nm: 0.01
      simulation.noise.tau_std_nm: 0.05
      simulation.physics_timestep_s: 5e-04
  II: {duration_s: 17.3, setup: *setup_I}
  III: {duration_s: 17.3, setup: *setup_I}
  IV: {duration_s: 17.3, setup: *setup_I}
  V: {duration_s: 17.3, setup: *setup_I}
  VI: {duration_s: 17.3, setup: *setup_I}
