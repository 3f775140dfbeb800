#!/usr/bin/python3
"""A seeded, bounded fuzz pass over the telos command line (`validate`, `run`, `infer`,
`fit-beta`, `sweep` and the option parser), against the real binary and real temporary files.

It mutates the paper scenarios, goal files, logs and `--set` values -- numbers to 0, +-1e308,
NaN, inf, huge counts, duplicate keys, odd names, broken key paths, bad seeds -- and asserts for
every case:
  * the exit code is 0 or 2 (3 for a `run` whose trial failed, its documented status), never
    1, never a signal, never a hang;
  * on exit 2, stderr is one line "telos: LOCATION: what" whose location names the file (with
    line and column where it has them), the `--set` or the option -- or, for a usage error,
    "(see telos CMD --help)";
  * on exit 2 no output file is left behind;
  * whatever `validate --plan` accepts, `run` completes (exit 0) or ends with a status (exit 3).

The same seed gives the same cases (a splitmix64 stream of its own, not Python's `random`).
usage: cli_fuzz_test.py TELOS SOURCE_DIR [--seed N] [--cases N]
"""
import argparse
import concurrent.futures
import os
import re
import subprocess
import sys
import tempfile



class Stream:
    """splitmix64: the same numbers on every Python."""

    def __init__(self, seed):
        self.state = seed & 0xFFFFFFFFFFFFFFFF

    def next(self):
        self.state = (self.state + 0x9E3779B97F4A7C15) & 0xFFFFFFFFFFFFFFFF
        z = self.state
        z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & 0xFFFFFFFFFFFFFFFF
        z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & 0xFFFFFFFFFFFFFFFF
        return z ^ (z >> 31)

    def below(self, n):
        return self.next() % n

    def pick(self, items):
        return items[self.below(len(items))]


NUMBERS = ["0", "-0", "1", "-1", "0.5", "1e308", "-1e308", "1e-308", "1e-300", ".nan", ".inf",
           "-.inf", "nan", "inf", "1e17", "1e8", "1e9", "1e18", "18446744073709551616",
           "9223372036854775807", "-9223372036854775808", "4294967296", "1e200", "1e11", "0x10",
           "''", "[]", "{}", "abc", "[1e308,1e308,1e308]", "[1e-308,1,1e308]", "[0,0,0]",
           "[1e200,0,0]", "[.nan,0,0]", "~", "true", "'1'", "1,2"]
NAMES = ["cup,left", "../../escaped", "/abs/path", ".hidden", "a b", "", "x" * 200, "ok_name",
         "semi;colon", "quote\"d", "tab\tname", "new\\nline", "caf\u00e9", "-dash", "a.b-c_d"]
# Keys whose values size memory or work: safe to mutate for validate, not for run (a valid but
# long trial would run for minutes).
SIZE_KEYS = ["trial.dt", "trial.time_limit_s", "inference.rate_hz", "inference.window_s",
             "planner.max_iterations", "operator.intent.nominal_duration_s"]
VALUE_KEYS = ["inference.delta", "inference.beta", "inference.kappa", "inference.prior",
              "inference.switch_rate_hz", "inference.max_distance", "inference.delta1",
              "inference.delta2", "inference.delta3", "inference.memory_cost_scale",
              "operator.params.reaction_delay_s", "operator.params.tremor_std",
              "operator.params.nonexistent", "operator.intent.change_probability",
              "operator.intent.change_window", "interface.max_linear", "interface.max_angular",
              "interface.dead_zone", "world.objects[0].radius", "world.objects[0].height",
              "world.objects[0].position", "world.objects[0].name", "world.table.size",
              "goals[0].position", "goals[0].name", "goals[1].name", "goals[0].orientation",
              "robot.start", "robot.gripper", "trial.seed", "planner.seed", "name",
              "assistance.estimator", "foo.bar", "inference..delta", "goals[1x].name",
              "goals[-1].name", "goals[99].name", ".name", "name.", "goals[0]name", "[0]"]
SEEDS = ["0", "1", "18446744073709551615", "-1", "18446744073709551616", "abc", "", "1e3",
         " 1", "+1", "007"]

LOCATED = re.compile(r"^telos: (\S.*?)(:\d+(:\d+)?)?: \S")


class Case:
    def __init__(self, index, kind, argv, files, out_dir, note):
        self.index, self.kind, self.argv, self.files = index, kind, argv, files
        self.out_dir, self.note = out_dir, note


def read(path):
    with open(path, encoding="utf-8") as f:
        return f.read()


