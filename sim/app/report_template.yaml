# The report's words (testbed report DIR -> DIR/report.md): each block is Markdown with
# {placeholders} that sim/app/report.cpp fills in. Edit the prose here, not in the code.

# the paper's Fig. 12 (real robot): RMS circle error, m, mean (min - max)
paper_fig12:
  III: 2.81e-5 (2.73e-5 – 2.93e-5)
  V: 4.61e-5 (4.48e-5 – 4.67e-5)

# the paper's text, per case: the estimated external torques' range in the contacts (N m), the
# mean delay from a contact to the joints' response (s, from its listed times), and the
# direction it gives the joints' displacements against the external torques
paper_tau_range:
  III: −32.2 … 34.8
  IV: −45.4 … 41.6
  V: −41.9 … 32.3
  VI: −31.0 … 28.9
paper_delay:
  III: "0.040"
  IV: "0.068"
  V: "0.146"
  VI: "0.182"
paper_direction:
  III: opposite
  IV: with
  V: opposite
  VI: with

paper_figures: |
  ## The paper's other figures beside ours

  Per case over the repetitions: the range of the estimated external torques over every joint during the pushes (smallest and largest over the runs), the mean delay from a push's start to the first joint 1 mrad from the push-free run (the paper's: the mean of its listed contact and response times), and the share of pushes whose most loaded joint moves, at its extreme, with its true external torque, and stays displaced that way before the next push (mean over the runs). The Voigt arm yields with the torque and springs back: the paper's "opposite" holds for its return (README, "The paper's other figures beside ours").

  | case | τ̂ range in the pushes (N m) | paper | response delay (s) | paper | moves with τ | stays with τ | paper says |
  |---|---|---|---|---|---|---|---|
  {paper_table}

