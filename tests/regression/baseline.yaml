# Regression baseline of the testbed (testbed check --update). Per case and figure: mean,
# the mean over the repetitions (value), its standard deviation over the `reps` it was
# measured from (spread) and the tolerance derived from it (max(4 spread, 5 % of the
# value, a floor)): worse when the mean leaves value +/- tolerance; each, a bound every run
# must keep (worse when a run's figure is above value + tolerance).
cases:
  I:
    circle_error_rms_m: {statistic: mean, value: 2.81731e-06, tolerance: 1.40865e-07, spread: 1.50028e-08, reps: 10}
    circle_error_max_m: {statistic: mean, value: 8.68028e-06, tolerance: 2.28264e-06, spread: 5.70661e-07, reps: 10}
    observer_rms_error_run_nm: {statistic: mean, value: 0.0742835, tolerance: 0.005, spread: 0.000261757, reps: 10}
    max_torque_ratio: {statistic: mean, value: 0.220818, tolerance: 0.0110409, spread: 0.000154763, reps: 10}
    max_velocity_ratio: {statistic: each, value: 0.95, tolerance: 1e-09}
    max_measured_velocity_ratio: {statistic: each, value: 1, tolerance: 1e-09}
  II:
    circle_error_rms_m: {statistic: mean, value: 3.87024e-05, tolerance: 1.93512e-06, spread: 3.46451e-09, reps: 10}
    circle_error_max_m: {statistic: mean, value: 0.000154149, tolerance: 7.70744e-06, spread: 9.68852e-07, reps: 10}
    radial_error_rms_m: {statistic: mean, value: 1.56667e-05, tolerance: 1.79043e-06, spread: 4.47608e-07, reps: 10}
    observer_rms_error_run_nm: {statistic: mean, value: 0.0860596, tolerance: 0.005, spread: 0.00027466, reps: 10}
    max_torque_ratio: {statistic: mean, value: 0.371685, tolerance: 0.0185843, spread: 5.16764e-05, reps: 10}
    max_velocity_ratio: {statistic: each, value: 0.95, tolerance: 1e-09}
    max_measured_velocity_ratio: {statistic: each, value: 1, tolerance: 1e-09}
  III:
    circle_error_rms_m: {statistic: mean, value: 9.37793e-06, tolerance: 8.26442e-07, spread: 2.0661e-07, reps: 10}
    circle_error_max_m: {statistic: mean, value: 3.88707e-05, tolerance: 4.77445e-06, spread: 1.19361e-06, reps: 10}
    radial_error_rms_m: {statistic: mean, value: 6.45685e-06, tolerance: 1.05357e-06, spread: 2.63392e-07, reps: 10}
    observer_rms_error_run_nm: {statistic: mean, value: 0.521856, tolerance: 0.0474333, spread: 0.0118583, reps: 10}
    max_observer_rms_error_fraction: {statistic: mean, value: 0.0394867, tolerance: 0.002, spread: 6.29379e-05, reps: 10}
    max_torque_ratio: {statistic: mean, value: 0.296676, tolerance: 0.0153631, spread: 0.00384078, reps: 10}
    max_velocity_ratio: {statistic: each, value: 0.95, tolerance: 1e-09}
    max_measured_velocity_ratio: {statistic: each, value: 1, tolerance: 1e-09}
  IV:
    circle_error_rms_m: {statistic: mean, value: 1.54683e-05, tolerance: 1.86962e-06, spread: 4.67404e-07, reps: 10}
    circle_error_max_m: {statistic: mean, value: 9.39114e-05, tolerance: 1.02034e-05, spread: 2.55084e-06, reps: 10}
    radial_error_rms_m: {statistic: mean, value: 8.24627e-06, tolerance: 1.33441e-06, spread: 3.33602e-07, reps: 10}
    observer_rms_error_run_nm: {statistic: mean, value: 0.614376, tolerance: 0.0572688, spread: 0.0143172, reps: 10}
    max_observer_rms_error_fraction: {statistic: mean, value: 0.0460635, tolerance: 0.00230318, spread: 6.38878e-05, reps: 10}
    max_torque_ratio: {statistic: mean, value: 0.299213, tolerance: 0.0220318, spread: 0.00550795, reps: 10}
    max_velocity_ratio: {statistic: each, value: 0.95, tolerance: 1e-09}
    max_measured_velocity_ratio: {statistic: each, value: 1, tolerance: 1e-09}
  V:
    circle_error_rms_m: {statistic: mean, value: 3.95489e-05, tolerance: 1.97744e-06, spread: 2.39421e-07, reps: 10}
    circle_error_max_m: {statistic: mean, value: 0.000155523, tolerance: 7.77614e-06, spread: 1.75534e-06, reps: 10}
    radial_error_rms_m: {statistic: mean, value: 1.65931e-05, tolerance: 2.14054e-06, spread: 5.35136e-07, reps: 10}
    observer_rms_error_run_nm: {statistic: mean, value: 0.519552, tolerance: 0.0801309, spread: 0.0200327, reps: 10}
    max_observer_rms_error_fraction: {statistic: mean, value: 0.0436655, tolerance: 0.00218327, spread: 0.000429805, reps: 10}
    max_torque_ratio: {statistic: mean, value: 0.381494, tolerance: 0.021434, spread: 0.0053585, reps: 10}
    max_velocity_ratio: {statistic: each, value: 0.95, tolerance: 1e-09}
    max_measured_velocity_ratio: {statistic: each, value: 1, tolerance: 1e-09}
  VI:
    circle_error_rms_m: {statistic: mean, value: 3.9885e-05, tolerance: 1.99425e-06, spread: 2.31338e-07, reps: 10}
    circle_error_max_m: {statistic: mean, value: 0.000158675, tolerance: 1.08099e-05, spread: 2.70248e-06, reps: 10}
    radial_error_rms_m: {statistic: mean, value: 1.66365e-05, tolerance: 1.87109e-06, spread: 4.67771e-07, reps: 10}
    observer_rms_error_run_nm: {statistic: mean, value: 0.431861, tolerance: 0.0505537, spread: 0.0126384, reps: 10}
    max_observer_rms_error_fraction: {statistic: mean, value: 0.053016, tolerance: 0.00983005, spread: 0.00245751, reps: 10}
    max_torque_ratio: {statistic: mean, value: 0.371103, tolerance: 0.0185551, spread: 0.000530297, reps: 10}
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
      interface.command_delay_periods: 0
      interface.feedforward: exact
      interface.joint_damping_nm_s_rad: []
      interface.joint_stiffness_nm_rad: []
      plant.friction_scale: 1
      plant.link_mass_scale: [1, 1, 1, 1, 1, 1, 1]
      plant.tool_mass_scale: 1
      plant.urdf: iiwa14_pen.urdf
      robot.servo.kd: [1260, 1260, 1000, 1000, 350, 300, 300]
      robot.servo.kp: [79000, 79000, 63000, 63000, 22000, 19000, 19000]
      robot.tool_link: pen_tip
      robot.urdf: iiwa14_pen.urdf
      simulation.control_period_s: 0.002
      simulation.noise.q_quantum_rad: 1e-06
      simulation.noise.q_std_rad: 2e-06
      simulation.noise.qd_std_rad_s: 1e-04
      simulation.noise.tau_offset_nm: [0, 0, 0, 0, 0, 0, 0]
      simulation.noise.tau_quantum_nm: 0.01
      simulation.noise.tau_std_nm: 0.05
      simulation.physics_timestep_s: 5e-04
  II: {duration_s: 17.3, setup: *setup_I}
  III: {duration_s: 17.3, setup: *setup_I}
  IV: {duration_s: 17.3, setup: *setup_I}
  V: {duration_s: 17.3, setup: *setup_I}
  VI: {duration_s: 17.3, setup: *setup_I}
