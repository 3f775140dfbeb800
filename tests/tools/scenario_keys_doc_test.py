#!/usr/bin/python3
"""Every scenario key named in docs/scenario.md and docs/operator.md is one the loader accepts,
and every key the loader accepts is documented there.

What the loader accepts is asked of the real binary: `telos validate` with `--set SECTION.zz=1`
(a key no section has) fails with "unknown key; expected one of: a, b, ..." — the section's
accepted keys. What the docs name is read from their YAML examples (``` yaml blocks, flattened
to dotted paths) and from every `section.key` path written in backquotes; the operator
parameters are the first column of operator.md's table of profile parameters.

Usage: scenario_keys_doc_test.py TELOS SOURCE_DIR
"""
import re
import subprocess
import sys
from pathlib import Path

import yaml

SECTIONS = ["trial", "world", "goals", "robot", "interface", "operator", "inference",
            "assistance", "planner"]
TOP_LEVEL = SECTIONS + ["name", "description"]
UNKNOWN = "zz_not_a_key"


def accepted_keys(telos, src):
    """{section path: set of keys} as the loader reports them."""
    joystick = src / "scenarios/paper/task1-joystick.yaml"
    sip = src / "scenarios/paper/task1-sip-n-puff.yaml"
    probes = {
        "": (joystick, []),
        "trial": (joystick, []),
        "world": (joystick, []),
        "world.table": (joystick, []),
        "world.objects[]": (joystick, []),
        "goals[]": (joystick, []),
        "robot": (joystick, []),
        "interface": (joystick, []),
        "interface (sip-n-puff)": (sip, []),
        "operator": (joystick, []),
        "operator.intent": (joystick, []),
        "operator.intent.schedule[]": (
            joystick, ["--set", "operator.intent={schedule: [{goal: bottle_left, t: 0}]}"]),
        "operator.params": (joystick, []),
        "inference": (joystick, []),
        "assistance": (joystick, []),
        "planner": (joystick, []),
    }
    keys = {}
    for section, (scenario, extra) in probes.items():
        path = section.split(" ")[0].replace("[]", "[0]")
        target = f"{path}.{UNKNOWN}" if path else UNKNOWN
        if path == "operator.intent.schedule[0]":
            extra = ["--set", "operator.intent={schedule: [{goal: bottle_left, t: 0, "
                     f"{UNKNOWN}: 1}}]}}"]
            args = [telos, "validate", str(scenario)] + extra
        else:
            args = [telos, "validate", str(scenario)] + extra + ["--set", f"{target}=1"]
        r = subprocess.run(args, capture_output=True, text=True, timeout=60)
        # "unknown key; expected one of: a, b, c" or "...; expected a, b or c".
        m = re.search(r"expected (?:one of:? )?(.*)$", r.stderr.strip())
        if r.returncode != 2 or not m or UNKNOWN not in r.stderr:
            sys.exit(f"FAIL: probing '{section}' did not list its keys: {r.stderr.strip()}")
        listed = {k.strip() for k in re.split(r",| or ", m.group(1)) if k.strip()}
        keys[section.split(" ")[0]] = keys.get(section.split(" ")[0], set()) | listed
    return keys


def flatten(node, prefix, out):
    if isinstance(node, dict):
        for k, v in node.items():
            path = f"{prefix}.{k}" if prefix else str(k)
            out.add(path)
            flatten(v, path, out)
    elif isinstance(node, list):
        for item in node:
            if isinstance(item, (dict, list)):
                flatten(item, prefix + "[]", out)


def documented_paths(src):
    paths = set()
    for name in ["docs/scenario.md", "docs/operator.md"]:
        text = (src / name).read_text()
        for block in re.findall(r"```yaml\n(.*?)```", text, re.S):
            # Commented-out keys are documented too ("# soft_threshold: 0.002 # ...").
            uncommented = re.sub(r"^(\s*)# ?([a-z_]+:)", r"\1\2", block, flags=re.M)
            for candidate in (block, uncommented):
                try:
                    doc = yaml.safe_load(candidate)
                except yaml.YAMLError:
                    continue
                if isinstance(doc, dict) and set(doc) <= set(TOP_LEVEL):
                    flatten(doc, "", paths)
        # A key path alone in backquotes (not inside a quoted error message).
        for m in re.finditer(r"`((?:%s)(?:\.[a-z_]+|\[\d*\])+)`" % "|".join(SECTIONS), text):
            paths.add(re.sub(r"\[\d*\]", "[]", m.group(1)))
        for m in re.finditer(r"^\| `([a-z_]+)` \|", text, re.M):
            if name == "docs/operator.md":
                paths.add("operator.params." + m.group(1))
        # The top-level table of scenario.md: | `name` | no | ... |
        for m in re.finditer(r"^\| `([a-z_]+)` \| (?:yes|no) \|", text, re.M):
            paths.add(m.group(1))
    return paths


def split(path):
    """'interface.dead_zone' -> ('interface', 'dead_zone'); 'name' -> ('', 'name')."""
    if "." not in path:
        return "", path
    section, key = path.rsplit(".", 1)
    return section, key


def main():
    telos, src = sys.argv[1], Path(sys.argv[2])
    accepted = accepted_keys(telos, src)
    documented = documented_paths(src)
    problems = []
    for path in sorted(documented):
        section, key = split(path)
        if section in accepted and key not in accepted[section]:
            problems.append(f"documented but rejected by the loader: {path}")
        elif section not in accepted and path not in {f"{s}.{k}" for s in accepted
                                                       for k in accepted[s]}:
            # A path below a key whose value is not a section (e.g. robot.start's list).
            parent, _ = split(section)
            if not any(section == f"{p}.{k}" if p else section == k
                       for p in accepted for k in accepted[p]):
                problems.append(f"documented but not a section the loader reads: {path}")
    for section, keys in sorted(accepted.items()):
        for key in sorted(keys):
            path = f"{section}.{key}" if section else key
            if path not in documented:
                problems.append(f"accepted by the loader but not documented in docs/scenario.md "
                                f"or docs/operator.md: {path}")
    if problems:
        print("\n".join("FAIL: " + p for p in problems))
        sys.exit(1)
    print(f"scenario keys: {sum(len(k) for k in accepted.values())} accepted keys, all "
          f"documented; {len(documented)} documented paths, all accepted")


if __name__ == "__main__":
    main()
