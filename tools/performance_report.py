#!/usr/bin/python3
"""docs/performance.md and its plots, from the benchmarks of one build.

    tools/performance_report.py BUILD_DIR [--out docs] [--skip-study] [--skip-mpi] [--quick]

Runs the Google Benchmark targets of BUILD_DIR/bench (JSON output) — trial_bench (a 30 s trial,
the phase profile, and the tick's cost by number of goals and of obstacles when those families
are built), startup_bench (exec to first tick of the real binary), inference_bench (the bank
step by number of goals), sweep_bench (the thread pool's throughput and efficiency) and
study_bench (the default study) — and times real sweeps of the default scenario with the
`telos` tool on 1 … nproc threads and, when mpirun is there, on 2 and 3 MPI ranks. It writes
OUT/performance.md (tables, the machine, the preset and the load) and the PNG plots beside it
(OUT/performance-*.png, in the style of tools/telos_plot_style.py). A benchmark family that the
build does not have is named in the document as missing, not left out silently.
"""
import argparse
import datetime
import json
import os
import re
import shutil
import subprocess
import sys
import resource
import tempfile
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import telos_plot_style as style  # noqa: E402

SOURCE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEFAULT_SCENARIO = "scenarios/paper/task2-joystick.yaml"
UNIT_S = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}
LOCAL_MPI = ["--allow-run-as-root", "--oversubscribe", "--mca", "btl", "self,vader",
             "--mca", "oob_tcp_if_include", "lo", "--mca", "btl_vader_single_copy_mechanism",
             "none"]


def read(path):
    try:
        with open(path, encoding="utf-8") as f:
            return f.read()
    except OSError:
        return ""


def machine():
    """The machine as the document states it: CPU model, cores, memory, kernel."""
    cpuinfo = read("/proc/cpuinfo")
    model = re.search(r"^model name\s*:\s*(.+)$", cpuinfo, re.M)
    mem = re.search(r"^MemTotal:\s*(\d+) kB", read("/proc/meminfo"), re.M)
    return {
        "cpu": model.group(1).strip() if model else "unknown",
        "nproc": len(os.sched_getaffinity(0)),
        "memory_gib": round(int(mem.group(1)) / 2**20, 1) if mem else None,
        "kernel": os.uname().release,
    }


def load():
    """/proc/loadavg's 1, 5 and 15 minute averages."""
    return read("/proc/loadavg").split()[:3]


def preset(build):
    """The build's preset (its folder's name), build type and flags, from CMakeCache.txt."""
    cache = read(os.path.join(build, "CMakeCache.txt"))
    kind = re.search(r"^CMAKE_BUILD_TYPE:\w+=(.*)$", cache, re.M)
    kind = kind.group(1) if kind else "unknown"
    flags = re.search(rf"^CMAKE_CXX_FLAGS_{kind.upper()}:\w+=(.*)$", cache, re.M)
    return {"name": os.path.basename(os.path.normpath(build)), "type": kind,
            "flags": flags.group(1) if flags else ""}


def run_benchmark(build, target, bench_filter, extra=()):
    """Runs BUILD/bench/TARGET with --benchmark_filter and returns its JSON "benchmarks" list,
    or None when the target is not built (or fails: its error goes to stderr)."""
    exe = os.path.join(build, "bench", target)
    if not os.access(exe, os.X_OK):
        print(f"performance_report: {exe} is not built: its figures are missing",
              file=sys.stderr)
        return None
    with tempfile.NamedTemporaryFile(suffix=".json", delete=False) as out:
        out_path = out.name
    print(f"running {target} --benchmark_filter={bench_filter}", file=sys.stderr)
    cmd = [exe, f"--benchmark_filter={bench_filter}", f"--benchmark_out={out_path}",
           "--benchmark_out_format=json", *extra]
    run = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                         check=False)
    try:
        if run.returncode != 0:
            print(f"performance_report: {target} failed: {run.stderr.strip()}", file=sys.stderr)
            return None
        with open(out_path, encoding="utf-8") as f:
            return [b for b in json.load(f)["benchmarks"] if b.get("run_type") != "aggregate"]
    finally:
        os.remove(out_path)


