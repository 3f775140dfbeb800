"""The report's text (report.md): subjects, claims per cell with the pooled figure, the
explanations of the rows that do not hold (computed from this database), the robustness table,
the scope, the figures and the trial outcomes."""
import math
import os

from . import claims as cl
from .claims import Outcome, Verdict, panels


def fmt(v, digits=3):
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "–"
    if v != 0 and abs(v) < 1e-3:
        return f"{v:.{digits}g}"
    if abs(v) >= 1000:
        return f"{v:.0f}"
    return f"{v:.{digits}f}".rstrip("0").rstrip(".")


def fmt_p(p, no_variance=False):
    if p is None or math.isnan(p):
        return "no variance" if no_variance else "–"
    if p < 0.001:
        return "< 0.001"
    return f"{p:.3f}"


def result_text(r):
    """"effect [lo, hi], p" of one result."""
    text = f"{fmt(r['effect'])} [{fmt(r['lo'])}, {fmt(r['hi'])}], p {fmt_p(r['p'], r['no_variance'])}"
    return text


MARKS = {Outcome.HOLDS: "", Outcome.DIRECTION: " ✗", Outcome.AGAINST: " ✗✗",
         Outcome.NO_VARIANCE: " ✗", Outcome.NO_DATA: ""}


def censored_text(r):
    counts = {k: v for k, v in r["censored"].items() if v}
    if not r["censored"]:
        return ""
    if not counts:
        return "0"
    return ", ".join(f"{v} {k}" for k, v in counts.items())


def explain(row):
    """Why a row does not hold, from the data: the cells that fail and what decides them."""
    claim = row["claim"]
    parts = []
    failing = [c for c in row["cells"] if c["outcome"] not in (Outcome.HOLDS, Outcome.NO_DATA)]
    by_kind = {}
    for c in failing:
        by_kind.setdefault(c["outcome"], []).append(c)
    for outcome, cells in by_kind.items():
        names = "; ".join(f"{c['name']} ({result_text(c['result'])}, n {c['result']['n']})"
                          for c in cells)
        if outcome == Outcome.AGAINST:
            parts.append(f"the effect is against the paper in {names}")
        elif outcome == Outcome.NO_VARIANCE:
            parts.append(f"every paired difference is the same number in {names}: no variance, "
                         "no test")
        elif claim.tested:
            parts.append(f"the paper's direction but not significant (p ≥ 0.05) in {names}")
        else:
            parts.append(f"the paper's direction but the 95 % interval spans 0 in {names}")
    for c in failing:
        r = c["result"]
        excluded = sum(r["censored"].values()) if r["censored"] else 0
        if excluded:
            names = r.get("censored_trials", [])
            shown = ", ".join(names[:4]) + (f" and {len(names) - 4} more" if len(names) > 4 else "")
            with_them = fmt(r["effect_uncensored"])
            parts.append(f"in {c['name']} {excluded} time-limit trial(s) ({censored_text(r)}: "
                         f"{shown}) are left out with their pairs"
                         + (f"; with them the effect would be {with_them} {claim.unit}"
                            if with_them != "–" else ""))
    holding = [c["name"] for c in row["cells"] if c["outcome"] == Outcome.HOLDS]
    if holding:
        parts.append("it holds in " + "; ".join(holding))
    p = row["pooled"]
    parts.append(f"pooled over the cells: {result_text(p)} {claim.unit} ({p['n']} subjects, "
                 f"{cl.Outcome(row['pooled_outcome']).value})")
    return "; ".join(parts) + "."


def subjects_table(data):
    subjects, trials, params = data["subjects"], data["trials"], data["params"]
    groups, interfaces = panels(subjects)
    md = ["| group | interface | n | beta_true (median) | beta* mean ± s.d. | beta* median | "
          "beta* range | stage-one task time (s) | completed | time-limit trials (stage one / "
          "two) |", "|---|---|---|---|---|---|---|---|---|---|"]
    for g in groups:
        for i in interfaces:
            s = subjects[(subjects.grp == g) & (subjects.interface == i)]
            if s.empty:
                continue
            bt = params[(params.key == "beta_true") & params.subject.isin(s.subject)].value
            mine = trials[trials.subject.isin(s.subject)]
            t = mine[mine.stage == "teleop"]
            two = mine[mine.stage.isin(["rbii-1", "rbii-2"])]
            sd = s.beta_star.std(ddof=1) if len(s) > 1 else math.nan
            md.append(f"| {g} | {i} | {len(s)} | {fmt(bt.median() if len(bt) else math.nan)} | "
                      f"{fmt(s.beta_star.mean())} ± {fmt(sd)} | {fmt(s.beta_star.median())} | "
                      f"{fmt(s.beta_star.min())}–{fmt(s.beta_star.max())} | "
                      f"{fmt(t['task.time_s'].mean())} | "
                      f"{fmt(100 * t['task.completed'].mean())} % | "
                      f"{(t.status == 'time-limit').sum()} / {(two.status == 'time-limit').sum()} |")
    return md


