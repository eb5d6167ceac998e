# Regression baseline of the testbed (testbed check --update). Per case and figure: the
# statistic over the repetitions, its value, the tolerance, and how it can be worse
# (lower_is_better: current > value + tolerance; band: |current - value| > tolerance).
cases:
  I:
    circle_error_rms_m: {statistic: mean, value: 2.81596e-06, tolerance: 1e-06, kind: lower_is_better}
    circle_error_max_m: {statistic: max, value: 8.50227e-06, tolerance: 5e-06, kind: lower_is_better}
    radial_error_rms_m: {statistic: mean, value: 1.80559e-06, tolerance: 1e-06, kind: lower_is_better}
    max_velocity_ratio: {statistic: max, value: 0.0864805, tolerance: 0.02, kind: lower_is_better}
    max_torque_ratio: {statistic: max, value: 0.22088, tolerance: 0.0552201, kind: lower_is_better}
  II:
    circle_error_rms_m: {statistic: mean, value: 3.87026e-05, tolerance: 9.67566e-06, kind: lower_is_better}
    circle_error_max_m: {statistic: max, value: 0.00015486, tolerance: 3.87151e-05, kind: lower_is_better}
    radial_error_rms_m: {statistic: mean, value: 1.53318e-05, tolerance: 3.83296e-06, kind: lower_is_better}
    max_velocity_ratio: {statistic: max, value: 0.95, tolerance: 0.02, kind: lower_is_better}
    max_torque_ratio: {statistic: max, value: 0.371706, tolerance: 0.0929266, kind: lower_is_better}
  III:
    circle_error_rms_m: {statistic: mean, value: 9.53183e-06, tolerance: 2.38296e-06, kind: lower_is_better}
    circle_error_max_m: {statistic: max, value: 3.89857e-05, tolerance: 9.74643e-06, kind: lower_is_better}
    radial_error_rms_m: {statistic: mean, value: 6.49011e-06, tolerance: 1.62253e-06, kind: lower_is_better}
    max_observer_rms_error_fraction: {statistic: max, value: 0.0394689, tolerance: 0.01, kind: lower_is_better}
    max_plastic_ratio: {statistic: mean, value: 0.487686, tolerance: 0.121921, kind: band}
    max_velocity_ratio: {statistic: max, value: 0.206185, tolerance: 0.02, kind: lower_is_better}
    max_torque_ratio: {statistic: max, value: 0.2984, tolerance: 0.0745999, kind: lower_is_better}
  IV:
    circle_error_rms_m: {statistic: mean, value: 1.57122e-05, tolerance: 3.92805e-06, kind: lower_is_better}
    circle_error_max_m: {statistic: max, value: 9.5726e-05, tolerance: 2.39315e-05, kind: lower_is_better}
    radial_error_rms_m: {statistic: mean, value: 8.26973e-06, tolerance: 2.06743e-06, kind: lower_is_better}
    max_observer_rms_error_fraction: {statistic: max, value: 0.04616, tolerance: 0.01154, kind: lower_is_better}
    max_plastic_ratio: {statistic: mean, value: 3.25575, tolerance: 0.813939, kind: band}
    max_velocity_ratio: {statistic: max, value: 0.95, tolerance: 0.02, kind: lower_is_better}
    max_torque_ratio: {statistic: max, value: 0.302499, tolerance: 0.0756249, kind: lower_is_better}
  V:
    circle_error_rms_m: {statistic: mean, value: 3.97511e-05, tolerance: 9.93336e-06, kind: lower_is_better}
    circle_error_max_m: {statistic: max, value: 0.000155163, tolerance: 3.88303e-05, kind: lower_is_better}
    radial_error_rms_m: {statistic: mean, value: 1.6594e-05, tolerance: 4.14637e-06, kind: lower_is_better}
    max_observer_rms_error_fraction: {statistic: max, value: 0.0435969, tolerance: 0.0108962, kind: lower_is_better}
    max_plastic_ratio: {statistic: mean, value: 1.0545, tolerance: 0.261174, kind: band}
    max_velocity_ratio: {statistic: max, value: 0.95, tolerance: 0.02, kind: lower_is_better}
    max_torque_ratio: {statistic: max, value: 0.375463, tolerance: 0.0938686, kind: lower_is_better}
  VI:
    circle_error_rms_m: {statistic: mean, value: 3.99846e-05, tolerance: 1.00339e-05, kind: lower_is_better}
    circle_error_max_m: {statistic: max, value: 0.000160765, tolerance: 4.06603e-05, kind: lower_is_better}
    radial_error_rms_m: {statistic: mean, value: 1.62006e-05, tolerance: 4.07052e-06, kind: lower_is_better}
    max_observer_rms_error_fraction: {statistic: max, value: 0.0547646, tolerance: 0.0136533, kind: lower_is_better}
    max_plastic_ratio: {statistic: mean, value: 3.94214, tolerance: 0.985535, kind: band}
    max_velocity_ratio: {statistic: max, value: 0.95, tolerance: 0.02, kind: lower_is_better}
    max_torque_ratio: {statistic: max, value: 0.37101, tolerance: 0.0927525, kind: lower_is_better}
