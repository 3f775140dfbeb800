#!/usr/bin/python3
"""The repository's own documents: the docs lint fails on what it is meant to catch (planted in
a small tree of its own) and passes on a clean one; the licence is BSD-3-Clause; CITATION.cff is
valid YAML that names telos's licence and the paper; README.md and docs/model.md cite the same
paper (title, authors, venue, DOI); the README's trace table lists every column a run writes.

Usage: docs_test.py SOURCE_DIR [TELOS]  (with TELOS, the trace columns are checked too)
"""
import csv
import os
import re
import subprocess
import sys
import tempfile
import unittest

import yaml

SRC = None
TELOS = None

TITLE = "Probabilistic Human Intent Recognition for Shared Autonomy in Assistive Robotics"
AUTHORS = ["Siddarth Jain", "Brenna Argall"]
VENUE = "ACM Transactions on Human-Robot Interaction"
DOI = "10.1145/3359614"


def read(*parts):
    with open(os.path.join(SRC, *parts), encoding="utf-8") as f:
        return f.read()


def lint(root):
    return subprocess.run(["sh", os.path.join(SRC, "tests", "lint_docs.sh"), root],
                          capture_output=True, text=True, check=False)


class DocsLint(unittest.TestCase):
    """tests/lint_docs.sh on a tree of README.md and docs/ written here."""

    def tree(self, readme, page):
        root = tempfile.mkdtemp()
        self.addCleanup(subprocess.run, ["rm", "-rf", root], check=False)
        os.makedirs(os.path.join(root, "docs", "sub"))
        with open(os.path.join(root, "README.md"), "w", encoding="utf-8") as f:
            f.write(readme)
        with open(os.path.join(root, "docs", "sub", "page.md"), "w", encoding="utf-8") as f:
            f.write(page)
        return root

    def test_a_clean_tree_passes(self):
        result = lint(self.tree("# x\nSee docs/model.md and the paper's §3.4 (Eq. 7).\n",
                                "Paths in the repository: tools/setup.sh, /usr/bin/python3.\n"))
        self.assertEqual(result.returncode, 0, result.stdout)

    def test_every_kind_of_outside_reference_fails_with_its_file_and_line(self):
        # Assembled so that this file's own text holds none of them whole.
        s, d, w, h = "SP" + "EC", "DES" + "IGN", "/wo" + "rk/", "/ho" + "me/"
        cases = [f"as {s} §3 says", f"see {d}.md", f"the {s}.md", "in pap" + "er.md",
                 "../sha" + "red/DEPEND" + "ENCIES.md", f"{w}shared/x", f"cat {h}me/notes",
                 "(/ro" + "ot/x)", "at /mn" + "t/data"]
        for text in cases:
            with self.subTest(text=text):
                result = lint(self.tree("# x\nclean\n", f"line one\n{text}\n"))
                self.assertEqual(result.returncode, 1, result.stdout)
                self.assertIn("docs/sub/page.md:2: refers to a file outside the repository",
                              result.stdout)
        result = lint(self.tree(f"# x\n\nsee {s} §4\n", "clean\n"))
        self.assertEqual(result.returncode, 1)
        self.assertIn("README.md:3:", result.stdout)

    def test_the_repository_passes(self):
        result = lint(SRC)
        self.assertEqual(result.returncode, 0, result.stdout)


class LicenceAndCitation(unittest.TestCase):
    def test_the_licence_is_bsd_3_clause(self):
        text = read("LICENSE")
        self.assertTrue(text.startswith("BSD 3-Clause License\n"), text[:60])
        for clause in ("Redistributions of source code must retain",
                       "Redistributions in binary form must reproduce",
                       "Neither the name of the copyright holder"):
            self.assertIn(clause, text)

    def test_citation_cff_names_telos_its_licence_and_the_paper(self):
        doc = yaml.safe_load(read("CITATION.cff"))
        self.assertEqual(doc["cff-version"], "1.2.0")
        self.assertEqual(doc["type"], "software")
        self.assertEqual(doc["license"], "BSD-3-Clause")
        self.assertTrue(doc["title"].startswith("telos"))
        self.assertTrue(doc["authors"])
        self.assertRegex(str(doc["version"]), r"^\d+\.\d+\.\d+$")
        version = re.search(r"project\(telos VERSION (\d+\.\d+\.\d+)", read("CMakeLists.txt"))
        self.assertIsNotNone(version)
        self.assertEqual(str(doc["version"]), version.group(1))
        papers = [r for r in doc["references"] if r.get("doi") == DOI]
        self.assertEqual(len(papers), 1, doc["references"])
        paper = papers[0]
        self.assertEqual(paper["title"], TITLE)
        self.assertEqual(paper["journal"], VENUE)
        self.assertEqual([f"{a['given-names']} {a['family-names']}" for a in paper["authors"]],
                         AUTHORS)

    def test_readme_and_the_model_page_cite_the_paper(self):
        for page in ("README.md", os.path.join("docs", "model.md")):
            # Line breaks and block-quote marks read as spaces.
            lines = [re.sub(r"^>\s?", "", line) for line in read(page).splitlines()]
            text = " ".join(" ".join(lines).split())
            with self.subTest(page=page):
                for part in (TITLE, " and ".join(AUTHORS), VENUE,
                             f"DOI [{DOI}](https://doi.org/{DOI})"):
                    self.assertTrue(part in text, f"{page} does not name {part!r}")


class TraceColumns(unittest.TestCase):
    """Every column of a `telos run` trace is in the README's table, and the count the README
    states is the count written (three goals)."""

    def test_every_trace_column_is_documented(self):
        if TELOS is None:
            self.skipTest("no telos binary given")
        with tempfile.TemporaryDirectory() as out:
            subprocess.run([TELOS, "run", os.path.join(SRC, "scenarios", "paper",
                                                       "task2-joystick.yaml"),
                            "--set", "trial.time_limit_s=0.1", "--out", out, "--quiet"],
                           check=True, capture_output=True)
            with open(os.path.join(out, "trace.csv"), encoding="utf-8") as f:
                header = next(csv.reader(f))
        readme = read("README.md")
        table = readme[readme.index("### `trace.csv`"):readme.index("### `summary.json`")]
        names = set(re.findall(r"`([^`]+)`", table))
        ranges = {"q1": [f"q{i}" for i in range(1, 7)],
                  "uh_vx": [f"uh_{c}" for c in ("vx", "vy", "vz", "wx", "wy", "wz")],
                  "ub_vx": [f"ub_{c}" for c in ("vx", "vy", "vz", "wx", "wy", "wz")]}
        documented = set()
        for name in names:
            documented.update(ranges.get(name, [name]))
        for column in header:
            generic = re.sub(r"^(amnesic|memory|rbii-1|rbii-2-adaptive|rbii-2)\.", "<e>.", column)
            generic = re.sub(r"^<e>\.p\..*$", "<e>.p.<goal>", generic)
            with self.subTest(column=column):
                self.assertTrue(column in documented or generic in documented, column)
        stated = re.search(r"a `telos run` trace has (\d+) columns", " ".join(table.split()))
        self.assertIsNotNone(stated)
        self.assertEqual(int(stated.group(1)), len(header))


if __name__ == "__main__":
    SRC = sys.argv[1]
    if len(sys.argv) > 2:
        TELOS = sys.argv[2]
    unittest.main(argv=[sys.argv[0]])
