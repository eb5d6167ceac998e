#!/usr/bin/env python3
"""The report's plots from a results directory (testbed report calls this).

    figures.py RESULTS_DIR [--frames CASE=FRAMES_DIR ...] [--paper-cases CASES] [--out DIR]
                                      the report's figures, into RESULTS_DIR/figures/ or DIR
                                      (with a case's overview frames: its contact sheet; testbed
                                      report passes those it found to be of the case's first
                                      repetition, by the run.json beside them; with
                                      --paper-cases III,V the paper's values beside those cases
                                      alone: testbed report names the cases whose runs are the
                                      paper's experiment, without it every case of the paper's
                                      name has them)
    figures.py --run RUN_DIR...       the per-run figures of any runs, into RUN_DIR/figures/

Reads the files the testbed wrote (time series as CSV or NumPy's .npy) and writes PNG and SVG
figures:
  case_<c>_joints     joint positions over time (the paper's Figs. 5a-10b)
  case_<c>_torques    estimated against true external joint torques, pushes shaded (Figs. 7a-10a),
                      and beside each joint the residual estimate - truth
  case_<c>_path       the tip path in the X-Y plane against the circle (Fig. 5b, 6b), and the
                      same path with its radial error magnified x1000
  case_<c>_error      the circle error over time
  fig11_radial_error  the drawn path's radial deviation from the circle against the angle, per
                      case, in micrometres (the whiteboards of Fig. 11, magnified)
  fig12_circle_error  RMS circle error per case, min-max bars over the repetitions, with the
                      paper's published values for cases III and V (Fig. 12; see --paper-cases)
  voigt_vs_maxwell    a joint's displacement after the same push under each law, from the
                      isolated-push runs in RESULTS_DIR/isolated/ (if present)
  kd_under_the_wag    plastic_ratio of one push under the wag against the laws' Kd, from the
                      sweep in RESULTS_DIR/isolated_kd/sweep.csv (if present)
  hand_force          the force a hand feels over time, stiff arm against Voigt against Maxwell,
                      for the press and the impact of RESULTS_DIR/human/ (if present)
  case_<c>_pushes     a contact sheet (the paper's Fig. 4): the first repetition's overview frame
                      at each push's peak, from the case's FRAMES_DIR (if given)
"""
import csv
import json
import math
import multiprocessing
import os
import sys
import warnings

import numpy

import matplotlib

matplotlib.use("Agg")
matplotlib.rcParams["svg.hashsalt"] = "testbed"  # deterministic SVG ids
matplotlib.rcParams["font.size"] = 9
import matplotlib.pyplot as plt  # noqa: E402

CASES = ["I", "II", "III", "IV", "V", "VI"]
# the paper's Fig. 12 (a real robot): mean, min, max of the RMS circle error, m
PAPER = {"III": (2.81e-5, 2.734e-5, 2.93e-5), "V": (4.61e-5, 4.484e-5, 4.673e-5)}
INK = {"I": "#141414", "II": "#1e46c8", "III": "#1e46c8", "IV": "#1e46c8", "V": "#c81e1e", "VI": "#c81e1e"}


def timeseries(run):
    """The path of a run folder's time series, timeseries.npy or timeseries.csv (None: neither)."""
    for name in ("timeseries.npy", "timeseries.csv"):
        path = os.path.join(run, name)
        if os.path.exists(path):
            return path
    return None


class BadResults(Exception):
    """A results file that is not as testbed writes it: the report names it and stops (exit 2)."""


def read_columns(path):
    """A time series as {column: values}, from either format."""
    try:
        if path.endswith(".npy"):
            table = numpy.load(path)
            return {name: table[name].astype(float).tolist() for name in table.dtype.names}
        with open(path) as f:
            header = f.readline().rstrip("\n").split(",")
            # NumPy's C parser: the same correctly rounded values as float(), a fifth of the time
            # of the csv module's
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")  # no rows: an empty table, not a warning
                table = numpy.loadtxt(f, delimiter=",", ndmin=2, dtype=float)
    except (OSError, ValueError, TypeError) as e:
        raise BadResults(f"{path}: not a time series as testbed writes it ({e})") from None
    if table.size == 0:
        return {name: [] for name in header}
    return {name: table[:, k].tolist() for k, name in enumerate(header)}