def seconds(bench, key="real_time"):
    return bench[key] * UNIT_S[bench["time_unit"]]


def by_name(benches, prefix):
    return [b for b in benches or [] if b["name"].startswith(prefix)]


def families(benches, axis):
    """{family: [(n, seconds per iteration)]} of benchmarks named FAMILY/AXIS:N…"""
    out = {}
    for b in benches or []:
        m = re.match(rf"^(\w+)/{axis}:(\d+)", b["name"])
        if m:
            out.setdefault(m.group(1), []).append((int(m.group(2)), b))
    return {k: sorted(v, key=lambda p: p[0]) for k, v in out.items()}


def log_plot(out_dir, stem, series, xlabel, ylabel, title, fmt_args):
    """One log-log figure of {label: [(x, y)]}; returns the file's name."""
    style.configure(plt)
    fig, ax = plt.subplots(figsize=(4.2, 3.0))
    for i, (label, points) in enumerate(sorted(series.items())):
        xs, ys = zip(*points)
        ax.plot(xs, ys, marker="o", color=style.EXTRA_COLORS[i % len(style.EXTRA_COLORS)],
                label=label)
    ax.set_xscale("log", base=2)
    ax.set_yscale("log")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    fig.tight_layout()
    return style.save_figure(plt, fig, out_dir, stem, **fmt_args)


def children_cpu_s():
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def timed_sweep(telos, workdir, trials_per_cell, launcher, threads):
    """(wall s, CPU s) of `telos sweep` of the default scenario (2 cells x TRIALS_PER_CELL) into
    a fresh database. The CPU time is that of every process it started and waited for (the
    ranks under mpirun included)."""
    db = os.path.join(workdir, "perf.db")
    for suffix in ("", "-wal", "-shm"):
        if os.path.exists(db + suffix):
            os.remove(db + suffix)
    cmd = [*launcher, telos, "sweep", os.path.join(SOURCE, DEFAULT_SCENARIO), "--beta", "1,10",
           "--trials", str(trials_per_cell), "--progress", "none", "--db", db]
    if threads:
        cmd += ["--threads", str(threads)]
    cpu = children_cpu_s()
    start = time.monotonic()
    run = subprocess.run(cmd, capture_output=True, text=True, check=False, cwd=workdir)
    elapsed = time.monotonic() - start
    if run.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed: {run.stderr.strip()}")
    return elapsed, children_cpu_s() - cpu


def best_sweep(telos, workdir, trials_per_cell, launcher, threads, runs=2):
    """The fastest (wall) and the least CPU of RUNS runs."""
    times = [timed_sweep(telos, workdir, trials_per_cell, launcher, threads) for _ in range(runs)]
    return min(t[0] for t in times), min(t[1] for t in times)


