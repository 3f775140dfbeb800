#!/usr/bin/python3
"""Key frames of a telos replay: still images of a trial at chosen times, for papers.

Reads the replay data that `telos replay` writes (format in docs/replay.md: the arm's link
shapes with their poses per tick from the collision model's own shape model, the table, the
objects, the goals, the beliefs) and draws each requested time with matplotlib's 3-D axes:
the arm, the scene, the goals coloured and sized by the chosen estimator's belief with the true
goal starred, the end-effector path so far, the current reference path, and u_h / u_blend as
arrows. One file per time, `frame-<tick>.png` at 300 dpi (or `.svg`).

Usage: replay_frames.py DATA.json --out DIR --times T1 T2 ... [--estimator E] [--format png|svg]
                        [--quiet]
"""
import argparse
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: E402

GOAL_COLOURS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#8c564b", "#e377c2",
                "#7f7f7f", "#bcbd22", "#17becf", "#ff7f0e"]
ARM_COLOUR = "#2f6fc0"
ARROW_SCALE = 2.0  # metres of arrow per m/s, as on the page


def rotation(qx, qy, qz, qw):
    """The rotation matrix of a unit quaternion."""
    return np.array([
        [1 - 2 * (qy * qy + qz * qz), 2 * (qx * qy - qz * qw), 2 * (qx * qz + qy * qw)],
        [2 * (qx * qy + qz * qw), 1 - 2 * (qx * qx + qz * qz), 2 * (qy * qz - qx * qw)],
        [2 * (qx * qz - qy * qw), 2 * (qy * qz + qx * qw), 1 - 2 * (qx * qx + qy * qy)],
    ])


def lathe(profile, segments=16):
    """Quads of a surface of revolution about local z; profile is [(radius, z), ...]."""
    faces = []
    angles = np.linspace(0.0, 2.0 * math.pi, segments + 1)
    for (r0, z0), (r1, z1) in zip(profile[:-1], profile[1:]):
        for a0, a1 in zip(angles[:-1], angles[1:]):
            faces.append([(r0 * math.cos(a0), r0 * math.sin(a0), z0),
                          (r1 * math.cos(a0), r1 * math.sin(a0), z1),
                          (r1 * math.cos(a1), r1 * math.sin(a1), z1),
                          (r0 * math.cos(a1), r0 * math.sin(a1), z0)])
    return faces


def shape_faces(shape):
    """The faces of a shape in its local frame (cylinders and capsules along z, centred)."""
    if shape["kind"] == "box":
        hx, hy, hz = (s / 2.0 for s in shape["size"])
        c = [(x, y, z) for x in (-hx, hx) for y in (-hy, hy) for z in (-hz, hz)]
        quads = [(0, 1, 3, 2), (4, 5, 7, 6), (0, 1, 5, 4), (2, 3, 7, 6), (0, 2, 6, 4), (1, 3, 7, 5)]
        return [[c[i] for i in q] for q in quads]
    r, half = shape["radius"], shape["length"] / 2.0
    if shape["kind"] == "cylinder":
        return lathe([(0.0, -half), (r, -half), (r, half), (0.0, half)])
    arc = [i * (math.pi / 2) / 4 for i in range(5)]
    profile = [(r * math.cos(-math.pi / 2 + a), -half + r * math.sin(-math.pi / 2 + a)) for a in arc]
    profile += [(r * math.cos(a), half + r * math.sin(a)) for a in arc]
    return lathe(profile, 12)


def posed(faces, pose):
    """Faces moved by pose [x, y, z, qx, qy, qz, qw]."""
    r = rotation(*pose[3:7])
    t = np.array(pose[0:3])
    return [[tuple(r @ np.array(p) + t) for p in face] for face in faces]


def view_box(data, tick):
    """Axis limits around the goals, the arm and the end-effector path, with a margin."""
    poses = data["link_poses"][tick]
    points = [g["position"] for g in data["goals"]] + data["ee"] + [[0.0, 0.0, 0.0]]
    points += [poses[7 * i:7 * i + 3] for i in range(len(data["links"]))]
    p = np.array(points)
    lo, hi = p.min(axis=0) - 0.15, p.max(axis=0) + 0.15
    lo[2] = min(lo[2], -0.02)
    return lo, hi


def table_top(obj, lo, hi):
    """The table's top face, cut to the view box (an axis-aligned table) or whole."""
    faces = posed(shape_faces(obj), obj["pose"])
    top = max(faces, key=lambda f: sum(v[2] for v in f))
    qx, qy, qz, _ = obj["pose"][3:7]
    if abs(qx) + abs(qy) + abs(qz) > 1e-9:
        return [top]
    xs, ys = [v[0] for v in top], [v[1] for v in top]
    x0, x1 = max(min(xs), lo[0]), min(max(xs), hi[0])
    y0, y1 = max(min(ys), lo[1]), min(max(ys), hi[1])
    z = top[0][2]
    return [[(x0, y0, z), (x1, y0, z), (x1, y1, z), (x0, y1, z)]]