def save(fig, out, name):
    """Writes the figure as PNG and SVG; the caller (main) closes it, a test may inspect it."""
    fig.tight_layout()
    for ext in ("png", "svg"):
        fig.savefig(os.path.join(out, f"{name}.{ext}"), dpi=130, metadata={"Date": None} if ext == "svg" else None)
    return fig


def radial(c, summary):
    """(angle in degrees, radial deviation in m) of the drawn path (p_true) about the circle."""
    cx, cy = summary["circle_center_m"][0], summary["circle_center_m"][1]
    r = summary["circle_radius_m"]
    angle, deviation = [], []
    for x, y in zip(c["p_true_x"], c["p_true_y"]):
        angle.append(math.degrees(math.atan2(y - cy, x - cx)) % 360.0)
        deviation.append(math.hypot(x - cx, y - cy) - r)
    return angle, deviation


def joints_of(columns, prefix):
    return [k for k in range(1, 20) if f"{prefix}{k}" in columns]


def push_windows(columns):
    """[(start, end)] where a push acts."""
    t = columns["t"]
    force = [math.sqrt(x * x + y * y + z * z) for x, y, z in
             zip(columns["push_force_x"], columns["push_force_y"], columns["push_force_z"])]
    windows, start = [], None
    for ti, fi in zip(t, force):
        if fi > 0 and start is None:
            start = ti
        if fi == 0 and start is not None:
            windows.append((start, ti))
            start = None
    if start is not None:
        windows.append((start, t[-1]))
    return windows


def case_figures(results, out, case, run=None):
    run = run or os.path.join(results, f"case_{case}", "rep_00")
    path = timeseries(run)
    if path is None:
        return False
    c = read_columns(path)
    summary = json.load(open(os.path.join(run, "summary.json")))
    t = c["t"]
    joints = joints_of(c, "q_true")
    # a run that stopped is drawn as far as it ran, and says so
    status = summary.get("status", "ok")
    stopped = "" if status == "ok" else f" (stopped at {t[-1]:.2f} s: {status})"

    # joint positions
    fig, ax = plt.subplots(figsize=(6.4, 3.4))
    for k in joints:
        ax.plot(t, [math.degrees(v) for v in c[f"q_true{k}"]], lw=1, label=f"q{k}")
    for a, b in push_windows(c):
        ax.axvspan(a, b, color="0.85", lw=0)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("joint position (deg)")
    ax.set_title(f"Case {case}: joint positions{stopped}")
    ax.legend(ncol=7, fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.22))
    save(fig, out, f"case_{case}_joints")

    # external torques, estimated against true, pushes shaded
    windows = push_windows(c)
    if windows:
        shown = [k for k in joints if max(abs(v) for v in c[f"tau_ext_true{k}"]) > 1.0] or joints[:2]
        fig, grid = plt.subplots(len(shown), 2, figsize=(9.6, 1.5 + 1.3 * len(shown)), sharex=True,
                                 squeeze=False, gridspec_kw={"width_ratios": [3, 2]})
        for row, k in zip(grid, shown):
            ax, res = row
            for a, b in windows:
                ax.axvspan(a, b, color="0.88", lw=0)
                res.axvspan(a, b, color="0.88", lw=0)
            ax.plot(t, c[f"tau_ext_true{k}"], color="k", lw=1.2, label="true")
            ax.plot(t, c[f"tau_ext_hat{k}"], color="tab:orange", lw=0.9, ls="--", label="observer")
            ax.set_ylabel(f"joint {k} (N m)")
            res.plot(t, [h - x for h, x in zip(c[f"tau_ext_hat{k}"], c[f"tau_ext_true{k}"])],
                     color="tab:red", lw=0.8)
            res.axhline(0, color="0.5", lw=0.6)
            res.set_ylabel(f"residual {k} (N m)")
        grid[0][0].set_title(f"Case {case}: external joint torques, observer against truth (pushes shaded)"
                             f"{stopped}")
        grid[0][1].set_title("residual: observer - truth")
        grid[0][0].legend(fontsize=7, loc="upper right")
        grid[-1][0].set_xlabel("time (s)")
        grid[-1][1].set_xlabel("time (s)")
        save(fig, out, f"case_{case}_torques")

    # the tip path in the X-Y plane against the reference (the circle, or any other shape)
    # the desired path on top, dashed, so that the pen's line beneath it shows; beside it, for a
    # circle, the drawn path with its radial error magnified x1000
    circle = "circle_radius_m" in summary
    fig, axes = plt.subplots(1, 2 if circle else 1, figsize=(8.4 if circle else 4.2, 4.2), squeeze=False)
    ax = axes[0][0]
    ax.plot([1e3 * v for v in c["p_true_x"]], [1e3 * v for v in c["p_true_y"]], color=INK.get(case, "k"),
            lw=2.2, label="pen tip", zorder=2)
    ax.plot([1e3 * v for v in c["p_desired_x"]], [1e3 * v for v in c["p_desired_y"]],
            color="0.85", lw=0.9, ls=(0, (4, 3)), label="desired path", zorder=3)
    ax.set_aspect("equal")
    ax.set_xlabel("X (mm)")
    ax.set_ylabel("Y (mm)")
    ax.set_title(f"Case {case}: tip path{stopped}")
    ax.legend(fontsize=7, loc="center")
    if circle:
        mag = axes[0][1]
        cx, cy = summary["circle_center_m"][0], summary["circle_center_m"][1]
        r = summary["circle_radius_m"]
        angle, deviation = radial(c, summary)
        xs = [1e3 * (cx + (r + 1000 * d) * math.cos(math.radians(a))) for a, d in zip(angle, deviation)]
        ys = [1e3 * (cy + (r + 1000 * d) * math.sin(math.radians(a))) for a, d in zip(angle, deviation)]
        ring = [math.radians(k) for k in range(361)]
        mag.plot([1e3 * (cx + r * math.cos(a)) for a in ring], [1e3 * (cy + r * math.sin(a)) for a in ring],
                 color="0.6", lw=0.8, label="circle")
        mag.plot(xs, ys, color=INK.get(case, "k"), lw=0.8, label="pen tip, error x1000")
        mag.set_aspect("equal")
        mag.set_xlabel("X (mm)")
        mag.set_title(f"radial error x1000 (1 mm here = 1 µm); RMS {summary['radial_error_rms_m'] * 1e6:.1f} µm",
                      fontsize=8)
        mag.legend(fontsize=7, loc="center")
    save(fig, out, f"case_{case}_path")

    # the circle error over time
    fig, ax = plt.subplots(figsize=(6.4, 2.6))
    for a, b in windows:
        ax.axvspan(a, b, color="0.88", lw=0)
    ax.plot(t, [1e6 * v for v in c["error"]], color=INK.get(case, "k"), lw=0.8)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("circle error (µm)")
    ax.set_title(f"Case {case}: circle error |p(q) - p_d|, RMS {summary['circle_error_rms_m'] * 1e6:.1f} µm"
                 f"{stopped}")
    save(fig, out, f"case_{case}_error")
    return True