def sweep_throughput(build, quick, skip_mpi):
    """Real trials per second of the default scenario: (label, workers, start-up s, trials/s,
    ms per trial) per configuration. Each runs N and 2N trials; the difference cancels the
    start-up (loading, planning, mpirun), so trials/s is the marginal rate. On a loaded machine
    the wall figures show the cores the sweep got; the CPU per trial does not depend on the load,
    and W / (CPU per trial) is the rate W idle cores would give (thread pool only)."""
    telos = os.path.join(build, "tools", "telos")
    if not os.access(telos, os.X_OK):
        return [], "the telos tool is not built"
    per_cell = 4 if quick else 25
    configs = [(f"{t} thread{'s' if t > 1 else ''}", "thread pool", t, [], t)
               for t in sorted({1, 2, machine()["nproc"]})]
    mpirun = shutil.which("mpirun")
    note = ""
    has_mpi = os.path.exists(os.path.join(build, "tools", "telos-mpi-sweep"))
    if skip_mpi or not mpirun or not has_mpi:
        note = "MPI ranks not measured: " + ("--skip-mpi" if skip_mpi else
                                             "no mpirun" if not mpirun else
                                             "telos-mpi-sweep is not built")
    else:
        for np_ in (2, 3):
            configs.append((f"mpirun -np {np_}", "MPI ranks", np_ - 1,
                            [mpirun, *LOCAL_MPI, "-np", str(np_)], 1))
    rows = []
    with tempfile.TemporaryDirectory() as workdir:
        for label, kind, workers, launcher, threads in configs:
            print(f"timing sweeps: {label}", file=sys.stderr)
            runs = 1 if quick else 2
            wall1, cpu1 = best_sweep(telos, workdir, per_cell, launcher, threads, runs)
            wall2, cpu2 = best_sweep(telos, workdir, 2 * per_cell, launcher, threads, runs)
            n = 2 * per_cell
            d, c = wall2 - wall1, cpu2 - cpu1
            if launcher:
                # The ranks' CPU time reaches this process only through mpirun's own accounting
                # of its children, which is not reliable: no CPU figures under mpirun.
                c = 0.0
            rows.append({"label": label, "kind": kind, "workers": workers, "trials": (n, 2 * n),
                         # A difference the load swallowed (not positive) gives no figure.
                         "startup_s": wall1 - d if d > 0 else None,
                         "trials_per_s": n / d if d > 0 else None,
                         "cpu_ms_per_trial": 1e3 * c / n if c > 0 else None,
                         "idle_trials_per_s": workers * n / c if c > 0 else None,
                         "cpu_startup_s": cpu1 - c if c > 0 else None})
    return rows, note


def fmt(value, digits=3):
    if value is None:
        return "n/a"
    if abs(value) >= 100:
        return f"{value:,.0f}"
    return f"{value:.{digits}g}"


def tick_section(trial, out_dir, fmt_args):
    lines = ["## The simulation tick", ""]
    whole = by_name(trial, "BM_Trial30s")
    if whole:
        b = whole[0]
        per_trial = seconds(b, "cpu_time")
        lines += [f"A 30 s trial of the default scenario (3,000 ticks, `BM_Trial30s`): "
                  f"**{fmt(per_trial * 1e3)} ms CPU**, i.e. **{fmt(per_trial / 3000 * 1e6)} µs "
                  f"per tick** and a real-time factor of {fmt(30.0 / per_trial)} in process.", ""]
    else:
        lines += ["`BM_Trial30s` is missing from this build.", ""]
    profile = by_name(trial, "BM_PhaseProfile")
    if profile:
        b = profile[0]
        phases = [(k[:-3], v) for k, v in b.items() if k.endswith("_ns") and
                  isinstance(v, (int, float))]
        lines += ["Phase profile (`BM_PhaseProfile`: every update timed, nanoseconds per tick; "
                  "the timers add their own cost, so the sum exceeds the plain tick):", "",
                  "| phase | ns per tick | share |", "|---|---:|---:|"]
        total = sum(v for _, v in phases) or 1.0
        for name, v in sorted(phases, key=lambda p: -p[1]):
            lines.append(f"| {name} | {fmt(v)} | {100 * v / total:.1f} % |")
        lines.append("")
    for axis, xlabel in (("goals", "number of goals"), ("obstacles", "number of obstacles")):
        fams = families(trial, axis)
        if not fams:
            lines += [f"Tick cost against the number of {axis}: no `BM_…/{axis}:N` family in this "
                      f"build's trial_bench, so no plot.", ""]
            continue
        series = {f: [(n, seconds(b, "cpu_time") * 1e6) for n, b in pts]
                  for f, pts in fams.items()}
        name = log_plot(out_dir, f"performance-tick-{axis}", series, xlabel,
                        "CPU per iteration (µs)", f"Tick cost against {xlabel}", fmt_args)
        lines += [f"![tick cost against the number of {axis}]({name})", "",
                  f"| benchmark | {axis} | CPU per iteration (µs) |", "|---|---:|---:|"]
        for f, pts in sorted(fams.items()):
            for n, b in pts:
                lines.append(f"| {f} | {n} | {fmt(seconds(b, 'cpu_time') * 1e6)} |")
        lines.append("")
    return lines


