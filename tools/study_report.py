#!/usr/bin/python3
"""The report of a `telos study` database: report.md with the table of the paper's claims judged
per (group, interface[, change of intent]) cell, the explanations of the rows that do not hold
computed from the data, the robustness table over the study file's seeds, λ × κ grid and
operator models, the scope, and the figures in the style of the paper's Figs. 6-10.

  tools/study_report.py --db OUT/study.db --out OUT [--format png|pdf|svg] [--dpi 200]

The modules are in tools/studyreport/: loading, statistics, claims, robustness, figures and
writing. Uses Debian's /usr/bin/python3 with python3-matplotlib, -numpy, -pandas and -scipy.
Same database => same bytes.
"""
import argparse
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import telos_plot_style as style  # noqa: E402
from studyreport import claims, figures, robustness, writing  # noqa: E402
from studyreport.loading import ReportError, load  # noqa: E402


def json_rows(rows):
    """The claims as plain values (for --json)."""
    out = []
    for r in rows:
        c = r["claim"]
        out.append({"id": c.id, "paper": c.paper, "tested": c.tested,
                    "verdict": r["verdict"].value, "holding": r["holding"], "judged": r["judged"],
                    "pooled": r["pooled"], "cells": [{"cell": x["name"], "outcome":
                                                      x["outcome"].value, **x["result"]}
                                                     for x in r["cells"]]})
    return out


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--db", required=True, help="the study database (OUT/study.db)")
    ap.add_argument("--out", required=True, help="folder for report.md and figures/")
    ap.add_argument("--report", help="the report's path (default OUT/report.md)")
    ap.add_argument("--figures", help="the figures' folder (default OUT/figures)")
    ap.add_argument("--command", help="the command that made the study, shown in the report")
    ap.add_argument("--json", help="also write the claims as JSON here")
    ap.add_argument("--no-robustness", action="store_true",
                    help="leave the robustness table out (its runs are not read)")
    style.add_output_arguments(ap)
    args = ap.parse_args(argv)
    report_path = args.report or os.path.join(args.out, "report.md")
    try:
        data = load(args.db)
        fig_dir = args.figures or os.path.join(args.out, "figures")
        os.makedirs(os.path.dirname(os.path.abspath(report_path)), exist_ok=True)
        rows = claims.evaluate(data)
        table = ([], {}, {}) if args.no_robustness else robustness.table(data, rows)
        names = figures.draw_all(data, figures.Output(fig_dir, args.format, args.dpi), rows,
                                 claims.own_other(data))
        writing.write(data, rows, table, report_path, fig_dir, names,
                      args.command or data["info"].get("command"))
        if args.json:
            with open(args.json, "w") as f:
                json.dump(json_rows(rows), f, indent=1, default=float)
    except ReportError as e:
        print(f"study_report.py: {e}", file=sys.stderr)
        return 2
    print(f"study_report.py: wrote {report_path} and {len(names)} figures")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