header: |
  # Null-space compliance testbed: the paper's cases

  Results in `{dir}`, made by testbed {version}. Each case ran {reps} repetitions (seeded: sensor noise, push times, sizes and directions differ). Figures per case are of its first repetition.

  ## Figures of every case

  RMS circle error: the root mean square over the run of |p(q) − p_d(t)|, with p from the measured joint positions (the paper's "least-squares error", Fig. 12), in metres: mean (min – max) over the repetitions. The paper's values are measurements on the real robot, shown for comparison only.

  | case | tasks | RMS circle error | paper (Fig. 12) | max error | observer error, worst push | largest servo torque / limit | runs ok |
  |---|---|---|---|---|---|---|---|
  {table}

fig12: |
  ![Fig. 12](figures/fig12_circle_error.png)

  **Fig. 12.** The RMS circle error of each case over its repetitions (dots: mean, bars: min to max), on a log scale{papers}. {wag}

no_timeseries: |
  The first repetition of case(s) {cases} wrote no time series (`--no-timeseries`): the report has no whiteboard, joint, torque, path or error figures of them; their figures are in the table and in Fig. 12. Run the batch without `--no-timeseries` for them (`--timeseries-format npy` is the cheaper to write).

not_the_papers: |
  The paper's figures are beside the cases whose runs are the paper's experiment: the repository's scenario of the case, whatever the robot's interface, noise, periods or board (a profile, the board's contact). Not beside these, whose runs are another experiment: {cases}.

other_cases: |
  Cases other than the paper's six ({cases}) are in the table above and in Fig. 12 alone: the report's other figures are of cases I–VI. `tools/figures.py --run {dir}/case_<c>/rep_00` draws a run's joints, torques, path and error.

whiteboards: |
  ## The whiteboard (Fig. 11)

  ![whiteboards](figures/whiteboard_cases.png)

  **Fig. 11.** What the pen drew, one board per case (I–III above, IV–VI below; black: case I, blue: the two-level cases II–IV, red: the three-level cases V, VI), over the desired path in thin grey, seen from above; one pixel is 0.5 mm. At this scale the drawings lie on the circle: the errors are micrometres. Each run's own drawing is `case_<c>/rep_<k>/whiteboard.png`.

fig11_radial: |
  ![radial error](figures/fig11_radial_error.png)

  **Fig. 11, magnified.** The drawn path's radial deviation from the circle (µm) against the angle about its centre, one axis per case (first repetition): the pushes show as excursions of tens of micrometres, the wag as a steady ripple.

case_joints: |
  ## Case {case} ({tasks})

  ![joints]({base}_joints.png)

  **Joint positions** over the run (Figs. 5a–10b); pushes shaded.

case_torques: |
  ![torques]({base}_torques.png)

  **External joint torques** (Figs. 7a–10a): the momentum observer's estimate (dashed) against the true torque of the scripted pushes, J^T F (solid), for the joints a push reaches, and beside each the residual, estimate − truth (its lag shows as a swing at each push's rise and fall); pushes shaded.

case_pushes: |
  **Per push** (first repetition): the peak true external joint torque, the observer's RMS error during the push against its peak, the displacement against the same run without pushes (peak, and just before the next push: the schedule leaves 1–4 s, too little to settle), the offset the law predicts, their ratio and how much the law rings (peak displacement / displacement before the next push).

  | push | start | body | peak true τ_ext | observer error | peak displacement | before the next push | predicted \|P ∫τ/Cd\| | plastic_ratio | ringing_ratio |
  |---|---|---|---|---|---|---|---|---|---|
  {push_table}

case_sheet: |
  ![pushes]({base}_pushes.png)

  **The pushes** (the paper's Fig. 4): the first repetition's overview frame at each push's peak, the push as a red arrow ending where it acts; the video of the whole run is `case_{case}/overview.mp4` in the frames' folder.

case_path: |
  ![path]({base}_path.png) ![error]({base}_error.png)

  **Tip path** in the X–Y plane with the desired circle dashed on it (Figs. 5b, 6b), beside it the same path with its radial error magnified ×1000, and the **circle error** over time.

voigt_vs_maxwell: |
  ## Voigt against Maxwell

  ![voigt vs maxwell](figures/voigt_vs_maxwell.png)

  **The same push under each law** (isolated push, circle + compliance): the joint's displacement against the same run without the push. The Voigt law yields and springs back (elastic); the Maxwell law yields, rings (the paper's coefficients give a damping ratio of about 0.12) and keeps an offset of about (1/Cd)∫τ dt (plastic).

kd_under_the_wag: |
  ![kd under the wag](figures/kd_under_the_wag.png)

  **One push under the wag** (three levels, as in cases V and VI; sweep over the laws' Kd, ten repetitions each): the settled offset against the law's prediction |P (1/Cd)∫τ dt|. The null space left to the law turns with the wagging joint 1; with the paper's Kd = 100 the laws settle slower than it turns (Maxwell rings at a damping ratio of 0.12, Voigt returns over Cd/Kd = 0.6 s), and the settled figure scatters. From Kd = 800 on, Voigt returns (below 0.1, green band) and Maxwell keeps its predicted offset (0.8 to 1.2, purple band).

contacts: |
  ## A hand on the arm

  A hand (ISO/TS 15066's model of it: a 75 N/mm spring, 0.6 kg) presses the elbow to 30 N and holds it for 3 s, or strikes it at 0.25 m/s (`scenarios/human/`), under the stiff arm, Voigt and Maxwell, the pen held still. What the person feels: the peak force, the force still pushing back at the end of the hold, the time it took to fall 1/e of the way there, the impulse after the peak, the energy the robot gave back as the hand withdrew, beside the body region's limit. For a press under a law, each of the hold's figures is given as measured / as the law predicts it (the law reduced to the contact, kappa = j^T P j; README, "A hand on the arm").

  | run | kind | body | peak force | at the end of the hold | 1/e time | returns | impulse after the peak | energy given back | ISO/TS 15066 limit | status |
  |---|---|---|---|---|---|---|---|---|---|---|
  {contact_table}

contacts_figure: |
  ![hand force](figures/hand_force.png)

  **The force on the hand** over time. Pressing: the stiff arm keeps pushing back with the whole 30 N; Voigt yields and keeps a small return force; Maxwell yields and then, ringing (damping ratio 0.12 with the paper's coefficients), swings back into the held hand ("returns"). Struck: the 9 ms impact is over before any law can answer, the same under all three.

ablation: |
  ## The real robot's interface, one effect at a time

  Cases III, IV and V under the ideal robot, each effect of `scenarios/profiles/realistic.yaml` alone, all of them, and the paper's own variants (`tools/ablation.sh`; the README's "Robot interface profiles" gives each setting's source and reads the table). "x paper": our RMS circle error over Fig. 12's; "-": every run stopped at a limit.

  {ablation_table}

frames: |
  ## Frames

  Rendered image sequences: `{renders}/case_<c>/<camera>/frame_NNNNN.png`.
