#!/usr/bin/python3
"""tests/lint_docs.sh --sources on small trees written here: it fails, naming file:line, on
every kind of reference to something outside the repository planted in every folder it reads
and in a top-level file; it passes on a tree whose comments cite the repository's own docs; it
reads no build folder and not the .git entry of a worktree.

Usage: lint_docs_test.py LINT_SCRIPT
"""
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

LINT = None

# The folders the lint reads, each with a file of a kind that lives there.
FOLDERS = {"core": "include/telos/core/clock.hpp", "models": "src/assist/blending.cpp",
           "planners": "CMakeLists.txt", "hardware": "ros/mappings/gamepad.joy",
           "scenarios": "paper/task1.yaml", "tools": "plot_results.py",
           "tests": "models/belief_test.cpp", "bench": "inference_bench.cpp",
           "python": "src/bind.cpp", "cmake": "TelosDependencies.cmake", ".ci": "run"}

# Assembled so that this file's own text holds none of them whole.
S, D, ST, DEP = "SP" + "EC", "DES" + "IGN", "STY" + "LE", "DEPEN" + "DENCIES"
OUTSIDE = [f"// {S} §4.2: the action angle", f"/// Defaults are {S}'s.", f"# see {D}.md",
           f"// {D} §Errors says so", f"// rule 7 of {ST}.md", f"# as {DEP}.md warns",
           "// pap" + "er.md §3", "# ../sha" + "red/notes", "x = '/wo" + "rk/sha" + "red/data'",
           "# cat /ho" + "me/me/log", "(/ro" + "ot/x)", "at /mn" + "t/data", "/Us" + "ers/me/x",
           "in /scr" + "atch/run"]

# Lines a source file may hold: the repository's docs, system paths, words that merely contain
# the flagged names.
CLEAN = ["/// The blending weight α(C) (docs/model.md, \"Assistance: blending\").",
         "// docs/design.md, \"The kernel\"; docs/robot.md; the paper's §3.4, Eq. 7",
         "hints.ai_family = AF_UNS" + "PEC;  // IPv4 or IPv6",
         "const SweepSpec& spec = stored.spec;  // a spec, a design, a style",
         "python = \"/usr/bin/python3\"; three = \"/usr/share/javascript/three/three.min.js\"",
         "ProgressStyle style = ProgressStyle::kLines;  // TelosDependencies.cmake",
         "relative = 'tests/work/home/x'  # a path inside the tree"]


class SourcesLint(unittest.TestCase):
    def tree(self, files):
        """A tree of `files` (relative path → text) in a temporary folder."""
        root = tempfile.mkdtemp()
        self.addCleanup(shutil.rmtree, root, True)
        for path, text in files.items():
            full = os.path.join(root, path)
            os.makedirs(os.path.dirname(full), exist_ok=True)
            with open(full, "w", encoding="utf-8") as f:
                f.write(text)
        return root

    def lint(self, root):
        return subprocess.run(["sh", LINT, "--sources", root], capture_output=True, text=True,
                              check=False, timeout=60)

    def clean_tree(self):
        files = {os.path.join(folder, name): "\n".join(CLEAN) + "\n"
                 for folder, name in FOLDERS.items()}
        files["CMakeLists.txt"] = "project(telos)\n"
        return files

    def test_a_tree_that_cites_its_own_docs_passes(self):
        result = self.lint(self.tree(self.clean_tree()))
        self.assertEqual(result.returncode, 0, result.stdout)
        self.assertEqual(result.stdout.strip(),
                         "the source tree refers to nothing outside the repository")

    def test_every_kind_of_reference_fails_in_every_folder_with_its_file_and_line(self):
        # One planted line per folder, the kinds left over in tests/, two in one file; every
        # one is listed, in file order, with its line number and text.
        files = self.clean_tree()
        expected = []
        kinds = iter(OUTSIDE)
        for (folder, name), text in zip(FOLDERS.items(), kinds):
            path = os.path.join(folder, name)
            files[path] = "first line\nsecond line\n" + text + "\n"
            expected.append((path, 3, text))
        rest = list(kinds)
        files["tests/x_test.cpp"] = "".join(f"{text}\nclean\n" for text in rest)
        expected += [("tests/x_test.cpp", 2 * i + 1, text) for i, text in enumerate(rest)]
        for name in ("CMakeLists.txt", "CMakePresets.json", ".clang-tidy", "CITATION.cff"):
            files[name] = f"# x\n# from {S} §1\n"
            expected.append((name, 2, f"# from {S} §1"))
        result = self.lint(self.tree(files))
        self.assertEqual(result.returncode, 1, result.stdout)
        self.assertEqual(sorted(result.stdout.splitlines()),
                         sorted(f"{path}:{line}: refers to a file outside the repository or to a "
                                f"machine path (the sources must stand alone): {text}"
                                for path, line, text in expected))

    def test_a_single_reference_fails(self):
        for text in (OUTSIDE[0], OUTSIDE[-1]):
            files = self.clean_tree()
            files["models/a.hpp"] = text + "\n"
            with self.subTest(text=text):
                result = self.lint(self.tree(files))
                self.assertEqual(result.returncode, 1, result.stdout)
                self.assertTrue(result.stdout.startswith("models/a.hpp:1: refers to"))

    def test_build_folders_and_the_worktree_git_entry_are_not_read(self):
        files = self.clean_tree()
        files["build/default/CMakeCache.txt"] = "CMAKE_HOME_DIRECTORY:INTERNAL=/wo" + "rk/x\n"
        files["docs/figures/notes.txt"] = f"{S} §2\n"
        files["tests/__pycache__/x.txt"] = f"{S} §2\n"
        files[".git"] = "gitdir: /wo" + "rk/main/.git/worktrees/x\n"
        result = self.lint(self.tree(files))
        self.assertEqual(result.returncode, 0, result.stdout)


if __name__ == "__main__":
    LINT = sys.argv[1]
    unittest.main(argv=[sys.argv[0]])