def fig11_radial_error(results, out):
    """Each case's drawn path, radial deviation from the circle against the angle (rep 0)."""
    runs = []
    for k in CASES:
        run = os.path.join(results, f"case_{k}", "rep_00")
        path = timeseries(run)
        if path is None:
            continue
        summary = json.load(open(os.path.join(run, "summary.json")))
        if "circle_radius_m" in summary:
            runs.append((k, radial(read_columns(path), summary)))
    if not runs:
        return None
    fig, axes = plt.subplots(len(runs), 1, figsize=(6.4, 1.0 + 1.1 * len(runs)), sharex=True, squeeze=False)
    for (k, (angle, deviation)), row in zip(runs, axes):
        ax = row[0]
        ax.plot(angle, [1e6 * d for d in deviation], ",", color=INK.get(k, "k"))
        ax.axhline(0, color="0.5", lw=0.6)
        ax.set_ylabel(f"{k} (µm)")
    axes[0][0].set_title("Fig. 11 magnified: the drawn path's radial deviation from the circle")
    axes[-1][0].set_xlabel("angle about the circle's centre (deg)")
    axes[-1][0].set_xlim(0, 360)
    axes[-1][0].set_xticks(range(0, 361, 45))
    return save(fig, out, "fig11_radial_error")


def fig12(results, out, paper_cases=None):
    path = os.path.join(results, "summary.csv")
    rows = {r["case"]: r for r in csv.DictReader(open(path))}
    cases = [k for k in CASES if k in rows] + sorted(k for k in rows if k not in CASES)
    if not cases:
        return
    fig, ax = plt.subplots(figsize=(6.4, 3.4))
    shown = []  # every value drawn, um: the axis hugs them
    # the cases every repetition of which stopped (their cells empty): no bar of ours, the paper's alone
    stopped = {k for k in cases if not rows[k].get("circle_error_rms_m_mean")}
    labelled = paper_labelled = False
    for i, k in enumerate(cases):
        if k not in stopped:
            mean, lo, hi = (float(rows[k][f"circle_error_rms_m_{s}"]) * 1e6 for s in ("mean", "min", "max"))
            shown += [lo, hi]
            # the min-max bar drawn thick behind a small hollow marker, so that both show
            ax.errorbar(i - 0.12, mean, yerr=[[mean - lo], [hi - mean]], fmt="o", ms=4, mfc="white",
                        color=INK.get(k, "k"), elinewidth=2.0, capsize=6, capthick=1.5,
                        label=None if labelled else "simulation (this testbed)")
            labelled = True
        if k in PAPER and (paper_cases is None or k in paper_cases):
            m, pl, ph = (v * 1e6 for v in PAPER[k])
            shown += [pl, ph]
            ax.errorbar(i + 0.12, m, yerr=[[m - pl], [ph - m]], fmt="s", ms=4, mfc="white", color="0.3",
                        elinewidth=2.0, capsize=6, capthick=1.5,
                        label=None if paper_labelled else "paper, real robot (Fig. 12)")
            paper_labelled = True
    if not shown:
        plt.close(fig)
        return
    ax.set_xticks(range(len(cases)))
    ax.set_xticklabels([f"case {k}\n(stopped)" if k in stopped else f"case {k}" for k in cases])
    ax.set_xlim(-0.5, len(cases) - 0.5)  # (each case in its place: a lone one, the stopped ones)
    ax.set_ylabel("RMS circle error (µm)")
    ax.set_yscale("log")
    low, high = min(shown) / 1.5, max(shown) * 1.5
    ticks = [v for v in (0.5, 1, 2, 5, 10, 20, 50, 100, 200, 500, 1000, 2000, 5000) if low <= v <= high]
    ax.set_yticks(ticks)
    ax.set_yticklabels([f"{v:g}" for v in ticks])
    ax.minorticks_off()
    ax.set_ylim(low, high)
    ax.set_title("Fig. 12: RMS circle error over the repetitions (min-max bars)")
    ax.legend(fontsize=7)
    return save(fig, out, "fig12_circle_error")


