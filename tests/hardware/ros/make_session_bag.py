#!/usr/bin/python3
"""Writes a small synthetic kinova-ros session as a rosbag with the real rosbag API: joint states
at 100 Hz on /m1n6s200_driver/out/joint_state (radians, kinova-ros joint names, finger joints
too), /joy at 50 Hz (axis 1 forward, a button press at 1.0 s) and /goal (std_msgs/String: A,
then B from 1.5 s).

usage: make_session_bag.py OUT.bag [--seconds S]
"""
import argparse
import math

import rosbag
import rospy
from sensor_msgs.msg import JointState, Joy
from std_msgs.msg import String

START_S = 1700000000  # record times as a real bag has them (s since the epoch)
HOME = (4.80469, 2.92482, 1.002, 4.20319, 1.4458, 1.3233)


def stamp(ns):
    """The record time `ns` nanoseconds after the start (integer: no rounding)."""
    return rospy.Time(START_S + ns // 1_000_000_000, ns % 1_000_000_000)


def joints_at(t):
    """A smooth motion away from the Kinova home pose (rad)."""
    return [q + 0.1 * math.sin(0.7 * t + i) * (1 if i < 3 else 0.5) for i, q in enumerate(HOME)]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out")
    ap.add_argument("--seconds", type=float, default=3.0)
    args = ap.parse_args()
    with rosbag.Bag(args.out, "w") as bag:
        n = int(round(args.seconds * 100))
        for k in range(n + 1):
            t = k / 100.0
            js = JointState()
            js.header.stamp = stamp(k * 10_000_000)
            js.name = [f"m1n6s200_joint_{i}" for i in range(1, 7)] + [
                "m1n6s200_joint_finger_1", "m1n6s200_joint_finger_2"]
            js.position = joints_at(t) + [0.1, 0.1]
            js.velocity = [0.0] * 8
            js.effort = [0.0] * 8
            bag.write("/m1n6s200_driver/out/joint_state", js, stamp(k * 10_000_000))
        for k in range(int(round(args.seconds * 50)) + 1):
            t = k / 50.0
            joy = Joy()
            joy.header.stamp = stamp(k * 20_000_000)
            joy.axes = [0.0, 0.8, 0.0, -0.4, 0.0, 0.0]  # float32 on the wire
            joy.buttons = [1 if 50 <= k < 55 else 0, 0, 0, 0]  # held from 1.0 s to 1.1 s
            bag.write("/joy", joy, stamp(k * 20_000_000))
        for ns, name in ((0, "A"), (1_500_000_000, "B")):
            bag.write("/goal", String(data=name), stamp(ns))


if __name__ == "__main__":
    main()
