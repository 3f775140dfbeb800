#!/usr/bin/python3
"""`telos import rosbag` end to end: a bag written with the real rosbag API (make_session_bag.py)
becomes a log whose positions and orientations match the MICO's forward kinematics computed here
independently from docs/robot.md's DH table, whose commands are the joystick interface's for /joy
axes (mode switching on the button press), whose goal follows the /goal topic, and that
`telos infer` reads. Without /joy, u_h is the forward difference of the rows' poses. A bad bag, a
missing topic and an unknown goal each fail with one line and exit code 2.

usage: rosbag_import_test.py TELOS SOURCE_DIR
"""
import math
import os
import subprocess
import sys
import tempfile
import unittest

import numpy as np

TELOS, SRC = sys.argv[1], sys.argv[2]
HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import make_session_bag  # noqa: E402  (the bag's own joint motion)

GOALS = """goals:
  - {name: A, position: [0.3, -0.3, 0.3]}
  - {name: B, position: [0.1, -0.4, 0.2]}
"""


def mico_fk(q):
    """Classic DH of the MICO (docs/robot.md): end-effector position and rotation matrix."""
    d1, d2, d3, d4, d5, d6, e2 = 0.2755, 0.29, 0.1233, 0.0741, 0.0741, 0.160, 0.0070
    aa = math.radians(30.0)
    k = math.sin(aa) / math.sin(2 * aa)
    rows = [  # a, alpha, d, sign, offset
        (0, math.pi / 2, d1, -1, 0), (d2, math.pi, 0, 1, -math.pi / 2),
        (0, math.pi / 2, -e2, 1, math.pi / 2), (0, math.pi / 3, -(d3 + k * d4), 1, 0),
        (0, math.pi / 3, -(k * d4 + k * d5), 1, -math.pi), (0, math.pi, -(k * d5 + d6), 1, math.pi / 2)]
    t = np.eye(4)
    for (a, alpha, d, s, o), qi in zip(rows, q):
        th = s * qi + o
        ct, st, ca, sa = math.cos(th), math.sin(th), math.cos(alpha), math.sin(alpha)
        t = t @ np.array([[ct, -st * ca, st * sa, a * ct], [st, ct * ca, -ct * sa, a * st],
                          [0, sa, ca, d], [0, 0, 0, 1]])
    return t[:3, 3], t[:3, :3]


def quat_matrix(w, x, y, z):
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def read_csv(path):
    with open(path) as f:
        header = f.readline().strip().split(",")
        return header, [dict(zip(header, line.strip().split(","))) for line in f if line.strip()]


class RosbagImport(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.dir = cls.tmp.name
        cls.bag = os.path.join(cls.dir, "session.bag")
        subprocess.run([sys.executable, os.path.join(HERE, "make_session_bag.py"), cls.bag],
                       check=True)
        cls.goals = os.path.join(cls.dir, "goals.yaml")
        with open(cls.goals, "w") as f:
            f.write(GOALS)
        cls.map = os.path.join(SRC, "hardware/ros/mappings/gamepad.joy")

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def telos(self, *args):
        return subprocess.run([TELOS, *args], capture_output=True, text=True, cwd=self.dir)

    def test_fk_of_this_test_meets_the_check_values(self):
        p, _ = mico_fk(make_session_bag.HOME)
        np.testing.assert_allclose(p, [0.2149, -0.2036, 0.4187], atol=1e-4)
        p, _ = mico_fk([0, math.pi, math.pi, 0, 0, 0])
        np.testing.assert_allclose(p, [0.0, 0.0671, 0.9771], atol=1e-4)

    def test_joy_and_goal_topic(self):
        out = os.path.join(self.dir, "joy.csv")
        r = self.telos("import", "rosbag", self.bag, "--goals", self.goals, "--out", out,
                       "--joy", "/joy", "--map", self.map, "--goal-topic", "/goal")
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        header, rows = read_csv(out)
        self.assertEqual(header, "t,x,y,z,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz,mode,goal".split(","))
        self.assertEqual(len(rows), 31)  # 0 .. 3 s at 10 Hz
        x, tw = float(np.float32(0.8)), float(np.float32(0.4))  # Joy axes are float32
        c = [(x - 0.05) / 0.95, 0.0, -(tw - 0.05) / 0.95]  # dead zone 0.05 (docs/operator.md)
        for k, row in enumerate(rows):
            t = k / 10.0
            self.assertAlmostEqual(float(row["t"]), t, places=12)
            # Row k sits on the joint state recorded at exactly k/10 s.
            p, rot = mico_fk(make_session_bag.joints_at(t))
            got = [float(row[n]) for n in ("x", "y", "z")]
            np.testing.assert_allclose(got, p, atol=1e-9)
            qm = quat_matrix(*(float(row[n]) for n in ("qw", "qx", "qy", "qz")))
            np.testing.assert_allclose(qm, rot, atol=1e-9)
            u = [float(row[n]) for n in ("vx", "vy", "vz", "wx", "wy", "wz")]
            if t < 1.0:  # translation until the press at 1.0 s, then wrist
                self.assertEqual(row["mode"], "translation")
                np.testing.assert_allclose(u, [0.15 * x for x in c] + [0, 0, 0], atol=1e-12)
            else:
                self.assertEqual(row["mode"], "wrist")
                np.testing.assert_allclose(u, [0, 0, 0] + [0.5 * x for x in c], atol=1e-12)
            self.assertEqual(row["goal"], "A" if t < 1.5 else "B")
        summary = os.path.join(self.dir, "joy.json")
        r = self.telos("infer", "--goals", self.goals, out, "--summary", summary)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)

    def test_without_joy_uh_is_the_forward_difference(self):
        out = os.path.join(self.dir, "fd.csv")
        r = self.telos("import", "rosbag", self.bag, "--goals", self.goals, "--out", out,
                       "--goal", "B", "--rate", "5")
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        _, rows = read_csv(out)
        self.assertEqual(len(rows), 16)  # 0 .. 3 s at 5 Hz
        pos = np.array([[float(r[n]) for n in ("x", "y", "z")] for r in rows])
        for k, row in enumerate(rows):
            self.assertEqual(row["mode"], "full")
            self.assertEqual(row["goal"], "B")
            a, b = (k, k + 1) if k + 1 < len(rows) else (k - 1, k)
            v = [float(row[n]) for n in ("vx", "vy", "vz")]
            np.testing.assert_allclose(v, (pos[b] - pos[a]) * 5.0, atol=1e-9)

    def expect_error(self, args, text):
        out = os.path.join(self.dir, "bad.csv")
        r = self.telos("import", "rosbag", *args, "--goals", self.goals, "--out", out)
        self.assertEqual(r.returncode, 2, r.stdout + r.stderr)
        self.assertEqual(r.stderr.count("\n"), 1, r.stderr)
        self.assertIn(text, r.stderr)
        self.assertFalse(os.path.exists(out))

    def test_errors(self):
        notabag = os.path.join(self.dir, "notabag.bag")
        with open(notabag, "w") as f:
            f.write("hello\n")
        self.expect_error([notabag], "notabag.bag: cannot read the bag")
        self.expect_error([self.bag, "--joy", "/nope", "--map", self.map],
                          "--joy /nope: no such topic in the bag")
        self.expect_error([self.bag, "--joints", "/joy"],
                          "--joints /joy: expected sensor_msgs/JointState messages, got "
                          "sensor_msgs/Joy")
        self.expect_error([self.bag, "--goal", "Z"], "--goal: unknown goal 'Z'")
        self.expect_error([self.bag, "--joy", "/joy"], "--joy TOPIC and --map FILE go together")


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])