def voigt_vs_maxwell(results, out):
    runs = {}
    for law in ("voigt", "maxwell"):
        path = timeseries(os.path.join(results, "isolated", f"case_isolated_{law}", "rep_00"))
        if path is not None:
            runs[law] = read_columns(path)
    if len(runs) < 2 or "q_ref1" not in runs["voigt"]:
        return False
    c = runs["voigt"]
    # the joint the push moves most
    k = max(joints_of(c, "q_true"), key=lambda j: max(abs(a - b) for a, b in zip(c[f"q_true{j}"], c[f"q_ref{j}"])))
    fig, ax = plt.subplots(figsize=(6.4, 3.0))
    for a, b in push_windows(c):
        ax.axvspan(a, b, color="0.88", lw=0)
    for law, colour in (("voigt", "tab:green"), ("maxwell", "tab:purple")):
        r = runs[law]
        ax.plot(r["t"], [math.degrees(a - b) for a, b in zip(r[f"q_true{k}"], r[f"q_ref{k}"])], color=colour,
                lw=1.2, label=f"{law.capitalize()} ({'elastic' if law == 'voigt' else 'plastic'})")
    ax.axhline(0, color="0.5", lw=0.6)
    ax.set_xlabel("time (s)")
    ax.set_ylabel(f"joint {k} displacement (deg)")
    ax.set_title("The same push under each law: elastic return against plastic offset")
    ax.legend(fontsize=8)
    save(fig, out, "voigt_vs_maxwell")
    return True


