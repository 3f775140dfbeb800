#!/usr/bin/env python3
"""Turns a `telos run` trace of a joystick scenario into a recorded /joy stream for
telos-joy-replay, in the layout of hardware/ros/mappings/gamepad.joy (x = axes[1], y = axes[0],
twist = axes[3], mode = buttons[0]; 8 axes, 11 buttons like an Xbox pad under joy_node).

Each trace row's u_h is turned back into the raw axes that produce it (docs/operator.md: speed =
full speed · sign(a)(|a| − dead zone)/(1 − dead zone)), and a change of the mode column into a
press of the mode button in that tick. One message per tick, at t = lead-in + tick · dt, after
--lead-in-s of neutral messages (the replay may start a little before the trial's first tick;
task time counts from the first input).

    make_joy_recording.py TRACE.csv OUT.rec [--lead-in-s 1] [--max-linear 0.15] [--max-angular 0.5]
"""
import argparse
import csv


def raw(u, full, dead_zone):
    if u == 0.0:
        return 0.0
    s = min(abs(u) / full, 1.0)
    a = s * (1.0 - dead_zone) + dead_zone
    return a if u > 0 else -a


def main():
    p = argparse.ArgumentParser()
    p.add_argument("trace")
    p.add_argument("out")
    p.add_argument("--max-linear", type=float, default=0.15)
    p.add_argument("--max-angular", type=float, default=0.5)
    p.add_argument("--max-gripper", type=float, default=1.0)
    p.add_argument("--dead-zone", type=float, default=0.05)
    p.add_argument("--lead-in-s", type=float, default=1.0)
    p.add_argument("--dt", type=float, default=0.01)
    a = p.parse_args()
    with open(a.trace, newline="") as f, open(a.out, "w") as out:
        out.write("# /joy recording (gamepad.joy layout) made by make_joy_recording.py from\n")
        out.write("# a telos run trace: t_s axes[0..7] | buttons[0..10]\n")
        previous_mode = None
        neutral = " ".join(["0"] * 8) + " | " + " ".join(["0"] * 11)
        for i in range(round(a.lead_in_s / a.dt)):
            out.write("%.2f %s\n" % (i * a.dt, neutral))
        for row in csv.DictReader(f):
            mode = row["mode"]
            vals = {k: float(row[k]) for k in
                    ("uh_vx", "uh_vy", "uh_vz", "uh_wx", "uh_wy", "uh_wz", "uh_gripper")}
            x = y = twist = 0.0
            if mode == "translation":
                full = a.max_linear
                x, y, twist = (raw(vals[k], full, a.dead_zone) for k in ("uh_vx", "uh_vy", "uh_vz"))
            elif mode == "wrist":
                full = a.max_angular
                x, y, twist = (raw(vals[k], full, a.dead_zone) for k in ("uh_wx", "uh_wy", "uh_wz"))
            elif mode == "finger":
                x = raw(vals["uh_gripper"], a.max_gripper, a.dead_zone)
            press = 1 if previous_mode is not None and mode != previous_mode else 0
            previous_mode = mode
            axes = [y, x, 0.0, twist, 0.0, 0.0, 0.0, 0.0]
            buttons = [press] + [0] * 10
            out.write("%.2f %s | %s\n" % (a.lead_in_s + float(row["t"]), " ".join("%.6g" % v for v in axes),
                                          " ".join(str(b) for b in buttons)))


if __name__ == "__main__":
    main()
