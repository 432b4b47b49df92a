"""The Python examples of README "Python" and of docs/python.md, as written there, run in a
scratch folder and print what the documents say they print."""

import os
import subprocess
import sys

import tmbs
from conftest import SOURCE_DIR


def python_blocks():
    with open(os.path.join(SOURCE_DIR, "README.md"), encoding="utf-8") as readme:
        text = readme.read()
    section = text[text.index("\n## Python\n"):]
    end = section.find("\n## ", 1)
    section = section if end < 0 else section[:end]
    with open(os.path.join(SOURCE_DIR, "docs", "python.md"), encoding="utf-8") as document:
        section += document.read()
    return [block[:block.index("\n```\n")] for block in section.split("```python\n")[1:]]


def test_the_documents_examples_run_and_print_what_they_say(tmp_path):
    blocks = python_blocks()
    assert len(blocks) == 2
    # The package this suite imports (its parent folder), also when PYTHONPATH was relative.
    package_parent = os.path.dirname(os.path.dirname(os.path.abspath(tmbs.__file__)))
    environment = dict(os.environ, PYTHONPATH=package_parent)
    stdout = ""
    for code in blocks:
        completed = subprocess.run([sys.executable, "-c", code], cwd=tmp_path,
                                   capture_output=True, text=True, check=False,
                                   env=environment)
        assert completed.returncode == 0, completed.stderr
        stdout += completed.stdout
    lines = stdout.splitlines()
    # The round trip of README's example: lengths and back, certified, to round-off.
    round_trip = next(line for line in lines if line.startswith("largest |pose - forward"))
    assert float(round_trip.split(": ")[1].split(" in")[0]) < 1e-9
    # 8 in of heave at 0.5 Hz with Q in [0, 19000] lb: the rows where the platform's
    # deceleration at the top asks more than 19000 lb of an actuator are outside (31 of 200 in
    # `tmbs trajectory` on the same motion, as both examples print).
    assert lines.count("rows outside the limits: 31") == 2
    assert "heave step: Z(1 s) = 1.000000 in, ok" in lines
