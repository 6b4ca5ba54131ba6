#!/usr/bin/python3
"""experiments/tightness.py (issue 23, requirement 3): the tightness table from the searches'
summaries and the corpus's worst ratios, on a hand-made suite directory and a stand-in for drlab
that writes each search's summary as a search would; then plots/tightness.py's figure content and
experiments/thesis.py's claims from the findings (a constant within 10 %, a violation, a bound
loose by more than 10^3).
"""
import json
import os
import subprocess
import sys
import tempfile
import unittest

SOURCE = os.environ.get("DRLAB_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
SCRIPT = os.path.join(SOURCE, "experiments", "tightness.py")
PLOT = os.path.join(SOURCE, "plots", "tightness.py")

# What the stand-in's search finds, per check: (best ratio, violations, thesis constant).
FOUND = {"lemma-3.3.6": (0.95, 0, 1.0), "lemma-3.2.5": (0.995, 0, 1.0), "lemma-5.4.3": (0.0005, 0, 122.4), "theorem-5.4.4": (0.2, 0, 200.0),
         "lemma-5.3.3": (1.2, 3, 1.0)}

FAKE_DRLAB = r'''#!/usr/bin/python3
import json, os, sys
found = json.loads(%r)
cfg, out = sys.argv[2], sys.argv[sys.argv.index("--out") + 1]
check = json.load(open(cfg))["objective"]["check"]
best, violations, constant = found[check]
os.makedirs(os.path.join(out, "cases", "c1"), exist_ok=True)
json.dump({"checks": [{"name": check, "worst": {"ratio": best, "thesis_constant": constant}}]},
          open(os.path.join(out, "cases", "c1", "verify.json"), "w"))
json.dump({"schema": "drlab.search-summary/1", "evaluations": 10, "infeasible": 1, "violations": violations,
           "best": {"value": best, "case": "c1", "parameters": {"params.angle_min": 7.5}},
           "violation": {"poly": "violation.poly"} if violations else None},
          open(os.path.join(out, "summary.json"), "w"))
sys.exit(1 if violations else 0)
'''


class Tightness(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        root = self.tmp.name
        self.suite = os.path.join(root, "suite")
        os.makedirs(self.suite)
        # The corpus: each case's metrics.checks (the scalars of every check's worst case); a check
        # that does not apply there (n/a) is not part of the corpus's worst, whatever its ratio.
        cases = {"a": {"lemma-3.3.6": (True, 0.4), "lemma-5.4.3": (True, 0.001), "theorem-5.4.4": (False, 0.9)},
                 "b": {"lemma-3.3.6": (True, 0.5), "theorem-5.4.4": (True, 0.05)}}
        for cid, checks in cases.items():
            os.makedirs(os.path.join(self.suite, "cases", cid))
            with open(os.path.join(self.suite, "cases", cid, "case.json"), "w") as f:
                json.dump({"id": cid, "study": "s", "metrics": {"checks": {
                    name: {"applicable": a, "ratio": r} for name, (a, r) in checks.items()}}}, f)
        self.drlab = os.path.join(root, "drlab")
        with open(self.drlab, "w") as f:
            f.write(FAKE_DRLAB % json.dumps(FOUND))
        os.chmod(self.drlab, 0o755)
        self.config = os.path.join(root, "tightness.json")
        searches = [{"check": c, "space": "fans", "engine": "adaptive"} for c in FOUND]
        with open(self.config, "w") as f:
            json.dump({"schema": "drlab.tightness-study/1", "name": "t",
                       "optimiser": {"seed": 1, "global": {"method": "crs2", "runs": 1, "max_evaluations": 10}},
                       "spaces": {"fans": {"generator": "pythagorean-fans", "params": {"angle_min": {"low": 2, "high": 30}}}},
                       "searches": searches}, f)
        r = subprocess.run([sys.executable, SCRIPT, self.suite, "--drlab", self.drlab, "--config", self.config],
                           capture_output=True, text=True)
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(os.path.join(self.suite, "tightness", "tightness.json")) as f:
            self.t = json.load(f)
        self.rows = {r["check"]: r for r in self.t["rows"]}

    def tearDown(self):
        self.tmp.cleanup()

    def test_each_row_has_the_constant_the_corpus_worst_and_the_search_best(self):
        self.assertEqual(self.t["schema"], "drlab.tightness/1")
        self.assertEqual(self.t["corpus"]["cases"], 2)
        self.assertEqual(self.rows["theorem-5.4.4"]["corpus_worst"], 0.05)  # case a's 0.9 is n/a there
        r = self.rows["lemma-3.3.6"]
        self.assertEqual(r["corpus_worst"], 0.5)  # the largest over the suite's rows
        self.assertEqual(r["corpus_case"]["case"], "b")
        self.assertEqual(r["search_best"], 0.95)
        self.assertAlmostEqual(r["factor"], 1.9)
        self.assertEqual(r["thesis_constant"], 1.0)
        self.assertIsNone(self.rows["lemma-5.3.3"]["corpus_worst"])  # not in the corpus: no factor
        self.assertIsNone(self.rows["lemma-5.3.3"]["factor"])
        self.assertAlmostEqual(self.rows["theorem-5.4.4"]["factor"], 4.0)
        # The search's configuration: the check's worst ratio, maximised, over the named space.
        with open(os.path.join(self.suite, "tightness", "lemma-5.4.3", "search.json")) as f:
            cfg = json.load(f)
        self.assertEqual(cfg["schema"], "drlab.search-config/1")
        self.assertEqual(cfg["objective"], {"check": "lemma-5.4.3", "value": "/worst/ratio", "goal": "maximise"})
        self.assertEqual(cfg["input"]["generator"], "pythagorean-fans")

    def test_findings_are_classified(self):
        self.assertEqual(self.rows["lemma-3.3.6"]["finding"], "tight (within 10 %)")
        self.assertEqual(self.rows["lemma-5.4.3"]["finding"], "loose (> 10^3)")
        self.assertEqual(self.rows["theorem-5.4.4"]["finding"], "between")
        self.assertEqual(self.rows["lemma-5.3.3"]["finding"], "violation")
        self.assertEqual(self.rows["lemma-3.2.5"]["finding"], "attained (within 1 %)")
        with open(os.path.join(self.suite, "tightness.md")) as f:
            md = f.read()
        self.assertIn("| `lemma-3.3.6` | 1 | 0.5 | 0.95 | 1.9 | 10 (1) | tight (within 10 %) |", md)
        self.assertIn("On 1 of 5 checks the search's best is at least twice the corpus's worst (`theorem-5.4.4`); on 2 the "
                      "supremum is attained, the ratio within 1 % of the constant (`lemma-3.2.5`, `lemma-5.3.3`).", md)

    def test_the_figure_draws_both_series_against_the_constant(self):
        out = os.path.join(self.tmp.name, "fig")
        r = subprocess.run(["/usr/bin/python3", PLOT, os.path.join(self.suite, "tightness", "tightness.json"), "--out",
                            out, "--summary-json", out + ".json"], capture_output=True, text=True)
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(out + ".json") as f:
            ax = json.load(f)["axes"][0]
        self.assertEqual(ax["yscale"], "log")
        series = {s["label"]: s for s in ax["series"]}
        self.assertEqual(series["drlab search's best"]["y"], [0.95, 0.995, 0.0005, 0.2, 1.2])
        self.assertEqual(series["thesis suite's worst (corpus)"]["y"], [0.5, 0.001, 0.05])
        self.assertEqual(series["the thesis's constant (ratio 1)"]["y"], [1.0, 1.0])

    def test_the_claims_table_takes_the_findings_with_their_inputs(self):
        sys.path.insert(0, os.path.join(SOURCE, "experiments"))
        import thesis
        claims = thesis.Claims()
        thesis.tightness_findings(self.suite, claims)
        by = {c["id"]: c for c in claims.rows}
        self.assertEqual(sorted(by), ["tightness-lemma-3.2.5", "tightness-lemma-3.3.6", "tightness-lemma-5.3.3",
                                      "tightness-lemma-5.4.3"])
        self.assertEqual(by["tightness-lemma-5.3.3"]["verdict"], "differs")  # a violation
        self.assertEqual(by["tightness-lemma-3.3.6"]["verdict"], "reproduced")
        self.assertIn(os.path.join("tightness", "lemma-5.4.3", "best.poly"), by["tightness-lemma-5.4.3"]["ours"])
        self.assertIn("loose by more than 10^3", by["tightness-lemma-5.4.3"]["explanation"])


if __name__ == "__main__":
    unittest.main()
