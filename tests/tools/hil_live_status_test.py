#!/usr/bin/python3
"""`telos hil` on a terminal (a pseudo-terminal here) against telos-fake-arm on 127.0.0.1: with
the default `--status auto` it shows one status line rewritten in place ten times per second of
the trial — time, mode, MAP goal and confidence, alpha and the link's health — and ends it with
a newline before the closing lines; overruns are a count against their threshold, a fault only
beyond it.

Usage: hil_live_status_test.py TELOS FAKE_ARM SOURCE_DIR
Every process is bounded (--max-s, --duration, a timeout) and killed by its PID on every way out.
"""
import json
import os
import pty
import re
import select
import subprocess
import sys
import tempfile
import time
import tty
import unittest

TELOS = FAKE = SRC = None
STATUS = re.compile(r"t (\d+\.\d\d) s  mode [a-z-]+  rbii-2 [a-z_]+ C \d\.\d\d  alpha \d\.\d\d  "
                    r"link (ok|waiting) \(lost \d+, \d+ ticks without state\)")


def start_fake_arm(log_path, max_s):
    """A fake arm on a free port; returns (process, port) once it listens."""
    log = open(log_path, "w", encoding="utf-8")
    fake = subprocess.Popen([FAKE, "--port", "0", "--max-s", str(max_s)], stdout=log,
                            stderr=subprocess.STDOUT)
    log.close()
    for _ in range(50):
        with open(log_path, encoding="utf-8") as f:
            first = f.readline()
        m = re.search(r'"event":"listening","port":(\d+)', first)
        if m:
            return fake, int(m.group(1))
        time.sleep(0.1)
    fake.kill()
    fake.wait()
    raise AssertionError(f"the fake arm did not start: {first}")


def run_on_terminal(argv, timeout_s):
    """Runs argv with stdout on a raw pseudo-terminal (no newline translation) and stderr on a
    pipe; returns (exit code, what the terminal showed, stderr)."""
    master, slave = pty.openpty()
    tty.setraw(slave)
    proc = subprocess.Popen(argv, stdout=slave, stderr=subprocess.PIPE, stdin=subprocess.DEVNULL)
    os.close(slave)
    shown = b""
    deadline = time.monotonic() + timeout_s
    try:
        while time.monotonic() < deadline:
            ready, _, _ = select.select([master], [], [], 0.2)
            if ready:
                try:
                    chunk = os.read(master, 4096)
                except OSError:  # the child closed the terminal
                    break
                if not chunk:
                    break
                shown += chunk
            elif proc.poll() is not None:
                break
        code = proc.wait(timeout=max(1.0, deadline - time.monotonic()))
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
        os.close(master)
    err = proc.stderr.read().decode()
    proc.stderr.close()
    return code, shown.decode("utf-8", "replace"), err


class LiveStatus(unittest.TestCase):
    def test_one_line_rewritten_ten_times_per_second_on_a_terminal(self):
        with tempfile.TemporaryDirectory() as work:
            fake, port = start_fake_arm(os.path.join(work, "fake.log"), 15)
            try:
                scenario = os.path.join(SRC, "scenarios", "paper", "task1-joystick.yaml")
                code, shown, err = run_on_terminal(
                    [TELOS, "hil", scenario, "--robot", f"udp://127.0.0.1:{port}", "--seed", "1",
                     "--duration", "2", "--out", os.path.join(work, "out")], 20)
            finally:
                fake.kill()
                fake.wait()
            self.assertEqual(code, 0, shown + err)
            live, sep, rest = shown.partition("\n")
            self.assertTrue(sep, f"the live line was never ended: {shown!r}")
            # \r, the status, then erase-to-end-of-line, once per 0.1 s of the 2 s trial.
            updates = live.split("\r")
            self.assertEqual(updates[0], "", f"text before the first update: {updates[0]!r}")
            updates = updates[1:]
            self.assertEqual(len(updates), 20, live)
            times = []
            for u in updates:
                self.assertTrue(u.endswith("\033[K"), repr(u))
                m = STATUS.fullmatch(u[:-3])
                self.assertIsNotNone(m, repr(u))
                times.append(float(m.group(1)))
            self.assertEqual(times, [round(0.1 * k, 2) for k in range(20)])
            # Then whole lines: the trial's table and the closing line, overruns as a count.
            self.assertNotIn("\r", rest)
            closing = [ln for ln in rest.splitlines() if ln.startswith("hil: ")]
            self.assertEqual(len(closing), 1, rest)
            self.assertRegex(closing[0], r"^hil: completed(; faults: [a-z-, ]+)?; 200 ticks on udp://127\.0\.0\.1:\d+, "
                             r".* \d+ overruns \(> 1 ms late\) of \d+ ticks, "
                             r"(within|more than) the 5 % allowed$")
            # A loaded machine may be late more often than allowed; only then is it a fault.
            with open(os.path.join(work, "out", "timing.json"), encoding="utf-8") as f:
                timing = json.load(f)
            self.assertEqual(timing["status"], "completed")
            within = "within the 5 % allowed" in closing[0]
            self.assertEqual("overrun" in timing["faults"], not within, closing[0])
            faults = re.search(r"; faults: ([a-z-, ]+);", closing[0])
            listed = faults.group(1).split(", ") if faults else []
            self.assertEqual("overrun" in listed, not within, closing[0])


if __name__ == "__main__":
    TELOS, FAKE, SRC = sys.argv[1:4]
    unittest.main(argv=[sys.argv[0]])