def startup_section(startup, build):
    lines = ["## Start-up: from exec to the first tick", ""]
    telos = os.path.join(build, "tools", "telos")
    ldd = subprocess.run(["ldd", telos], capture_output=True, text=True, check=False)
    libs = [ln.split()[0] for ln in ldd.stdout.splitlines() if ln.strip()]
    paths = [ln.split()[2] for ln in ldd.stdout.splitlines() if "=> /" in ln]
    heavy = [lib for lib in libs
             if re.match(r"lib(ros|log4cxx|mpi|open-|ompl|ode|boost|fcl|yaml|sqlite)", lib)]
    lines += [f"`ldd {os.path.relpath(telos, SOURCE)}` lists **{len(libs)} shared objects** "
              f"(of them: {', '.join(sorted(heavy)) or 'none of ROS, MPI, OMPL, FCL'}).", ""]
    rows = by_name(startup, "BM_StartupToFirstTick")
    if not rows:
        return lines + ["startup_bench is missing from this build.", ""]
    lines += ["`bench/startup_bench` spawns `telos run SCENARIO --timing --quiet` 20 times and "
              "reads the stamps it prints (`--timing`: CLOCK_MONOTONIC and the process's CPU "
              "time at exec, main, scenario loaded, plans ready, first tick, last tick, outputs "
              "written). Rows without a suffix take their reference plans from the on-disk plan "
              "cache (a private one, filled by one untimed run first), as every run after the "
              "first does; `_no_cache` rows plan them afresh (`--no-plan-cache`). Means over "
              "the runs, in ms; *best* is the fastest run:", "",
              "| scenario | exec→first tick (wall) | best | CPU exec→first tick | best CPU | "
              "CPU exec→main | CPU main→loaded | CPU loaded→plans | CPU plans→first tick | "
              "whole process (wall) |", "|---|" + "---:|" * 9]
    for b in rows:
        scenario = b["name"].split("/")[1]
        lines.append(
            f"| {scenario} | {fmt(seconds(b) * 1e3)} | {fmt(b['best_exec_to_first_tick_ms'])} | "
            f"{fmt(b['cpu_exec_to_first_tick_ms'])} | {fmt(b['best_cpu_exec_to_first_tick_ms'])} "
            f"| {fmt(b['cpu_exec_to_main_ms'])} | {fmt(b['cpu_main_to_loaded_ms'])} | "
            f"{fmt(b['cpu_loaded_to_plans_ms'])} | {fmt(b['cpu_plans_to_first_tick_ms'])} | "
            f"{fmt(b['process_wall_ms'])} |")
    lines += ["", "exec→main is the dynamic loader (mapping and relocating every shared object "
              "above) and the static initialisers; loaded→plans is building the collision "
              "geometry and planning the OMPL reference to every goal from the start "
              "configuration, or reading those plans from the cache. On a machine whose cores other processes hold, wall times grow "
              "with the load and the CPU columns are the ones to compare.", ""]
    relocs = sorted(((symbol_relocations(p), os.path.basename(p)) for p in [telos, *paths]),
                    reverse=True)
    lines += ["The loader's work grows with the symbol relocations of every object it maps "
              "(each is a lookup through all loaded objects; `readelf -r`, relative ones not "
              f"counted): {sum(n for n, _ in relocs):,} in all, most in " +
              ", ".join(f"{name} ({n:,})" for n, name in relocs[:6]) + ". "
              "The tool therefore links only what its commands use (`-Wl,--as-needed`) and no "
              "Open MPI at all: MPI sweeps run in `telos-mpi-sweep`, to which `telos sweep` "
              "hands over under mpirun (docs/distributed.md), and the test "
              "`cli.no_mpi_in_main_binary` keeps it so; nor any ROS 1 library (libroscpp, "
              "liblog4cxx through librosconsole): `telos hil` with a ROS robot or input and "
              "`telos import rosbag` run in `telos-ros` (docs/ros.md), which "
              "`cli.no_ros_in_main_binary` keeps so. Nor OMPL (with ODE and Boost): the "
              "OMPL search is the planner module `lib/telos/telos_ompl_planner.so`, opened "
              "with `dlopen` only when a process computes a plan (a plan-cache miss; "
              "docs/robot.md), which `cli.no_ompl_in_main_binary` and `cli.planner_module` "
              "keep so. FCL is needed by every trial (collision checks).", "",
              "What the link options can and cannot change: FCL's relocations are paid by every "
              "process, because Debian 12 ships FCL only as a shared object (libfcl-dev has no "
              "static archive) and every trial checks collisions. `-Wl,-O1` and "
              "`-Wl,-z,pack-relative-relocs` act on relative relocations only (a table entry "
              "each, no lookup), `--hash-style=gnu` is already the toolchain's default, and "
              "`-fvisibility=hidden` does not apply: the project's libraries are static "
              "archives linked into the executable, which exports no symbols. yaml-cpp and "
              "SQLite are linked from their static archives (`TELOS_STATIC_YAML_SQLITE`): two "
              "objects fewer, about a tenth of the loader's instructions under "
              "`valgrind --tool=callgrind` (a count the load of the machine does not move). "
              "The remaining large item is FCL.", ""]
    return lines