def kd_under_the_wag(results, out):
    path = os.path.join(results, "isolated_kd", "sweep.csv")
    if not os.path.exists(path):
        return False
    points = {}
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            if row["status"] != "ok" or not row["max_plastic_ratio"]:
                continue  # (a run that stopped, or whose push its end cut off)
            law = "voigt" if "voigt" in row["case"] else "maxwell"
            points.setdefault(law, {}).setdefault(float(row["tasks.2.Kd"]), []).append(float(row["max_plastic_ratio"]))
    fig, ax = plt.subplots(figsize=(6.4, 3.0))
    ax.axhspan(0.8, 1.2, color="tab:purple", alpha=0.12, lw=0)
    ax.axhspan(0.0, 0.1, color="tab:green", alpha=0.12, lw=0)
    for law, colour in (("voigt", "tab:green"), ("maxwell", "tab:purple")):
        if law not in points:
            continue
        kd = sorted(points[law])
        mean = [sum(points[law][k]) / len(points[law][k]) for k in kd]
        lo = [m - min(points[law][k]) for m, k in zip(mean, kd)]
        hi = [max(points[law][k]) - m for m, k in zip(mean, kd)]
        ax.errorbar(kd, mean, yerr=[lo, hi], color=colour, marker="o", ms=4, capsize=3, lw=1.2,
                    label=f"{law.capitalize()} (mean, min-max over the repetitions)")
    ax.axvline(100, color="0.4", lw=0.8, ls="--")
    ax.text(105, ax.get_ylim()[1] * 0.92, "paper's Kd", fontsize=7, color="0.3")
    ax.set_xscale("log")
    values = sorted({k for law in points.values() for k in law})
    ax.set_xticks(values)
    ax.set_xticklabels([f"{v:g}" for v in values])
    ax.minorticks_off()
    ax.set_xlabel("Kd (N m/rad), Md = 2, Cd = 60")
    ax.set_ylabel("plastic_ratio after one push")
    ax.set_title("One push under the wag: settled offset / predicted, against Kd")
    ax.legend(fontsize=7)
    return save(fig, out, "kd_under_the_wag")


def hand_force(results, out):
    # in the hands' runs nothing else pushes: the applied force is the hand's
    runs = {}
    for kind in ("press", "impact"):
        for law in ("stiff", "voigt", "maxwell"):
            path = timeseries(os.path.join(results, "human", f"case_{kind}_{law}", "rep_00"))
            if path is not None:
                runs[(kind, law)] = read_columns(path)
    if not runs:
        return False
    fig, axes = plt.subplots(1, 2, figsize=(9.0, 3.0))
    colours = {"stiff": "0.2", "voigt": "tab:green", "maxwell": "tab:purple"}
    for ax, kind, window in ((axes[0], "press", (1.9, 6.5)), (axes[1], "impact", (2.05, 2.13))):
        for law in ("stiff", "voigt", "maxwell"):
            c = runs.get((kind, law))
            if c is None:
                continue
            t = [x for x in c["t"] if window[0] <= x <= window[1]]
            k0 = c["t"].index(t[0])
            f = [math.sqrt(x * x + y * y + z * z) for x, y, z in
                 zip(c["push_force_x"], c["push_force_y"], c["push_force_z"])][k0:k0 + len(t)]
            ax.plot(t, f, color=colours[law], lw=1.2, label=law if law == "stiff" else law.capitalize())
        ax.set_xlabel("time (s)")
        ax.set_ylabel("force on the hand (N)")
        ax.set_title("press to 30 N and hold 3 s" if kind == "press" else "impact at 0.25 m/s (2 ms samples)")
        ax.legend(fontsize=8)
    save(fig, out, "hand_force")
    return True


def contact_sheet(results, frames_dir, out, case):
    """The overview frames at each push's peak, side by side (rep 0's frames, from frames_dir)."""
    run = os.path.join(results, f"case_{case}", "rep_00", "summary.json")
    if not os.path.isdir(frames_dir) or not os.path.exists(run):
        return None
    with open(run) as f:
        summary = json.load(f)
    frames = sorted(n for n in os.listdir(frames_dir) if n.startswith("frame_") and n.endswith(".png"))
    pushes = summary.get("pushes", [])
    if not frames or not pushes or summary.get("duration_s", 0) <= 0:
        return None
    fps = round(len(frames) / summary["duration_s"])  # frame k shows the time k / fps
    shown = []
    for k, p in enumerate(pushes):
        t = p["start_s"] + 0.5 * p["duration_s"]
        index = min(len(frames) - 1, max(0, round(t * fps)))
        shown.append((k + 1, index, p))
    import matplotlib.image as mpimg
    cols = min(3, len(shown))
    rows = (len(shown) + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(3.4 * cols, 2.2 * rows), squeeze=False)
    for ax in axes.flat:
        ax.set_axis_off()
    for ax, (k, index, p) in zip(axes.flat, shown):
        # (an RGB frame given as RGBA, opaque as matplotlib would make it: it would convert the
        # frame again for each file it writes)
        image = mpimg.imread(os.path.join(frames_dir, frames[index]))
        if image.ndim == 3 and image.shape[2] == 3:
            rgba = numpy.empty(image.shape[:2] + (4,), dtype=image.dtype)
            rgba[..., :3] = image
            rgba[..., 3] = 255 if image.dtype == numpy.uint8 else 1
            image = rgba
        ax.imshow(image)
        ax.set_title(f"push {k}: t = {index / fps:.2f} s, {p['peak_force_n']:.0f} N", fontsize=8)
    fig.suptitle(f"Case {case}: the arm at each push's peak", fontsize=8)
    return save(fig, out, f"case_{case}_pushes")