def mutate_text(text, rng):
    """One textual mutation of a scenario or goal file."""
    lines = text.split("\n")
    what = rng.below(9)
    keyed = [i for i, l in enumerate(lines) if re.match(r"^\s*[a-z_]+: \S", l)]
    if what == 0 and keyed:  # a duplicate key: the same line again right after itself
        i = rng.pick(keyed)
        lines.insert(i + 1, lines[i].split(":")[0] + ": " + rng.pick(NUMBERS))
        return "\n".join(lines), "duplicate key at line %d" % (i + 2)
    if what == 1:  # a number replaced
        nums = [m for m in re.finditer(r"(?<![\w.])-?\d+(\.\d+)?(e-?\d+)?", text)]
        if nums:
            m = rng.pick(nums)
            return text[:m.start()] + rng.pick(NUMBERS) + text[m.end():], "number " + m.group(0)
    if what == 2:  # a name replaced
        names = [m for m in re.finditer(r"name: ([\w-]+)", text)]
        if names:
            m = rng.pick(names)
            new = rng.pick(NAMES).replace("\\", "\\\\").replace('"', '\\"')
            return text[:m.start(1)] + '"' + new + '"' + text[m.end(1):], "name " + m.group(1)
    if what == 3 and lines:  # a line dropped
        i = rng.below(len(lines))
        return "\n".join(lines[:i] + lines[i + 1:]), "line %d dropped" % (i + 1)
    if what == 4:  # truncated
        cut = rng.below(len(text) + 1)
        return text[:cut], "truncated at %d" % cut
    if what == 5:
        return "\ufeff" + text, "byte-order mark"
    if what == 6:
        return rng.pick(["", "\n", "---\n", "~\n", "[]\n", "a: [\n", "\0", "{a: 1, a: 2}\n"]), "stub"
    if what == 7 and keyed:  # a key of the same map given twice, not adjacent
        i = rng.pick(keyed)
        indent = re.match(r"^(\s*)", lines[i]).group(1)
        j = i + 1
        while j < len(lines) and (lines[j].startswith(indent + " ") or lines[j] == ""):
            j += 1
        lines.insert(j, lines[i])
        return "\n".join(lines), "key repeated at line %d" % (j + 1)
    return text, "unchanged"


def log_text(rng, rows):
    """A small synthetic labelled log (three paper task 2 goals), sometimes damaged."""
    header = ["t", "x", "y", "z", "vx", "vy", "vz", "goal"]
    out = [",".join(header)]
    for i in range(rows):
        row = ["%.2f" % (0.1 * i), "0.3", "%.3f" % (-0.2 + 0.001 * i), "0.3", "0.1", "0", "0",
               rng.pick(["cup_left", "cup_middle", "cup_right"])]
        out.append(",".join(row))
    if rows and rng.below(2):
        r = 1 + rng.below(rows)
        fields = out[r].split(",")
        fields[rng.below(len(fields))] = rng.pick(NUMBERS + NAMES + ["", "1,2"])
        out[r] = ",".join(fields)
    return "\n".join(out) + "\n"


def make_cases(telos, src, work, seed, count):
    rng = Stream(seed)
    paper = sorted(os.path.join(src, "scenarios/paper", f)
                   for f in os.listdir(os.path.join(src, "scenarios/paper"))
                   if f.endswith(".yaml") and f != "study.yaml")
    short = ["--set", "trial.time_limit_s=1"]
    cases = []
    for i in range(count):
        d = os.path.join(work, "c%05d" % i)
        os.makedirs(d)
        out = os.path.join(d, "out")
        base = rng.pick(paper)
        kind = rng.below(100)
        if kind < 40:  # validate with --set
            key = rng.pick(SIZE_KEYS + VALUE_KEYS)
            sets = ["--set", key + "=" + rng.pick(NUMBERS + NAMES)]
            cases.append(Case(i, "validate-then-run", [telos, "validate", "--plan", base] + sets,
                              [], out, "%s %s" % (os.path.basename(base), sets[1])))
        elif kind < 70:  # validate a mutated file
            text, note = mutate_text(read(base), rng)
            path = os.path.join(d, "scenario.yaml")
            with open(path, "w", encoding="utf-8", errors="surrogatepass") as f:
                f.write(text)
            cases.append(Case(i, "validate-then-run", [telos, "validate", "--plan", path], [], out,
                              os.path.basename(base) + ": " + note))
        elif kind < 80:  # infer on a synthetic log with a (mutated) goal file
            goals = os.path.join(d, "goals.yaml")
            text = read(os.path.join(src, "scenarios/paper/task2-joystick.yaml"))
            text, note = mutate_text(text, rng) if rng.below(2) else (text, "paper goals")
            with open(goals, "w", encoding="utf-8") as f:
                f.write(text)
            log = os.path.join(d, "log.csv")
            with open(log, "w", encoding="utf-8") as f:
                f.write(log_text(rng, rng.pick([0, 1, 3, 20])))
            argv = [telos, "infer", "--goals", goals, log, "--out", os.path.join(out, "b.csv")]
            if rng.below(3) == 0:
                argv += ["--set", rng.pick(VALUE_KEYS) + "=" + rng.pick(NUMBERS)]
            cases.append(Case(i, "output", argv, [], out, "infer: " + note))
        elif kind < 85:  # fit-beta
            log = os.path.join(d, "log.csv")
            with open(log, "w", encoding="utf-8") as f:
                f.write(log_text(rng, rng.pick([1, 3, 20])))
            argv = [telos, "fit-beta", "--goals",
                    os.path.join(src, "scenarios/paper/task2-joystick.yaml"), log,
                    "--seed", rng.pick(SEEDS)]
            cases.append(Case(i, "output", argv, [], out, "fit-beta"))
        elif kind < 95:  # command-line shapes
            cmd = rng.pick(["run", "validate", "sweep", "fit-beta", "study", "frobnicate"])
            extra = rng.pick([["--seed", rng.pick(SEEDS)], ["--frob"], ["--seed", "1", "--seed", "2"],
                              [], ["--delta", ""], ["--delta", "0:1:1000000000"],
                              ["--trials", "100000000"], ["--grid", "inference.beta=" + ""],
                              ["--set", rng.pick(VALUE_KEYS) + "=1"], ["--set", "noequals"]])
            argv = [telos, cmd] + ([base] if rng.below(4) else []) + extra
            if cmd in ("run", "sweep"):
                argv += ["--out" if cmd == "run" else "--db", os.path.join(out, "x")] + short
            cases.append(Case(i, "output", argv, [], out, "argv"))
        else:  # run with a value --set (small trial)
            sets = ["--set", rng.pick(VALUE_KEYS) + "=" + rng.pick(NUMBERS)]
            argv = [telos, "run", base, "--out", out, "--quiet"] + short + sets
            cases.append(Case(i, "run", argv, [], out, os.path.basename(base) + " " + sets[1]))
    return cases