def symbol_relocations(path):
    """Relocations of PATH that need a symbol lookup (all but R_X86_64_RELATIVE)."""
    out = subprocess.run(["readelf", "-rW", path], capture_output=True, text=True, check=False)
    return sum(1 for ln in out.stdout.splitlines()
               if " R_X86_64_" in ln and "R_X86_64_RELATIVE" not in ln)


INFERENCE_FAMILIES = {
    "BM_BankStep": "all five estimators",
    "BM_BankStepPaperFour": "the paper's four",
    "BM_StepFeatures": "shared features only",
    "BM_TranscendentalFloor": "libm floor of the four",
}


def inference_section(inference, out_dir, fmt_args):
    lines = ["## Inference: the bank step against the number of goals", ""]
    fams = {k: v for k, v in families(inference, "goals").items() if k in INFERENCE_FAMILIES}
    if "BM_BankStep" not in fams:
        return lines + ["inference_bench is missing from this build.", ""]
    names = [k for k in INFERENCE_FAMILIES if k in fams]
    lines += ["`BM_BankStep/goals:N`: every estimator of the bank (amnesic, memory, RBII-1, "
              "RBII-2, rbii-2-adaptive on 16 β values) steps once with N goals, features "
              "included; `BM_BankStepPaperFour`: the same without rbii-2-adaptive; "
              "`BM_StepFeatures`: the shared features alone (a distance and an action angle "
              "per goal); `BM_TranscendentalFloor`: only the N acos, 2N log and 3N exp that "
              "the paper's four estimators evaluate per step, the floor below which they "
              "cannot go without changing their results in the last bit.", "",
              "| goals | " + " | ".join(f"{INFERENCE_FAMILIES[k]} (µs)" for k in names) + " |",
              "|---:|" + "---:|" * len(names)]
    by_n = {}
    for k in names:
        for n, b in fams[k]:
            by_n.setdefault(n, {})[k] = seconds(b, "cpu_time") * 1e6
    for n in sorted(by_n):
        cells = [fmt(by_n[n][k]) if k in by_n[n] else "n/a" for k in names]
        lines.append(f"| {n} | " + " | ".join(cells) + " |")
    name = log_plot(out_dir, "performance-bank-goals",
                    {INFERENCE_FAMILIES[k]: [(n, seconds(b, "cpu_time") * 1e6)
                                             for n, b in fams[k]] for k in names},
                    "number of goals", "CPU per step (µs)", "Bank step against goals", fmt_args)
    lines += ["", f"![bank step against the number of goals]({name})", ""]
    rbii2 = {int(b["name"].split("/")[1]): b for b in by_name(inference, "BM_Rbii2Step/")}
    hand = {int(b["name"].split("/")[1]): b for b in by_name(inference, "BM_Rbii2HandLoop/")}
    common = sorted(set(rbii2) & set(hand))
    if common:
        lines += ["RBII-2 against a minimal hand-written loop of the same arithmetic:", "",
                  "| goals | RBII-2 (µs) | hand loop (µs) | ratio |", "|---:|---:|---:|---:|"]
        for n in common:
            a, h = seconds(rbii2[n], "cpu_time"), seconds(hand[n], "cpu_time")
            lines.append(f"| {n} | {fmt(a * 1e6)} | {fmt(h * 1e6)} | {a / h:.2f} |")
        lines.append("")
    return lines