def draw(job):
    """One figure of the report: (function, its arguments); whether it drew anything."""
    f, args = job
    try:
        return bool(f(*args))
    finally:
        plt.close("all")


def main():
    if len(sys.argv) >= 2 and sys.argv[1] in ("-h", "--help"):
        print(__doc__)
        return
    if len(sys.argv) >= 3 and sys.argv[1] == "--run":
        refused = False
        for run in sys.argv[2:]:
            # (a run's folder holds its summary.json, and its time series unless --no-timeseries)
            if not os.path.isfile(os.path.join(run, "summary.json")):
                reps = sorted(d for d in os.listdir(run) if d.startswith("rep_")) if os.path.isdir(run) else []
                hint = f"; give a run's folder, e.g. {os.path.join(run, reps[0])}" if reps else ""
                print(f"figures.py: {run}: not a run's folder (no summary.json){hint}", file=sys.stderr)
                refused = True
                continue
            if timeseries(run) is None:
                print(f"figures.py: {run}: no time series (the run was made with --no-timeseries, or it "
                      "failed before it ran): no figures", file=sys.stderr)
                refused = True
                continue
            try:
                summary = json.load(open(os.path.join(run, "summary.json")))
                out = os.path.join(run, "figures")
                os.makedirs(out, exist_ok=True)
                case_figures(None, out, summary["case"], run)
            except BadResults as e:
                print(f"figures.py: {e}", file=sys.stderr)
                refused = True
                continue
            plt.close("all")
            print(f"figures of {run} in {out}")
        if refused:
            sys.exit(2)
        return
    if len(sys.argv) < 2 or sys.argv[1].startswith("-"):
        sys.exit(__doc__)
    results = sys.argv[1]
    out, frames, paper_cases = os.path.join(results, "figures"), {}, None
    rest = sys.argv[2:]
    while rest:
        if len(rest) < 2 or rest[0] not in ("--out", "--frames", "--paper-cases"):
            sys.exit(__doc__)
        if rest[0] == "--out":
            out = rest[1]
        elif rest[0] == "--paper-cases":
            paper_cases = {k for k in rest[1].split(",") if k}
        elif "=" in rest[1] and rest[1].split("=", 1)[0] in CASES:
            case, frames[case] = rest[1].split("=", 1)
        else:
            sys.exit(f"figures.py: --frames '{rest[1]}': expected CASE=FRAMES_DIR, CASE one of {', '.join(CASES)}")
        rest = rest[2:]
    os.makedirs(out, exist_ok=True)
    # every figure on its own, the slowest first, as many at once as there are cores (each figure
    # is drawn alone in its process, so the files are those of one process drawing them in turn)
    jobs = [(fig11_radial_error, (results, out))] + [(case_figures, (results, out, k)) for k in CASES]
    jobs += [(contact_sheet, (results, frames[k], out, k)) for k in CASES if k in frames]
    jobs += [(fig12, (results, out, paper_cases))]
    jobs += [(f, (results, out)) for f in (voigt_vs_maxwell, kd_under_the_wag, hand_force)]
    workers = min(len(jobs), len(os.sched_getaffinity(0)))
    pool = None
    if workers > 1:
        try:
            pool = multiprocessing.get_context("fork").Pool(workers)
        except OSError as e:  # no shared memory for the pool's locks (some containers): in turn
            print(f"figures.py: drawing the figures in turn ({e})", file=sys.stderr)
    try:
        if pool is not None:
            with pool:
                made = pool.map(draw, jobs, chunksize=1)
        else:
            made = [draw(job) for job in jobs]
    except BadResults as e:
        print(f"figures.py: {e}", file=sys.stderr)
        sys.exit(2)
    made = [args[2] for (f, args), drew in zip(jobs, made) if f is case_figures and drew]
    # (where --out names a folder the caller moves into place, it says where they went)
    where = "" if "--out" in sys.argv[2:] else f" in {out}"
    print(f"figures for cases {', '.join(made) or 'none'}{where}")


if __name__ == "__main__":
    main()
