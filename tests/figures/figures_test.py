#!/usr/bin/env python3
"""The report's plots (tools/figures.py) on synthetic results with known answers: each figure
shows what it claims, measured on the figure's data and on its PNG."""
import csv
import json
import math
import os
import shutil
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "tools"))
import figures  # noqa: E402
import matplotlib.image  # noqa: E402
import numpy  # noqa: E402

CENTER, RADIUS = (0.61, 0.10), 0.1


def deviation(theta):
    return 5e-6 * math.sin(3 * theta)  # the drawn path's radial error, m


def write_run(results, case, torque_offset=0.3, npy=False, status="ok"):
    run = os.path.join(results, f"case_{case}", "rep_00")
    os.makedirs(run, exist_ok=True)
    names = (["t"] + [f"q_true{j}" for j in range(1, 8)] + [f"tau_ext_true{j}" for j in range(1, 8)]
             + [f"tau_ext_hat{j}" for j in range(1, 8)]
             + ["p_desired_x", "p_desired_y", "p_desired_z", "p_true_x", "p_true_y", "p_true_z",
                "push_force_x", "push_force_y", "push_force_z", "error"])
    rows = []
    for k in range(720):
        t = 0.01 * k
        theta = 2 * math.pi * k / 720
        r = RADIUS + deviation(theta)
        push = 50.0 if 100 <= k < 150 else 0.0
        tau = [push * 0.5 * (j == 1) for j in range(1, 8)]
        rows.append([t] + [0.1 * j for j in range(1, 8)] + tau + [x + torque_offset * (j == 0) for j, x in enumerate(tau)]
                    + [CENTER[0] + RADIUS * math.cos(theta), CENTER[1] + RADIUS * math.sin(theta), 0.008,
                       CENTER[0] + r * math.cos(theta), CENTER[1] + r * math.sin(theta), 0.008,
                       0.0, push, 0.0, abs(deviation(theta))])
    if npy:  # as the testbed writes it: float32 fields named as the CSV's columns
        table = numpy.array([tuple(r) for r in rows], dtype=[(n, "<f4") for n in names])
        numpy.save(os.path.join(run, "timeseries.npy"), table)
    else:
        with open(os.path.join(run, "timeseries.csv"), "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(names)
            w.writerows(rows)
    with open(os.path.join(run, "summary.json"), "w") as f:
        json.dump({"case": case, "status": status, "circle_center_m": [CENTER[0], CENTER[1], 0.008],
                   "circle_radius_m": RADIUS, "circle_error_rms_m": 3.5e-6, "radial_error_rms_m": 3.5e-6}, f)


def write_summary(results, rows):
    """A summary.csv of the circle error's columns, one row per case ("case,mean,min,max")."""
    with open(os.path.join(results, "summary.csv"), "w") as f:
        f.write("case,circle_error_rms_m_mean,circle_error_rms_m_min,circle_error_rms_m_max\n")
        f.write("".join(row + "\n" for row in rows))


def pixels(png, colour, tolerance=0.06):
    image = matplotlib.image.imread(png)
    return sum(1 for row in image for p in row
               if all(abs(p[i] - colour[i]) <= tolerance for i in range(3)))


class Figures(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="testbed_figures_")
        self.out = os.path.join(self.dir, "figures")
        os.makedirs(self.out)

    def tearDown(self):
        figures.plt.close("all")
        shutil.rmtree(self.dir)

    def test_fig12_axis_hugs_the_values_and_names_micrometres(self):
        with open(os.path.join(self.dir, "summary.csv"), "w") as f:
            f.write("case,circle_error_rms_m_mean,circle_error_rms_m_min,circle_error_rms_m_max\n"
                    "I,2.8e-06,2.7e-06,2.9e-06\nIII,9.4e-06,9.0e-06,9.9e-06\n")
        ax = figures.fig12(self.dir, self.out).axes[0]
        low, high = ax.get_ylim()
        self.assertGreaterEqual(low, 2.7 / 2)   # no empty decade below the smallest value
        self.assertLessEqual(high, 29.3 * 2)   # nor above the largest (the paper's III: 29.3)
        self.assertIn("µm", ax.get_ylabel())
        # the min-max bars are drawn wider than the markers, hollow markers on top
        bars = [c for c in ax.collections if c.get_linewidth()[0] >= 2.0]
        self.assertGreaterEqual(len(bars), 3)

    def test_fig12_gives_the_papers_values_to_the_papers_experiments_alone_each_case_in_its_place(self):
        write_summary(self.dir, ["V,4.0e-05,3.9e-05,4.1e-05"])
        # a lone case: its bar and the paper's square about its tick, not at the axes' edges
        ax = figures.fig12(self.dir, self.out).axes[0]
        self.assertEqual(ax.get_xlim(), (-0.5, 0.5))
        self.assertEqual(sorted({line.get_xdata()[0] for line in ax.lines}), [-0.12, 0.12])
        # the paper's square is named in the legend whichever of its cases is shown
        self.assertIn("paper, real robot (Fig. 12)", [t.get_text() for t in ax.get_legend().get_texts()])
        figures.plt.close("all")
        # runs that are not the paper's case V (the report names those that are): no square
        ax = figures.fig12(self.dir, self.out, paper_cases={"III"}).axes[0]
        self.assertEqual({line.get_xdata()[0] for line in ax.lines}, {-0.12})
        self.assertNotIn("paper, real robot (Fig. 12)", [t.get_text() for t in ax.get_legend().get_texts()])

    def test_kd_sweep_labels_every_kd_it_ran(self):
        os.makedirs(os.path.join(self.dir, "isolated_kd"))
        with open(os.path.join(self.dir, "isolated_kd", "sweep.csv"), "w") as f:
            f.write("point,tasks.2.Kd,case,rep,seed,status,tracking,max_plastic_ratio\n")
            for i, kd in enumerate((100, 200, 400, 800, 1800, 3600)):
                for law in ("isolated_voigt_wag", "isolated_maxwell_wag"):
                    f.write(f"point_{i:03d},{kd},{law},0,1,ok,ok,0.5\n")
        ax = figures.kd_under_the_wag(self.dir, self.out).axes[0]
        self.assertEqual([t.get_text() for t in ax.get_xticklabels()],
                         ["100", "200", "400", "800", "1800", "3600"])

    def test_a_runs_time_series_reads_the_same_from_npy_as_from_csv(self):
        write_run(os.path.join(self.dir, "csv"), "I")
        write_run(os.path.join(self.dir, "npy"), "I", npy=True)
        run = os.path.join("case_I", "rep_00")
        from_csv = figures.read_columns(figures.timeseries(os.path.join(self.dir, "csv", run)))
        from_npy = figures.read_columns(figures.timeseries(os.path.join(self.dir, "npy", run)))
        self.assertTrue(figures.timeseries(os.path.join(self.dir, "npy", run)).endswith(".npy"))
        self.assertEqual(list(from_csv), list(from_npy))
        single = {name: [float(numpy.float32(x)) for x in values] for name, values in from_csv.items()}
        self.assertEqual(single, from_npy)  # the values, to single precision
        self.assertTrue(figures.case_figures(os.path.join(self.dir, "npy"), self.out, "I"))
        self.assertIsNone(figures.timeseries(self.dir))

    def test_torques_show_the_residual_beside_each_joint(self):
        write_run(self.dir, "III")
        figures.case_figures(self.dir, self.out, "III")
        fig = [figures.plt.figure(n) for n in figures.plt.get_fignums()
               if "torques" in figures.plt.figure(n).axes[0].get_title()][0]
        residual = [ax for ax in fig.axes if ax.get_title().startswith("residual")][0]
        self.assertAlmostEqual(max(residual.lines[0].get_ydata()), 0.3, places=9)  # the offset

    def test_a_run_that_stopped_says_so_in_each_of_its_figures(self):
        for status, said in (("ok", None), ("limit_violation", " (stopped at 7.19 s: limit_violation)")):
            write_run(self.dir, "III", status=status)
            figures.case_figures(self.dir, self.out, "III")
            titles = [figures.plt.figure(n).axes[0].get_title() for n in figures.plt.get_fignums()]
            self.assertEqual(len(titles), 4)  # joints, torques, path, error
            for title in titles:
                if said is None:
                    self.assertNotIn("stopped", title)
                else:
                    self.assertTrue(title.endswith(said), title)
            figures.plt.close("all")

    def test_path_shows_the_desired_circle_over_the_pen_and_the_error_magnified(self):
        write_run(self.dir, "I")
        figures.case_figures(self.dir, self.out, "I")
        fig = [figures.plt.figure(n) for n in figures.plt.get_fignums()
               if "tip path" in figures.plt.figure(n).axes[0].get_title()][0]
        path, magnified = fig.axes
        pen, desired = path.lines
        self.assertGreater(desired.get_zorder(), pen.get_zorder())
        # x1000: the plotted radius is r + 1000 e (mm)
        line = magnified.lines[1]
        for x, y, k in zip(line.get_xdata()[::60], line.get_ydata()[::60], range(0, 720, 60)):
            r = math.hypot(x - 1e3 * CENTER[0], y - 1e3 * CENTER[1])
            self.assertAlmostEqual(r, 1e3 * (RADIUS + 1000 * deviation(2 * math.pi * k / 720)), delta=1e-6)
        # and both lines are in the picture
        png = os.path.join(self.out, "case_I_path.png")
        self.assertGreater(pixels(png, (0.08, 0.08, 0.08)), 500)     # the pen's black
        self.assertGreater(pixels(png, (0.85, 0.85, 0.85), 0.03), 200)  # the dashes on it

    def test_fig11_magnified_shows_each_case_in_its_own_axes_in_micrometres(self):
        for case in ("I", "III", "V"):
            write_run(self.dir, case)
        fig = figures.fig11_radial_error(self.dir, self.out)
        self.assertEqual(len(fig.axes), 3)
        for ax in fig.axes:
            ys = ax.lines[0].get_ydata()
            self.assertAlmostEqual(max(ys), 5.0, delta=0.05)  # 5 um, shown as 5
            self.assertIn("µm", ax.get_ylabel())
        png = os.path.join(self.out, "fig11_radial_error.png")
        for colour in ((0.08, 0.08, 0.08), (0.12, 0.27, 0.78), (0.78, 0.12, 0.12)):
            self.assertGreater(pixels(png, colour, 0.1), 100, colour)


class ContactSheet(unittest.TestCase):
    def test_shows_the_frame_at_each_pushs_peak(self):
        from PIL import Image
        # the renderer's frames are RGB (shown opaque); frames with an alpha channel as they are
        for mode in ("RGB", "RGBA"):
            with self.subTest(mode=mode):
                self.check_sheet(Image, mode)

    def check_sheet(self, Image, mode):
        root = tempfile.mkdtemp(prefix="testbed_sheet_")
        try:
            results, renders = os.path.join(root, "results"), os.path.join(root, "renders")
            frames = os.path.join(renders, "case_IV", "overview")
            os.makedirs(frames)
            # 2 s at 30 fps: frame k is grey level 4 k (of 255)
            for k in range(60):
                image = numpy.full((9, 16, len(mode)), 4 * k, dtype=numpy.uint8)
                if mode == "RGBA":
                    image[..., 3] = 128  # (translucent: shown as it is)
                Image.fromarray(image, mode).save(os.path.join(frames, f"frame_{k:05d}.png"))
            run = os.path.join(results, "case_IV", "rep_00")
            os.makedirs(run)
            pushes = [{"start_s": 0.3, "duration_s": 0.4, "peak_force_n": 100.0},
                      {"start_s": 1.2, "duration_s": 0.2, "peak_force_n": 150.0}]
            with open(os.path.join(run, "summary.json"), "w") as f:
                json.dump({"duration_s": 2.0, "pushes": pushes, "seed": 3}, f)
            out = os.path.join(results, "figures")
            os.makedirs(out)
            # (which frames are the run's is testbed report's to say: it passes their folder)
            fig = figures.contact_sheet(results, frames, out, "IV")
            self.assertIsNotNone(fig)
            shown = [ax.images[0].get_array() for ax in fig.axes if ax.images]
            self.assertEqual(len(shown), 2)
            png = os.path.join(out, "case_IV_pushes.png")
            self.assertTrue(os.path.exists(png))
            for image, k in zip(shown, (15, 39)):  # 0.5 s and 1.3 s at 30 fps
                self.assertAlmostEqual(float(image[4, 8, 0]), 4 * k / 255.0, delta=0.5 / 255)
                if mode == "RGB":  # opaque, at the frame's own grey
                    self.assertEqual(float(image[4, 8, 3]), 1.0)
                    grey = 4 * k / 255.0
                    self.assertGreater(pixels(png, (grey, grey, grey), 1.5 / 255), 100, k)
                else:  # its alpha kept
                    self.assertAlmostEqual(float(image[4, 8, 3]), 128 / 255.0, delta=0.5 / 255)
            self.assertIsNone(figures.contact_sheet(results, frames, out, "I"))  # no run
            self.assertIsNone(figures.contact_sheet(results, os.path.join(renders, "none"), out, "IV"))
        finally:
            figures.plt.close("all")
            shutil.rmtree(root)


class Reading(unittest.TestCase):
    def test_csv_values_are_those_float_reads(self):
        texts = ["0", "-0", "1e-45", "3.4028235e+38", "0.1", "-2.5e-07", "123456.79", "nan", "inf",
                 "-inf", "7"]
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "timeseries.csv")
            with open(path, "w") as f:
                f.write("t,a\n" + "".join(f"{k},{x}\n" for k, x in enumerate(texts)))
            columns = figures.read_columns(path)
            self.assertEqual(list(columns), ["t", "a"])
            self.assertEqual(columns["t"], [float(k) for k in range(len(texts))])
            for got, text in zip(columns["a"], texts):
                want = float(text)
                self.assertTrue(got == want or (math.isnan(got) and math.isnan(want)), text)
                self.assertEqual(math.copysign(1, got), math.copysign(1, want), text)
            with open(path, "w") as f:
                f.write("t,a\n")  # a header and no rows: empty columns
            self.assertEqual(figures.read_columns(path), {"t": [], "a": []})
            with open(path, "w") as f:
                f.write("t,a\n0,1\n1\n")  # cut short: named, not a bare parser error
            with self.assertRaises(figures.BadResults) as caught:
                figures.read_columns(path)
            self.assertIn(path + ": not a time series as testbed writes it", str(caught.exception))

    def test_a_broken_time_series_stops_the_figures_naming_it(self):
        import subprocess
        script = os.path.join(os.path.dirname(__file__), "..", "..", "tools", "figures.py")
        root = tempfile.mkdtemp(prefix="testbed_broken_")
        try:
            write_run(root, "I")
            write_summary(root, ["I,2.8e-06,2.7e-06,2.9e-06"])
            series = os.path.join(root, "case_I", "rep_00", "timeseries.csv")
            with open(series) as f:
                text = f.read()
            with open(series, "w") as f:
                f.write(text[: len(text) // 2].rsplit(",", 1)[0] + "\n")
            done = subprocess.run([sys.executable, script, root], capture_output=True, text=True)
            self.assertEqual(done.returncode, 2, done.stderr)
            self.assertIn(series + ": not a time series as testbed writes it", done.stderr)
            self.assertNotIn("Traceback", done.stderr)
        finally:
            shutil.rmtree(root)


class Report(unittest.TestCase):
    def test_drawn_in_parallel_the_figures_are_those_drawn_in_turn(self):
        import hashlib
        import subprocess
        script = os.path.join(os.path.dirname(__file__), "..", "..", "tools", "figures.py")
        root = tempfile.mkdtemp(prefix="testbed_report_")
        try:
            for case in ("I", "III"):
                write_run(root, case)
            with open(os.path.join(root, "summary.csv"), "w") as f:
                f.write("case,circle_error_rms_m_mean,circle_error_rms_m_min,circle_error_rms_m_max\n"
                        "I,2.8e-06,2.7e-06,2.9e-06\nIII,9.4e-06,9.0e-06,9.9e-06\n")
            digests = []
            for cpus in ("0", "0,1"):  # one process, then as many as the machine has (two here)
                shutil.rmtree(os.path.join(root, "figures"), ignore_errors=True)
                done = subprocess.run(["taskset", "-c", cpus, sys.executable, script, root],
                                      capture_output=True, text=True)
                self.assertEqual(done.returncode, 0, done.stderr)
                self.assertIn("figures for cases I, III", done.stdout)
                out = os.path.join(root, "figures")
                names = sorted(os.listdir(out))
                self.assertGreaterEqual(len(names), 2 * 10)  # 4 per case x 2, fig11, fig12: PNG and SVG
                digests.append({n: hashlib.sha256(open(os.path.join(out, n), "rb").read()).hexdigest()
                                for n in names})
            self.assertEqual(digests[0], digests[1])
        finally:
            shutil.rmtree(root)

    def test_without_a_pool_the_figures_are_drawn_in_turn(self):
        import contextlib
        import io
        from unittest import mock
        root = tempfile.mkdtemp(prefix="testbed_report_")
        try:
            write_run(root, "I")
            write_summary(root, ["I,2.8e-06,2.7e-06,2.9e-06"])

            def no_pool(method):
                raise OSError(38, "Function not implemented")

            said = io.StringIO()
            with mock.patch.object(figures.multiprocessing, "get_context", no_pool), \
                    mock.patch.object(figures.os, "sched_getaffinity", lambda pid: {0, 1}), \
                    mock.patch.object(sys, "argv", ["figures.py", root]), contextlib.redirect_stderr(said), \
                    contextlib.redirect_stdout(io.StringIO()):
                figures.main()
            self.assertIn("in turn", said.getvalue())
            self.assertTrue(os.path.exists(os.path.join(root, "figures", "case_I_error.png")))
        finally:
            shutil.rmtree(root)

    def test_a_figure_that_fails_fails_the_report(self):
        import subprocess
        script = os.path.join(os.path.dirname(__file__), "..", "..", "tools", "figures.py")
        root = tempfile.mkdtemp(prefix="testbed_report_")
        try:
            write_run(root, "I")
            write_run(root, "III")
            with open(os.path.join(root, "case_III", "rep_00", "summary.json"), "w") as f:
                f.write("{ not json")
            done = subprocess.run([sys.executable, script, root], capture_output=True, text=True)
            self.assertNotEqual(done.returncode, 0)
            self.assertIn("JSONDecodeError", done.stderr)
        finally:
            shutil.rmtree(root)


class CommandLine(unittest.TestCase):
    def test_help_prints_the_usage_and_exits_zero(self):
        import subprocess
        script = os.path.join(os.path.dirname(__file__), "..", "..", "tools", "figures.py")
        for flag in ("--help", "-h"):
            done = subprocess.run([sys.executable, script, flag], capture_output=True, text=True)
            self.assertEqual(done.returncode, 0, done.stderr)
            self.assertIn("figures.py RESULTS_DIR", done.stdout)

    def test_run_figures_of_what_is_no_run_or_has_no_time_series_say_so(self):
        import subprocess
        script = os.path.join(os.path.dirname(__file__), "..", "..", "tools", "figures.py")
        root = tempfile.mkdtemp(prefix="testbed_runs_")
        try:
            write_run(root, "I")
            case, run = os.path.join(root, "case_I"), os.path.join(root, "case_I", "rep_00")
            done = subprocess.run([sys.executable, script, "--run", case], capture_output=True, text=True)
            self.assertEqual(done.returncode, 2, done.stderr)
            self.assertIn(f"{case}: not a run's folder (no summary.json); give a run's folder, e.g. {run}",
                          done.stderr)
            os.remove(os.path.join(run, "timeseries.csv"))
            done = subprocess.run([sys.executable, script, "--run", run], capture_output=True, text=True)
            self.assertEqual(done.returncode, 2, done.stderr)
            self.assertIn(f"{run}: no time series", done.stderr)
            self.assertFalse(os.path.exists(os.path.join(run, "figures")))  # (no empty folder)
        finally:
            shutil.rmtree(root)


if __name__ == "__main__":
    unittest.main()