def throughput_section(sweep, rows, note, out_dir, fmt_args):
    lines = ["## Trial throughput: threads and MPI ranks", ""]
    if rows:
        lines += [f"Real trials of the default scenario (`telos sweep {DEFAULT_SCENARIO} --beta "
                  f"1,10 --trials K`), each configuration at two sizes so that the start-up "
                  f"cancels: trials/s is the marginal rate, start-up what is left at zero "
                  f"trials.", "",
                  "| configuration | workers | trials | start-up (wall s) | trials/s (wall) | "
                  "CPU per trial (ms) | CPU start-up (s) | trials/s on W idle cores |",
                  "|---|---:|---|---:|---:|---:|---:|---:|"]
        for r in rows:
            lines.append(f"| {r['label']} | {r['workers']} | {r['trials'][0]} and "
                         f"{r['trials'][1]} | {fmt(r['startup_s'])} | {fmt(r['trials_per_s'])} "
                         f"| {fmt(r['cpu_ms_per_trial'])} | {fmt(r['cpu_startup_s'])} | "
                         f"{fmt(r['idle_trials_per_s'])} |")
        lines += ["", "Workers: threads of the pool, or MPI ranks besides rank 0 (which hands "
                  "out trials and writes). The CPU columns are the sweep process's own CPU time "
                  "(thread pool only: under mpirun the ranks' CPU time is not reported reliably "
                  "through mpirun); *trials/s on W idle cores* is W / (CPU per trial), the rate "
                  "the same work gives when each worker has a core of its own. Elsewhere n/a: "
                  "the difference between the two sizes was lost in the noise of the load.",
                  ""]
        style.configure(plt)
        fig, ax = plt.subplots(figsize=(4.2, 3.0))
        kinds = sorted({r["kind"] for r in rows})
        for i, kind in enumerate(kinds):
            for key, line, what in (("trials_per_s", "-", "measured"),
                                    ("idle_trials_per_s", "--", "on idle cores (CPU)")):
                pts = sorted((r["workers"], r[key]) for r in rows
                             if r["kind"] == kind and r[key] is not None)
                if pts:
                    ax.plot(*zip(*pts), marker="o", linestyle=line, label=f"{kind}, {what}",
                            color=style.EXTRA_COLORS[i])
        ax.set_xticks(sorted({r["workers"] for r in rows}))
        ax.set_xlabel("workers (threads, or MPI ranks besides rank 0)")
        ax.set_ylabel("trials per second")
        ax.set_title("Sweep throughput, default scenario")
        ax.set_ylim(bottom=0)
        ax.grid(True, alpha=0.3)
        ax.legend()
        fig.tight_layout()
        name = style.save_figure(plt, fig, out_dir, "performance-throughput", **fmt_args)
        lines += [f"![trial throughput against threads and MPI ranks]({name})", ""]
    if note:
        lines += [note + ".", ""]
    eff = by_name(sweep, "BM_ParallelEfficiency")
    if eff:
        b = eff[0]
        lines += ["The thread pool with a CPU-bound toy trial of about 1 ms (`sweep_bench "
                  "BM_ParallelEfficiency`, 1 and 2 threads back to back): speed-up "
                  f"{fmt(b['speedup'])}, wall-clock efficiency {fmt(b['efficiency_pct'])} %, "
                  f"CPU-time efficiency {fmt(b['cpu_efficiency_pct'])} % (CPU per trial on one "
                  "thread over CPU per trial on two: what running in parallel itself costs, "
                  "whatever the load).", ""]
    for b in by_name(sweep, "BM_SweepThroughput/"):
        lines.append(f"* `{b['name'].split('/manual')[0]}`: {fmt(b['trials_per_s'])} toy "
                     "trials/s")
    over = by_name(sweep, "BM_SweepOverheadPerTrial")
    if over:
        lines.append(f"* `BM_SweepOverheadPerTrial` (dispatch and storing ~90 metrics, no work): "
                     f"{fmt(over[0]['trials_per_s'])} trials/s")
    lines.append("")
    return lines


