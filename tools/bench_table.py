#!/usr/bin/env python3
"""Prints the performance budgets from the benchmarks' JSON files (tools/bench.sh).

Usage: bench_table.py DIR   (DIR holds controller.json, render.json, batch.json, step.callgrind and,
after tools/bench.sh --long, long.json)
Every figure is the median over the benchmark's repetitions; ratios are of medians measured in
the same run.
"""
import json
import os
import sys

UNIT = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}


def medians(path):
    """run name -> {"s": real time per iteration in seconds, counters...}"""
    out = {}
    if not os.path.exists(path):
        return out
    with open(path) as f:
        data = json.load(f)
    for b in data["benchmarks"]:
        if b.get("run_type") == "aggregate" and b.get("aggregate_name") != "median":
            continue
        if b.get("error_occurred"):
            continue  # a benchmark that failed gives no figure (its row is left out)
        name = b["run_name"].replace("/iterations:", "#").split("#")[0].replace("/real_time", "")
        entry = {k: v for k, v in b.items() if isinstance(v, (int, float))}
        entry["s"] = b["real_time"] * UNIT[b["time_unit"]]
        out[name] = entry
    return out


def step_instructions(path):
    """instructions per Controller::Step from callgrind's output (bench.sh), or None"""
    if not os.path.exists(path):
        return None
    total, calls, into_step, caller_is_step = 0, 0, False, False
    with open(path) as f:
        for line in f:
            if line.startswith("totals:"):
                total = int(line.split()[1])
            elif line.startswith("fn="):
                caller_is_step = "controller::Controller::Step(" in line
            elif line.startswith("cfn="):
                into_step = "controller::Controller::Step(" in line and not caller_is_step
            elif line.startswith("calls=") and into_step:
                calls += int(line[6:].split()[0])
                into_step = False
    return total / calls if total and calls else None


def share(what, more, less, whole, digits=0):
    """'WHAT: x % of WHOLE', what `more` costs beyond `less` as a share of `more`. Faster with the
    work than without it is the shared host's noise, not a figure."""
    d = 100.0 * (more - less) / more
    if d < 0:
        return "%s: not measurable (%.*f %% faster with it than without: the host's noise)" % (what, digits, -d)
    return "%s: %.*f %% of %s" % (what, digits, d, whole)


