"""The robustness table: every claim's verdict at each setting of the study file's
`robustness:` section -- other study seeds, a λ × κ grid (the memory-based estimator's cost
scale, the proximity scale of RBII-1/2) and each operator model. A λ run holds stage one only
(λ changes nothing but the memory-based estimator, which never drives assistance); the grid
point (λ, κ) is the κ run (or the study) with the memory-based estimator's stage-one figures of
the λ run (or the study): stage one is unassisted, so its motion is the same at every point."""
from . import claims as cl
from .loading import ReportError, load, variants_of, with_memory_from


def settings(data):
    """The table's settings: a list of (axis, label, loader, point) with the study itself first.
    `axis` is "study", "seed", "grid" or "operator"; `loader()` returns the setting's data;
    `point` is a grid point's {"λ": value, "κ": value} (empty otherwise)."""
    variants = variants_of(data)
    if not variants:
        return []
    by_axis = {}
    for v in variants:
        by_axis.setdefault(v["axis"], []).append(v)
    cache = {}

    def db(v):
        if v is None:
            return data
        if v["name"] not in cache:
            try:
                cache[v["name"]] = load(v["path"])
            except ReportError as e:
                raise ReportError(f"robustness run {v['name']}: {e} (run the study again to "
                                  "complete it, or --no-robustness)") from e
        return cache[v["name"]]

    base = {"seed": str(data["seed"]), "memory_cost_scale": own_value(data, "memory_cost_scale"),
            "kappa": own_value(data, "kappa")}
    own_operator = data["info"].get("operator")
    out = [("study", f"seed {base['seed']}, λ {base['memory_cost_scale']}, "
            f"κ {base['kappa']}" + (f", {own_operator}" if own_operator else ""), lambda: data,
            {})]
    for v in by_axis.get("seed", []):
        out.append(("seed", f"seed {v['value']}", lambda v=v: db(v), {}))
    lambdas = [None] + by_axis.get("memory_cost_scale", [])
    kappas = [None] + by_axis.get("kappa", [])
    for k in kappas:
        for m in lambdas:
            if k is None and m is None:
                continue
            point = {"λ": m["value"] if m else base["memory_cost_scale"],
                     "κ": k["value"] if k else base["kappa"]}
            out.append(("grid", f"λ {point['λ']}, κ {point['κ']}", lambda k=k, m=m: (
                with_memory_from(db(k), db(m)) if m is not None else db(k)), point))
    for v in by_axis.get("operator", []):
        out.append(("operator", f"operator {v['value']}", lambda v=v: db(v), {}))
    return out


def turning_points(chosen, turned):
    """The settings at which a claim turns (`turned[k]` for setting k), named compactly: grid
    points that are exactly those of some λ values (or κ values) are named by those values."""
    names = [chosen[k][1] for k in range(len(chosen)) if turned[k] and chosen[k][0] != "grid"]
    grid = [k for k in range(len(chosen)) if chosen[k][0] == "grid"]
    hit = {k for k in grid if turned[k]}
    if hit:
        base_point = {"λ": None, "κ": None}
        for axis in ("λ", "κ"):
            values = {chosen[k][3][axis] for k in hit}
            same = {k for k in grid if chosen[k][3][axis] in values}
            others = {chosen[k][3][axis] for k in grid} - values
            if same == hit and others:
                base_point[axis] = sorted(values, key=float)
        if base_point["λ"]:
            names.append("λ " + ", ".join(base_point["λ"]) + " (at every κ)")
        elif base_point["κ"]:
            names.append("κ " + ", ".join(base_point["κ"]) + " (at every λ)")
        else:
            names += [chosen[k][1] for k in sorted(hit)]
    return names


def own_value(data, key):
    """The study's own λ or κ, as its scenario files give it (the report prints "default" when
    the database does not record it)."""
    return data["info"].get(key, "default")


def table(data, base_rows):
    """(settings' labels, per claim id the list of (verdict, text) per setting, per claim id a
    summary: "robust" or where it turns). Empty when the study has no robustness runs."""
    chosen = settings(data)
    if not chosen:
        return [], {}, {}
    labels = [label for _, label, _, _ in chosen]
    per_claim = {r["claim"].id: [(r["verdict"], cl.verdict_text(r, True))] for r in base_rows}
    for _, _, loader, _ in chosen[1:]:
        for r in cl.evaluate(loader()):
            per_claim[r["claim"].id].append((r["verdict"], cl.verdict_text(r, True)))
    summary = {}
    for cid, verdicts in per_claim.items():
        holding = [v == cl.Verdict.HOLDS for v, _ in verdicts]
        if all(holding):
            summary[cid] = "robust: holds in all"
        elif not any(holding):
            kinds = sorted({v.value for v, _ in verdicts})
            summary[cid] = "holds at no setting (" + ", ".join(kinds) + ")"
        else:
            turns = turning_points(chosen, [h != holding[0] for h in holding])
            summary[cid] = ("holds here; not at " if holding[0] else "fails here; holds at ") + \
                "; ".join(turns)
    return labels, per_claim, summary