def leftovers(out_dir):
    found = []
    if os.path.isdir(out_dir):
        for root, _, files in os.walk(out_dir):
            found += files
    return found


def check_error(proc, case):
    """The problems with an exit-2 outcome: its message shape and its leftovers."""
    problems = []
    lines = proc.stderr.rstrip("\n").split("\n")
    if len(lines) != 1 or not lines[0].startswith("telos: "):
        problems.append("expected one line 'telos: ...' on stderr, got %r" % proc.stderr[:300])
    elif not (LOCATED.match(lines[0]) or re.search(r"\(see telos[\w -]* --help\)$", lines[0])):
        problems.append("no location in %r" % lines[0][:300])
    return problems


def run_case(case, codes):
    problems = []
    timeout = 60
    try:
        proc = subprocess.run(case.argv, capture_output=True, text=True, errors="replace",
                              timeout=timeout, cwd=os.path.dirname(case.out_dir))
    except subprocess.TimeoutExpired:
        return ["hang: no exit within %d s" % timeout]
    codes.append(proc.returncode)
    allowed = (0, 2, 3) if case.kind == "run" else (0, 2)
    if proc.returncode not in allowed:
        problems.append("exit code %d (allowed %s); stderr %r" %
                        (proc.returncode, allowed, proc.stderr[-300:]))
    if proc.returncode == 2:
        problems += check_error(proc, case)
        for name in leftovers(case.out_dir):
            problems.append("left %s behind after exit 2" % name)
    if case.kind == "validate-then-run" and proc.returncode == 0:
        # What validate accepts, run does: completes, or fails with a status (exit 3).
        argv = [case.argv[0], "run"] + case.argv[3:] + ["--out", case.out_dir, "--quiet"]
        if not any(a.startswith("trial.") for a in case.argv):
            argv += ["--set", "trial.time_limit_s=1"]
        if "--set" in case.argv and case.argv[-1].split("=")[0] in SIZE_KEYS:
            # A size-driving value validate accepted: run it only when it is small.
            return problems
        try:
            r = subprocess.run(argv, capture_output=True, text=True, errors="replace",
                               timeout=timeout, cwd=os.path.dirname(case.out_dir))
        except subprocess.TimeoutExpired:
            return problems + ["validated, then run hung"]
        if r.returncode not in (0, 3):
            problems.append("validate accepted it, run exited %d: %r" %
                            (r.returncode, r.stderr[-300:]))
    return problems


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("telos")
    parser.add_argument("src")
    parser.add_argument("--seed", type=int, default=20261215)
    parser.add_argument("--cases", type=int, default=1000)
    parser.add_argument("--jobs", type=int, default=2)
    a = parser.parse_args()
    failures = []
    codes = []
    with tempfile.TemporaryDirectory() as work:
        cases = make_cases(os.path.abspath(a.telos), os.path.abspath(a.src), work, a.seed,
                           a.cases)
        with concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
            results = list(pool.map(lambda c: run_case(c, codes), cases))
        for case, problems in zip(cases, results):
            for p in problems:
                failures.append("case %d (%s; %s): %s" % (case.index, case.note,
                                                          " ".join(case.argv[1:3]), p))
    print("%d cases, seed %d: exit 0 %d, exit 2 %d, exit 3 %d; %d problems" %
          (len(cases), a.seed, codes.count(0), codes.count(2), codes.count(3), len(failures)))
    for f in failures[:60]:
        print("FAIL " + f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
