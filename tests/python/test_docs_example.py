"""The worked example of docs/library.md runs as written: its ```python blocks, in order, as one
program, from the source tree (where its relative paths point)."""

import os
import re
import subprocess
import sys

from conftest import CLI, SOURCE


def test_the_worked_example_in_docs_library_md_runs(tmp_path):
    text = (SOURCE / "docs" / "library.md").read_text()
    blocks = re.findall(r"```python\n(.*?)```", text, flags=re.S)
    assert len(blocks) >= 4
    script = tmp_path / "example.py"
    script.write_text("\n".join(blocks))
    # The example calls the tool by name, as the doc says: put the build's tool first on PATH.
    env = dict(os.environ, PATH=os.path.dirname(CLI) + os.pathsep + os.environ["PATH"])
    done = subprocess.run([sys.executable, str(script)], cwd=SOURCE, env=env,
                          capture_output=True, text=True, timeout=150)
    assert done.returncode == 0, done.stderr
    # The example prints what it checks; the last line is its own verdict.
    assert done.stdout.strip().splitlines()[-1] == "example: ok"