def draw_frame(data, tick, estimator, path):
    fig = plt.figure(figsize=(6.0, 5.0))
    # Drawn in order (table, objects, arm, goals, paths): matplotlib's depth sort of whole
    # collections would put the table over the arm.
    ax = fig.add_subplot(projection="3d", computed_zorder=False)
    lo, hi = view_box(data, tick)
    for obj in data["objects"]:
        if obj["table"]:
            ax.add_collection3d(Poly3DCollection(table_top(obj, lo, hi), facecolor="#c8a878",
                                                 edgecolor="none", zorder=0))
            continue
        ax.add_collection3d(Poly3DCollection(posed(shape_faces(obj), obj["pose"]),
                                             facecolor="#7fb07f", edgecolor="none", alpha=0.6,
                                             zorder=1))
    poses = data["link_poses"][tick]
    hits = {c["tick"]: c for c in data["collisions"]}
    for i, link in enumerate(data["links"]):
        colour = "#d01010" if tick in hits and hits[tick]["a"] == link["name"] else ARM_COLOUR
        ax.add_collection3d(Poly3DCollection(posed(shape_faces(link), poses[7 * i:7 * i + 7]),
                                             facecolor=colour, edgecolor="#1d4f8f",
                                             linewidth=0.1, alpha=0.95, zorder=2))
    belief = data["beliefs"][estimator]
    truth = data["true_goal"][tick]
    for g, goal in enumerate(data["goals"]):
        p = belief["p"][tick][g]
        x, y, z = goal["position"]
        ax.scatter([x], [y], [z], s=20 + 200 * p, color=GOAL_COLOURS[g % 10],
                   marker="*" if g == truth else "o", depthshade=False, zorder=3)
        ax.text(x, y, z + 0.04, "%s %.2f" % (goal["name"], p), fontsize=6, zorder=5)
    ee = np.array(data["ee"][: tick + 1])
    ax.plot(ee[:, 0], ee[:, 1], ee[:, 2], color="#333333", linewidth=0.8, zorder=4)
    active = [r for r in data["references"] if r["tick"] <= tick]
    if active and active[-1]["path"]:
        ref = np.array(active[-1]["path"])
        ax.plot(ref[:, 0], ref[:, 1], ref[:, 2], color=GOAL_COLOURS[active[-1]["goal"] % 10],
                linestyle="--", linewidth=0.8, zorder=4)
    x, y, z = data["ee"][tick]
    for key, colour in (("uh", "#1060ff"), ("ub", "#ff7000")):
        v = np.array(data[key][tick][0:3]) * ARROW_SCALE
        if np.linalg.norm(v) > 1e-4:
            ax.quiver(x, y, z, v[0], v[1], v[2], color=colour, linewidth=1.0, zorder=4)
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_zlim(lo[2], hi[2])
    ax.set_box_aspect(tuple(hi - lo))
    ax.view_init(elev=25, azim=-43)
    ax.set_xlabel("x (m)", fontsize=7)
    ax.set_ylabel("y (m)", fontsize=7)
    ax.set_zlabel("z (m)", fontsize=7)
    ax.tick_params(labelsize=6)
    names = data["goal_names"]
    ax.set_title("t = %.2f s   mode %s   %s MAP %s (C = %.2f)   \u03b1 = %.2f"
                 % (data["t"][tick], data["mode_names"][data["mode"][tick]], estimator,
                    names[belief["map"][tick]], belief["confidence"][tick], data["alpha"][tick]),
                 fontsize=7)
    fig.savefig(path, dpi=300, bbox_inches="tight")
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("data")
    parser.add_argument("--out", required=True)
    parser.add_argument("--times", type=float, nargs="+", required=True)
    parser.add_argument("--estimator")
    parser.add_argument("--format", choices=("png", "svg"), default="png")
    parser.add_argument("--quiet", action="store_true", help="print nothing on success")
    args = parser.parse_args()
    with open(args.data, encoding="utf-8") as f:
        data = json.load(f)
    estimator = args.estimator or data["estimators"][-1]
    if estimator not in data["beliefs"]:
        sys.exit("replay_frames.py: --estimator: expected one of %s, got '%s'"
                 % (", ".join(data["estimators"]), estimator))
    os.makedirs(args.out, exist_ok=True)
    last = data["ticks"] - 1
    for t in args.times:
        tick = min(last, max(0, int(round(t / data["dt"]))))
        path = os.path.join(args.out, "frame-%06d.%s" % (tick, args.format))
        draw_frame(data, tick, estimator, path)
        if not args.quiet:
            print("wrote %s (t = %.2f s)" % (path, data["t"][tick]))


if __name__ == "__main__":
    main()