def main(directory):
    c = medians(os.path.join(directory, "controller.json"))
    r = medians(os.path.join(directory, "render.json"))
    b = medians(os.path.join(directory, "batch.json"))
    rows = []

    def row(what, figure, budget="", met=None):
        rows.append((what, figure, budget, "" if met is None else ("met" if met else "**not met**")))

    def have(d, *names):
        return all(n in d for n in names)

    if have(c, "BM_ControllerStep_CaseVI", "BM_KdlPeerStep"):
        ours, kdl = c["BM_ControllerStep_CaseVI"]["s"], c["BM_KdlPeerStep"]["s"]
        row("controller step, case VI's stack", "%.2f us" % (ours * 1e6), "<= 1.5 us", ours <= 1.5e-6)
        row("the same work in orocos KDL", "%.2f us: ours %.1fx faster" % (kdl * 1e6, kdl / ours), ">= 8x",
            kdl / ours >= 8)
    instructions = step_instructions(os.path.join(directory, "step.callgrind"))
    if instructions:
        row("the same step in instructions (callgrind; the host's speed aside)", "%.0f" % instructions)
    parts = ["BM_Part_FkJacobian", "BM_Part_MomentumCoriolisGravity", "BM_Part_OneDlsLevel", "BM_Part_Observer"]
    if have(c, *parts):
        row("parts: FK + Jacobian / p = M qd, C^T qd, g / one DLS level / observer",
            " / ".join("%.2f" % (c[p]["s"] * 1e6) for p in parts) + " us")
    levels = ["BM_ControllerStep_Levels/%d" % i for i in range(1, 6)]
    if have(c, *levels):
        row("step with 1..5 priority levels", ", ".join("%.2f" % (c[l]["s"] * 1e6) for l in levels) + " us")
    if have(c, "BM_ControllerStep_Joints/7", "BM_ControllerStep_Joints/14"):
        j7, j14 = c["BM_ControllerStep_Joints/7"]["s"], c["BM_ControllerStep_Joints/14"]["s"]
        row("step of case VI's stack on a synthetic chain of 7 / 14 joints",
            "%.2f / %.2f us (%.2fx for twice the joints)" % (j7 * 1e6, j14 * 1e6, j14 / j7))
    if have(c, "BM_ClosedLoop_CaseII", "BM_BareMjStep_CaseII"):
        loop, bare = c["BM_ClosedLoop_CaseII"]["s"], c["BM_BareMjStep_CaseII"]["s"]
        row("a 17.3 s run of case II, nothing written, against bare mj_step",
            "%.0f ms vs %.0f ms: %.2fx, %.0fx real time" % (loop * 1e3, bare * 1e3, loop / bare, 17.3 / loop),
            "<= 1.5x")
    if have(c, "BM_ClosedLoop_CaseII", "BM_ClosedLoop_CaseII_Written/timeseries:1"):
        loop, written = c["BM_ClosedLoop_CaseII"]["s"], c["BM_ClosedLoop_CaseII_Written/timeseries:1"]["s"]
        row("the same run writing its results (time series, summary, whiteboard)",
            "%.0f ms: %s" % (written * 1e3, share("writing", written, loop, "the run")))
    if have(c, "BM_ClosedLoop_CaseII_Written/timeseries:1", "BM_ClosedLoop_CaseII_Written/timeseries:0"):
        written, rest = c["BM_ClosedLoop_CaseII_Written/timeseries:1"]["s"], c["BM_ClosedLoop_CaseII_Written/timeseries:0"]["s"]
        row("... and all but the time series (--no-timeseries)",
            "%.0f ms: %s" % (rest * 1e3, share("the time series", written, rest, "the run")),
            "<= 10 %")
    if have(c, "BM_ClosedLoop_CaseII_Written/timeseries:2", "BM_ClosedLoop_CaseII_Written/timeseries:0"):
        npy, rest = c["BM_ClosedLoop_CaseII_Written/timeseries:2"]["s"], c["BM_ClosedLoop_CaseII_Written/timeseries:0"]["s"]
        row("... with the time series as timeseries.npy (--timeseries-format npy)",
            "%.0f ms: %s" % (npy * 1e3, share("the time series", npy, rest, "the run", 1)),
            "<= 5 %", None if npy < rest else (npy - rest) / npy <= 0.05)
    durations = sorted((k for k in c if k.startswith("BM_ClosedLoop_Duration/")), key=lambda k: int(k.split("/")[1]))
    if durations:
        row("cost per simulated second, runs of " +
            ", ".join("%.1f" % c[d]["simulated_s"] for d in durations) + " s",
            ", ".join("%.1f" % c[d]["ms_per_simulated_s"] for d in durations) + " ms", "flat")
    for size in ("1280/720", "640/480"):
        bare, capture = "BM_BareMujocoFrame/" + size, "BM_OurFrameCapture/" + size
        written, png = "BM_OurFrameWritten/" + size, "BM_PngEncode/" + size
        if have(r, bare, capture, written, png):
            fb = r[bare]["s"]
            row("frame at %s: bare mjr_render + readPixels / ours without PNG / ours with PNG (writer "
                "thread) / PNG alone" % size.replace("/", "x"),
                "%.1f / %.1f / %.1f / %.1f ms (ours %.2fx bare)" % (
                    fb * 1e3, r[capture]["s"] * 1e3, r[written]["frame_ms"], r[png]["s"] * 1e3,
                    r[written]["frame_ms"] * 1e-3 / fb))
    if have(r, "BM_RenderedRun", "BM_BareMujocoFrame/1280/720", "BM_UnrenderedRun"):
        run, frames = r["BM_RenderedRun"]["s"], r["BM_RenderedRun"]["frames"]
        bare = frames * r["BM_BareMujocoFrame/1280/720"]["s"]
        row("a rendered run (case VI, 3 s, %d frames at 1280x720) against the bare render of its frames"
            % frames, "%.1f s vs %.1f s: %.2fx (the run alone: %.2f s)" % (
                run, bare, run / bare, r["BM_UnrenderedRun"]["s"]), "<= 1.3x")
    if have(r, "BM_RenderedRun", "BM_RenderedRunWhole"):
        part, whole = r["BM_RenderedRun"]["s"], r["BM_RenderedRunWhole"]["s"]
        row("the same run, each frame redrawn where it changed / drawn whole (--render-whole)",
            "%.1f s / %.1f s: %.2fx faster" % (part, whole, whole / part))
    if have(b, "BM_BatchSixCasesTenReps/jobs:1/timeseries:1", "BM_BatchSixCasesTenReps/jobs:2/timeseries:1"):
        one, two = b["BM_BatchSixCasesTenReps/jobs:1/timeseries:1"], b["BM_BatchSixCasesTenReps/jobs:2/timeseries:1"]
        row("batch, six cases x ten repetitions: --jobs 1 / --jobs 2",
            "%.1f s / %.1f s: speed-up %.2fx" % (one["s"], two["s"], one["s"] / two["s"]), ">= 1.8x",
            one["s"] / two["s"] >= 1.8)
        row("the same batch, --jobs 2, with its push-free references", "%.1f s" % two["s"], "<= 8 s",
            two["s"] <= 8.0)
    if have(b, "BM_BatchSixCasesTenReps/jobs:2/timeseries:1", "BM_BatchSixCasesTenReps/jobs:2/timeseries:0"):
        two, bare = b["BM_BatchSixCasesTenReps/jobs:2/timeseries:1"]["s"], b["BM_BatchSixCasesTenReps/jobs:2/timeseries:0"]["s"]
        row("the same batch (--jobs 2) with --no-timeseries", "%.1f s: %s" % (bare, share("the 60 time series", two, bare, "the batch")), "<= 10 %")
    if have(b, "BM_BatchSixCasesTenReps/jobs:2/timeseries:2", "BM_BatchSixCasesTenReps/jobs:2/timeseries:0"):
        npy, bare = b["BM_BatchSixCasesTenReps/jobs:2/timeseries:2"]["s"], b["BM_BatchSixCasesTenReps/jobs:2/timeseries:0"]["s"]
        row("the same batch (--jobs 2) with --timeseries-format npy", "%.1f s: %s" % (npy, share("the 60 time series", npy, bare, "the batch")), "<= 8 s", npy <= 8.0)
    if have(b, "BM_OneRunCaseVI", "BM_BatchPeakMemory"):
        single, batch = b["BM_OneRunCaseVI"]["peak_pss_MB"], b["BM_BatchPeakMemory"]["peak_pss_MB"]
        row("peak memory (proportional set size): one run of case VI / a batch with --jobs 2, all "
            "its processes", "%.0f MB / %.0f MB: %.2fx" % (single, batch, batch / single), "<= 100 MB / <= 2x")

    long_path = os.path.join(directory, "long.json")
    if os.path.exists(long_path):
        with open(long_path) as f:
            long = json.load(f)
        def ended(key):
            status = long.get(key + "_status", 0)
            return "" if status == 0 else " **and failed** (exit %d)" % status
        row("tools/paper.sh on a fresh clone, after its build", minutes(long["paper_s"]) + ended("paper"),
            "<= 2 min", long["paper_s"] <= 120 and long.get("paper_status", 0) == 0)
        row(".ci/run on a fresh clone, build included",
            "%s (the compiler cache: %d hits, %d misses)%s" % (
                minutes(long["ci_s"]), long["ci_cache_hits"], long["ci_cache_misses"], ended("ci")),
            "<= 8 min", long["ci_s"] <= 480 and long.get("ci_status", 0) == 0)

    print("\n| what | measured (median) | budget | |\n|---|---|---|---|")
    for what, figure, budget, met in rows:
        print("| %s | %s | %s | %s |" % (what, figure, budget, met))
    if not os.path.exists(long_path):
        print("\n(not timed in this run: tools/paper.sh, budget <= 2 min after the build, and .ci/run, "
              "budget <= 8 min, each on a fresh clone: tools/bench.sh --long)")


def minutes(seconds):
    """'6 min 15 s'"""
    return "%d min %02d s" % divmod(round(seconds), 60)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
