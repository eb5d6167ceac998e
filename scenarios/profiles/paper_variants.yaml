# The paper's own choices where the testbed's differ, one group each (README, "Robot interface
# profiles"): `--profile scenarios/profiles/paper_variants.yaml:GROUP`.

# No CLIK feedback in the main task: the paper names CLIK only as a remedy (Section 6), so its
# main task integrates the reference velocity open loop.
no_clik:
  tasks.0.gain_per_s: 0

# (27) as written: a constant damping factor everywhere (the paper gives no value; ours is the
# schedule's lambda_max), instead of damping only near a singularity: the schedule off
# (lambda_max 0), since `lambda` is added to it
constant_dls:
  controller.dls.lambda: 0.04
  controller.dls.lambda_max: 0

# The interface's slower rate: the paper streams commands every 2 to 4 ms.
period_4ms:
  simulation.control_period_s: 0.004