CLAIMS_INTRO = (
    "Each claim is judged in every cell where the paper makes it: (group, interface), and for "
    "the task measures also with and without change of intent. Effect: the simulated "
    "difference in the paper's direction (positive = as the paper says), the smallest over the "
    "comparisons the claim makes (*vs*), with its 95 % interval over subjects (subject means); "
    "for beta* between interfaces (C9) the Hodges-Lehmann shift, the median of every joystick "
    "minus Sip-N-Puff difference, with its distribution-free interval. "
    "p: the largest Bonferroni-adjusted pairwise p (paired t-test; Welch's t-test or "
    "Mann-Whitney U between interfaces), \"no variance\" when every paired difference is the same "
    "number. A claim the paper tests holds in a cell when the effect is positive with p < 0.05 "
    "(and the repeated-measures ANOVA over its levels p < 0.05); a claim the paper makes from a "
    "figure only holds in a cell when its interval lies above 0, and is **direction only** when "
    "every cell's estimate has the paper's sign but some interval spans 0. A claim holds when it "
    "holds in every cell; the pooled column (all the claim's subjects together) is secondary. "
    "Task time and mode switches leave out each trial pair in which a trial hit the time limit "
    "(censored); *censored* counts those trials per stage. ✗: the cell does not hold; ✗✗: the "
    "estimate is against the paper.")

SCOPE = [
    "* **Fig. 5 (the human-inference study)**: people watching recorded motions and guessing the "
    "goal. The simulation has no human observers.",
    "* **Fig. 11 and Table 1 (subjective ratings)**: questionnaires of the subjects about the "
    "assistance. Simulated subjects have no opinions.",
    "* Differences between the paper's real subjects and the simulated operators (how they "
    "command, react, tremble and switch modes) are a modelling choice; the robustness table "
    "shows which verdicts change with the operator models the study file lists.",
]


def claims_section(rows):
    md = ["## Claims", "", CLAIMS_INTRO, "",
          "| # | the paper says | data | tested | verdict | cells (effect [95 % CI], p, n) | "
          "pooled | censored |", "|---|---|---|---|---|---|---|---|"]
    for row in rows:
        c = row["claim"]
        cells = "<br>".join(f"{x['name']}: {result_text(x['result'])}, n {x['result']['n']}"
                            f"{MARKS[x['outcome']]}" for x in row["cells"]) or "–"
        vs = f" vs {row['pooled']['vs']}" if row["pooled"]["vs"] else ""
        censored = "<br>".join(f"{x['name']}: {censored_text(x['result'])}" for x in row["cells"]
                               if x["result"]["censored"]) or "–"
        verdict = cl.verdict_text(row)
        if row["verdict"] != Verdict.HOLDS:
            verdict = f"**{verdict}**"
        md.append(f"| {c.id} | {c.paper} | {c.where} | {'test' if c.tested else 'figure'} | "
                  f"{verdict} | {cells} | {result_text(row['pooled'])} {c.unit}{vs} | "
                  f"{censored} |")
    md.append("")
    failing = [r for r in rows if r["verdict"] != Verdict.HOLDS]
    if failing:
        md += ["### Where the simulation disagrees, from this run's data", ""]
        for r in failing:
            md.append(f"* **{r['claim'].id}** ({cl.verdict_text(r)}) — {explain(r)}")
        md.append("")
    return md


def robustness_section(labels, per_claim, summary):
    if not labels:
        return ["## Robustness", "", "The study file names no robustness settings "
                "(`robustness:`, docs/study.md).", ""]
    md = ["## Robustness", "",
          "Every claim's verdict at each setting of the study file's `robustness:` section: the "
          "first column is this study; then other study seeds, the λ × κ grid (λ: the "
          "memory-based estimator's cost scale per metre; κ: the proximity scale of RBII-1 and "
          "RBII-2 per metre) and the other operator models. A claim is robust when it holds in "
          "all of them; otherwise the last column names the settings at which it turns.", "",
          "| # | " + " | ".join(labels) + " | robust? |",
          "|---|" + "---|" * (len(labels) + 1)]
    for cid, verdicts in per_claim.items():
        md.append(f"| {cid} | " + " | ".join(t for _, t in verdicts) + f" | {summary[cid]} |")
    md.append("")
    return md


def outcomes_section(trials):
    md = ["## Trial outcomes", "", "| stage | trials | goal reached | time limit | failed |",
          "|---|---|---|---|---|"]
    for st in ["training", "teleop", "rbii-1", "rbii-2"]:
        t = trials[trials.stage == st]
        if t.empty:
            continue
        md.append(f"| {st} | {len(t)} | {(t.status == 'goal-reached').sum()} | "
                  f"{(t.status == 'time-limit').sum()} | "
                  f"{(~t.status.isin(['goal-reached', 'time-limit'])).sum()} |")
    md.append("")
    return md


def write(data, rows, robustness, report_path, fig_dir, figures, command=None):
    subjects, trials = data["subjects"], data["trials"]
    md = ["# Study report", "",
          f"Study `{data['id']}`, seed {data['seed']}, telos {data['version']}: "
          f"{len(subjects)} simulated subjects, {len(trials)} trials "
          f"({(trials.stage == 'training').sum()} training, "
          f"{(trials.stage == 'teleop').sum()} stage one, "
          f"{trials.stage.isin(['rbii-1', 'rbii-2']).sum()} stage two). "
          "Written by tools/study_report.py from the study database (docs/study.md).", ""]
    if command:
        md += ["Made by this command (`--threads` changes no byte of the results):", "",
               "```sh", command, "```", ""]
    if data["info"].get("build"):
        md += [f"Build: `{data['info']['build']}`.", ""]
    md += ["## Subjects", ""] + subjects_table(data) + [""]
    md += claims_section(rows)
    md += robustness_section(*robustness)
    md += ["## Out of scope", "",
           "What of the paper's results the simulation cannot address:", ""] + SCOPE + [""]
    md += ["## Figures", ""]
    for name in figures:
        rel = os.path.relpath(os.path.join(fig_dir, name), os.path.dirname(report_path) or ".")
        md += [f"![{name}]({rel})", ""]
    md += outcomes_section(trials)
    with open(report_path, "w") as f:
        f.write("\n".join(md))