def study_section(study, skipped):
    lines = ["## The default study", ""]
    if skipped:
        return lines + ["Not measured (`--skip-study`).", ""]
    full = by_name(study, "BM_StudyFull")
    if not full:
        return lines + ["study_bench is missing from this build.", ""]
    for b in full:
        threads = int(b["name"].split("/")[1])
        lines.append(f"* `{b['name'].split('/iterations')[0]}` (threads, subjects per cell; 0: "
                     f"the file's): {fmt(b['trials'])} trials in {fmt(seconds(b))} s, "
                     f"**{fmt(b['trials_per_s'])} trials/s** (wall)" +
                     (f"; {fmt(b['cpu_s'])} s CPU, {fmt(b['trials_per_cpu_s'])} trials per CPU "
                      f"second, so **{fmt(threads * b['trials_per_cpu_s'])} trials/s** on "
                      f"{threads} idle cores" if b.get("trials_per_cpu_s") else ""))
    for prefix, what in (("BM_TrialBuild/", "building a study trial's simulation (references "
                          "planned)"), ("BM_TrialRun/", "running it")):
        for b in by_name(study, prefix):
            arg = "joystick" if b["name"].split("/")[1] == "0" else "Sip-N-Puff"
            lines.append(f"* {what}, task 3 {arg}: {fmt(seconds(b, 'cpu_time') * 1e3)} ms CPU")
    lines.append("")
    return lines


def prediction_section(rows, study):
    lines = ["## Predicting what a sweep costs", "",
             "A sweep of C cells × K trials on W workers (threads, or MPI ranks besides rank 0) "
             "takes about", "",
             "    T ≈ T_start + C · K · t_trial / (W · e)", "",
             "where t_trial is one trial's cost on one worker (it grows with the trial's "
             "simulated length: a trial ends when the task completes or at "
             "`trial.time_limit_s`), e the parallel efficiency (the CPU-time efficiency above; "
             "wall-clock efficiency also needs W idle cores), and T_start the start-up "
             "(loading the scenario and planning its references once per sweep; mpirun and "
             "MPI_Init under MPI). A resumed sweep counts only the trials not yet stored. The "
             "database adds well under a millisecond per trial (`BM_DatabaseWrite`).", ""]
    pool = {r["workers"]: r for r in rows if r["kind"] == "thread pool" and
            r["cpu_ms_per_trial"] is not None}
    if 1 in pool:
        t = pool[1]["cpu_ms_per_trial"] / 1e3
        start = max(pool[1]["cpu_startup_s"] or 0.0, 0.0)
        e = min(t * 1e3 / pool[2]["cpu_ms_per_trial"], 1.0) if 2 in pool else 0.9
        lines += [f"Measured here for the default scenario (CPU, one thread): t_trial ≈ "
                  f"{fmt(t * 1e3)} ms, T_start ≈ {fmt(start)} s. So, for example, its 11 × 11 grid of Δ × β "
                  f"with 100 trials per cell (12,100 trials) takes about "
                  f"{fmt(start + 12100 * t)} s on one thread and "
                  f"{fmt(start + 12100 * t / (2 * e))} s on two idle cores (e = {e:.2f}, the "
                  f"CPU per trial on one thread over that on two).", ""]
    return lines


# Sections measured once by hand (a comparison with an older commit, which this script cannot
# build): carried over verbatim from the performance.md being replaced, at the end.
KEPT_SECTIONS = ("## The trial loop redesign",)


