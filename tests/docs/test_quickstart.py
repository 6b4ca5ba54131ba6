#!/usr/bin/python3
"""README.md's quick start, run as written: every command of the block between the
`<!-- quickstart:begin -->` and `<!-- quickstart:end -->` markers, in order, in a fresh
directory that has the repository's examples/ and plots/ (build/drlab is the drlab under
test), each exiting 0 and leaving the output it names (--out, or the file a plot says it
wrote). The install and build lines are checked to be there and not run: the tree under test
is built already. Run by ctest with DRLAB and DRLAB_SOURCE_DIR in the environment."""
import os
import re
import shlex
import subprocess
import sys
import tempfile
import unittest

SOURCE = os.environ.get("DRLAB_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
DRLAB = os.environ.get("DRLAB", os.path.join(SOURCE, "build", "drlab"))
NOT_RUN = ("bash scripts/install-deps.sh", "JOBS=2 bash scripts/build.sh")


def quickstart_commands():
    with open(os.path.join(SOURCE, "README.md")) as f:
        text = f.read()
    m = re.search(r"<!-- quickstart:begin -->\n```[a-z]*\n(.*?)```\n<!-- quickstart:end -->", text, re.S)
    if not m:
        raise AssertionError("README.md has no quick start block between the quickstart markers")
    commands = []
    for line in m.group(1).splitlines():
        line = line.split(" #", 1)[0].strip()
        if line and not line.startswith("#"):
            commands.append(line)
    return commands


class QuickStart(unittest.TestCase):
    def test_every_command_runs_and_leaves_its_output(self):
        commands = quickstart_commands()
        for c in NOT_RUN:
            self.assertIn(c, commands)
        with tempfile.TemporaryDirectory(prefix="drlab_quickstart_") as tmp:
            for d in ("examples", "plots"):
                os.symlink(os.path.join(os.path.abspath(SOURCE), d), os.path.join(tmp, d))
            os.makedirs(os.path.join(tmp, "build"))
            os.symlink(os.path.abspath(DRLAB), os.path.join(tmp, "build", "drlab"))
            ran = 0
            for c in commands:
                if c in NOT_RUN:
                    continue
                with self.subTest(command=c):
                    r = subprocess.run(c, shell=True, cwd=tmp, capture_output=True, text=True, timeout=1200)
                    self.assertEqual(r.returncode, 0, f"{c}\n{r.stdout}\n{r.stderr}")
                    self.assertTrue(r.stdout.strip(), c)  # every command says what it did
                    words = shlex.split(c)
                    outputs = [words[i + 1] for i, w in enumerate(words[:-1]) if w == "--out"]
                    outputs += re.findall(r"^wrote (\S+)$", r.stdout, re.M)
                    if not words[0].endswith("drlab") or words[1] != "info":
                        self.assertTrue(outputs, f"{c}: names no output")
                    for o in outputs:
                        p = os.path.join(tmp, o)
                        self.assertTrue(os.path.exists(p), f"{c}: {o} missing")
                        if os.path.isdir(p):
                            self.assertTrue(os.listdir(p), f"{c}: {o} is empty")
                        else:
                            self.assertGreater(os.path.getsize(p), 0, f"{c}: {o} is empty")
                    ran += 1
            self.assertGreaterEqual(ran, 5)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1] + sys.argv[1:])
