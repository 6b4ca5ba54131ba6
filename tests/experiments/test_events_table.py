#!/usr/bin/python3
"""experiments/events_table.py (issue #12, requirement 6): the per-engine table of the per-event
checks, computed from verify.json files. The test makes real runs (drlab generate, mesh --events,
verify --theorems all --events) of two engines on two inputs, a summary like the main job's, and
checks the table against the verify reports read here independently: per engine and case the
sum of events and violations, the count of inputs where the check applied, the worst ratio with
its input and step, and that the output theorems (no per_event mark) are left out. Run by ctest
with DRLAB (the drlab binary) and DRLAB_SOURCE_DIR in the environment.
"""
import json
import os
import subprocess
import sys
import tempfile
import unittest

SOURCE = os.environ.get("DRLAB_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
DRLAB = os.environ.get("DRLAB", os.path.join(SOURCE, "build", "drlab"))
SCRIPT = os.path.join(SOURCE, "experiments", "events_table.py")


def run(*args):
    subprocess.run([DRLAB, *args], check=True, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)


class EventsTable(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        d = cls.tmp.name
        runs = []
        for family in ("fan", "ping-pong"):
            poly = os.path.join(d, family + ".poly")
            run("generate", family, "--out", poly)
            for engine, angle in (("ruppert-shells", "20.7"), ("adaptive", "26.45")):
                out = os.path.join(d, family, engine)
                run("mesh", poly, "--engine", engine, "--events", "--min-angle", angle, "--max-steiner", "3000",
                    "--out", out)
                # --theorems all: the output theorems too, which the table must leave out.
                subprocess.run([DRLAB, "verify", os.path.join(out, "domain.poly"), os.path.join(out, "mesh"),
                                "--events", os.path.join(out, "events.jsonl"), "--theorems", "all",
                                "--out", os.path.join(out, "verify.json")],
                               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)  # exit 1 allowed
                runs.append({"input": poly, "engine": engine, "status": "?", "dir": out})
        cls.summary = os.path.join(d, "summary.json")
        with open(cls.summary, "w") as f:
            json.dump({"schema": "drlab.main-summary/1", "context": {"test": True}, "runs": runs}, f)
        cls.runs = runs
        out_json = os.path.join(d, "events.json")
        p = subprocess.run([sys.executable, SCRIPT, cls.summary, "--json", out_json], check=True,
                           capture_output=True, text=True)
        cls.markdown = p.stdout
        with open(out_json) as f:
            cls.table = json.load(f)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def reports(self, engine):
        for r in self.runs:
            if r["engine"] == engine:
                with open(os.path.join(r["dir"], "verify.json")) as f:
                    yield os.path.splitext(os.path.basename(r["input"]))[0], json.load(f)

    def test_envelope(self):
        self.assertEqual(self.table["schema"], "drlab.events-table/1")
        self.assertEqual(self.table["context"], {"test": True})
        self.assertEqual(sorted(self.table["engines"]), ["adaptive", "ruppert-shells"])

    def test_every_case_sums_the_reports(self):
        for engine, rows in self.table["engines"].items():
            for row in rows:
                events = violations = applicable = total = 0
                worst, worst_input = None, None
                for name, rep in self.reports(engine):
                    c = next(c for c in rep["checks"] if c["name"] == row["check"])
                    self.assertTrue(c["details"].get("per_event"))
                    total += 1
                    if not c["details"]["applicable"]:
                        continue
                    applicable += 1
                    if "cases" not in c["details"]:
                        events += c["details"]["events_checked"]
                        continue
                    case = next(k for k in c["details"]["cases"] if k["case"] == row["case"])
                    events += case["events"]
                    violations += case["violations"]
                    if case["worst_ratio"] is not None and (worst is None or case["worst_ratio"] > worst):
                        worst, worst_input = case["worst_ratio"], name
                with self.subTest(engine=engine, check=row["check"], case=row["case"]):
                    self.assertEqual(row["inputs_total"], total)
                    self.assertEqual(row["inputs_applicable"], applicable)
                    self.assertEqual(row["events"], events)
                    self.assertEqual(row["violations"], violations)
                    self.assertEqual(row["worst_ratio"], worst)
                    self.assertEqual(row["worst_input"], worst_input)

    def test_something_was_measured(self):
        # ruppert-shells on the fan runs circumcenter sequences: Lemma 5.3.3 has events and a ratio.
        rows = [r for r in self.table["engines"]["ruppert-shells"] if r["check"] == "lemma-5.3.3"]
        self.assertTrue(rows)
        self.assertGreater(sum(r["events"] for r in rows), 0)
        self.assertTrue(any(r["worst_ratio"] is not None and 0 < r["worst_ratio"] < 1 for r in rows))

    def test_output_theorems_are_left_out(self):
        for rows in self.table["engines"].values():
            for r in rows:
                self.assertNotIn(r["check"], ("corollary-5.5.4", "lemma-5.5.3", "corollary-2.5.7"))

    def test_not_applicable_reasons_name_the_inputs(self):
        rows = [r for r in self.table["engines"]["ruppert-shells"] if r["check"] == "lemma-5.4.3"]
        self.assertEqual(len(rows), 1)
        self.assertEqual(rows[0]["inputs_applicable"], 0)
        self.assertEqual(sorted(sum(rows[0]["not_applicable"].values(), [])), ["fan", "ping-pong"])

    def test_markdown_has_a_row_per_case(self):
        for engine, rows in self.table["engines"].items():
            self.assertIn(f"## {engine}", self.markdown)
        n = sum(len(rows) for rows in self.table["engines"].values())
        # One header row per engine ("| theorem | ..."; the separator is "|---|") and one row per case.
        self.assertEqual(self.markdown.count("\n| "), n + len(self.table["engines"]))

    def test_rejects_another_schema(self):
        bad = os.path.join(self.tmp.name, "bad.json")
        with open(bad, "w") as f:
            json.dump({"schema": "something/1", "runs": []}, f)
        p = subprocess.run([sys.executable, SCRIPT, bad], capture_output=True, text=True)
        self.assertNotEqual(p.returncode, 0)
        self.assertIn("drlab.main-summary/1", p.stderr)


if __name__ == "__main__":
    unittest.main()