def kept_sections(path):
    """The KEPT_SECTIONS of the file at `path` (each up to the next `## ` heading), as lines."""
    if not os.path.exists(path):
        return []
    with open(path, encoding="utf-8") as f:
        lines = f.read().splitlines()
    kept, keeping = [], False
    for line in lines:
        if line.startswith("## "):
            keeping = line.strip() in KEPT_SECTIONS
        if keeping:
            kept.append(line)
    return kept + [""] if kept else []


def document(build, info, meta, sections, command):
    head = [
        "# Performance: what a tick, a trial, a sweep and a study cost", "",
        "Every figure below comes from one run of `tools/performance_report.py`, which runs the "
        "benchmarks of one build and writes this file and its plots; regenerate it after a "
        "change that may move them:", "", "```sh", command, "```", "",
        "Speed is measured by these benchmarks, never asserted in tests. Measured on "
        f"{meta['date']}:", "",
        f"* machine: {info['cpu']}, {info['nproc']} cores (`nproc`), "
        f"{info['memory_gib']} GiB, Linux {info['kernel']}",
        f"* build: preset `{meta['preset']['name']}` ({meta['preset']['type']}, "
        f"`{meta['preset']['flags']}`)",
        f"* load (`/proc/loadavg`, 1/5/15 min): {' '.join(meta['load_before'])} before, "
        f"{' '.join(meta['load_after'])} after. A load above the number of cores means other "
        "processes held them: wall times are then longer than on an idle machine, CPU times "
        "much less so.", ""]
    return "\n".join(head + [ln for s in sections for ln in s]).rstrip() + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("build", help="build folder (e.g. build/release or build/default)")
    parser.add_argument("--out", default=os.path.join(SOURCE, "docs"),
                        help="folder for performance.md and its plots (default: docs/)")
    parser.add_argument("--skip-study", action="store_true", help="leave out the default study")
    parser.add_argument("--skip-mpi", action="store_true", help="leave out the mpirun sweeps")
    parser.add_argument("--quick", action="store_true",
                        help="fewer trials and iterations (to try the script, not to publish)")
    args = parser.parse_args()
    args.build = os.path.abspath(args.build)
    os.makedirs(args.out, exist_ok=True)
    fmt_args = {"fmt": "png", "dpi": 150}
    info = machine()
    meta = {"date": datetime.date.today().isoformat(), "preset": preset(args.build),
            "load_before": load()}
    short = ["--benchmark_min_time=0.05"] if args.quick else []
    trial = run_benchmark(args.build, "trial_bench", ".", short)
    startup = run_benchmark(args.build, "startup_bench", ".")
    inference = run_benchmark(args.build, "inference_bench",
                              "BM_BankStep|BM_StepFeatures|BM_TranscendentalFloor|BM_Rbii2Step|"
                              "BM_Rbii2HandLoop", short)
    sweep = run_benchmark(args.build, "sweep_bench",
                          "BM_SweepThroughput|BM_ParallelEfficiency|BM_SweepOverheadPerTrial")
    study = None if args.skip_study else run_benchmark(
        args.build, "study_bench", "BM_StudyFull/2/0|BM_TrialBuild|BM_TrialRun")
    rows, note = sweep_throughput(args.build, args.quick, args.skip_mpi)
    meta["load_after"] = load()
    sections = [tick_section(trial, args.out, fmt_args), startup_section(startup, args.build),
                inference_section(inference, args.out, fmt_args),
                throughput_section(sweep, rows, note, args.out, fmt_args),
                study_section(study, args.skip_study), prediction_section(rows, study)]
    command = "tools/performance_report.py " + os.path.relpath(args.build, SOURCE) + \
        " --out docs" + (" --skip-study" if args.skip_study else "") + \
        (" --skip-mpi" if args.skip_mpi else "")
    sections.append(kept_sections(os.path.join(args.out, "performance.md")))
    text = document(args.build, info, meta, sections, command)
    with open(os.path.join(args.out, "performance.md"), "w", encoding="utf-8") as f:
        f.write(text)
    print(f"wrote {os.path.join(args.out, 'performance.md')}", file=sys.stderr)


if __name__ == "__main__":
    main()
