#!/usr/bin/python3
"""experiments/thesis.py (issue #13, requirements 3 and 4): the figure data and the claims table
are computed from the suite's JSON. On hand-made suite directories, a claim's verdict follows the
data (a fan whose worst ratio grows linearly reproduces Figure 22's claim, a flat one does not;
a quality mesh's angles decide Figure 1's), an unknown schema is refused with exit 2 and unknown
fields are ignored. On the real thesis suite (--quick), every claim has a verdict and the numbers
in it are the cases' own. Run by ctest with DRLAB and DRLAB_SOURCE_DIR in the environment.
"""
import json
import os
import subprocess
import sys
import tempfile
import unittest

SOURCE = os.environ.get("DRLAB_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
DRLAB = os.environ.get("DRLAB", os.path.join(SOURCE, "build", "drlab"))
SCRIPT = os.path.join(SOURCE, "experiments", "thesis.py")


def write_suite(root, cases, summary_schema="drlab.suite-summary/1"):
    os.makedirs(os.path.join(root, "cases"), exist_ok=True)
    rows = []
    for i, c in enumerate(cases):
        c = dict(c, schema="drlab.suite-case/1", id="%016x" % i, index=i, unknown_field={"ignored": True})
        c.setdefault("options", {})
        c.setdefault("outcome", "ok")
        c.setdefault("runner", {"case_wall_s": 1.0, "overhead_s": 0.01})
        os.makedirs(os.path.join(root, "cases", c["id"]), exist_ok=True)
        with open(os.path.join(root, "cases", c["id"], "case.json"), "w") as f:
            json.dump(c, f)
        rows.append({"id": c["id"], "index": i})
    with open(os.path.join(root, "summary.json"), "w") as f:
        json.dump({"schema": summary_schema, "context": {}, "suite": {"name": "t"}, "cases": rows,
                   "runner": {"overhead_fraction": 0.01}}, f)


def fan_case(n, worst):
    return {"study": "figure-22-fan", "input": {"generator": "fan", "params": {"n": n}, "seed": 0}, "engine": "adaptive",
            "metrics": {"checks": {"lemma-5.4.3": {"measured": {"empirical_constant": worst, "events": 10}}}}}


def quality_case(mn, mx):
    return {"study": "figure-1-quality", "input": {"generator": "lake", "params": {}, "seed": 0},
            "engine": "adaptive-shells", "options": {"min_angle": 26.45},
            "metrics": {"angles_deg": {"min": mn, "max": mx}, "guarantee": {"max_angle_deg": 137.06}}}


def claims(root):
    subprocess.run([sys.executable, SCRIPT, root], check=True, stdout=subprocess.DEVNULL)
    with open(os.path.join(root, "claims.json")) as f:
        j = json.load(f)
    assert j["schema"] == "drlab.thesis-claims/1"
    return {c["id"]: c for c in j["claims"]}


class Verdicts(unittest.TestCase):
    def test_figure_22_follows_the_measured_growth(self):
        with tempfile.TemporaryDirectory() as d:
            write_suite(d, [fan_case(n, 0.25 * n + 3) for n in (16, 32, 64, 128, 256)])
            c = claims(d)["figure-22-growth"]
            self.assertEqual(c["verdict"], "reproduced", c)
            self.assertIn("67.0", c["ours"])  # 0.25 * 256 + 3, read from the case
        with tempfile.TemporaryDirectory() as d:
            write_suite(d, [fan_case(n, 11.0) for n in (16, 32, 64, 128, 256)])
            self.assertEqual(claims(d)["figure-22-growth"]["verdict"], "differs")

    def test_figure_1_quality_follows_the_angles(self):
        with tempfile.TemporaryDirectory() as d:
            write_suite(d, [quality_case(14.5, 124.0)])
            self.assertEqual(claims(d)["figure-1-quality-angles"]["verdict"], "reproduced")
        with tempfile.TemporaryDirectory() as d:
            write_suite(d, [quality_case(14.5, 125.4)])
            c = claims(d)["figure-1-quality-angles"]
            self.assertEqual(c["verdict"], "differs")
            self.assertIn("125.40° is not below 125°", c["explanation"])

    def test_an_unknown_schema_is_refused(self):
        with tempfile.TemporaryDirectory() as d:
            write_suite(d, [quality_case(14.5, 124.0)], summary_schema="drlab.suite-summary/99")
            r = subprocess.run([sys.executable, SCRIPT, d], capture_output=True, text=True)
            self.assertEqual(r.returncode, 2)
            self.assertIn("drlab.suite-summary/99", r.stderr)
            self.assertFalse(os.path.exists(os.path.join(d, "claims.json")))


class ThesisSuite(unittest.TestCase):
    def test_the_quick_suite_gives_every_claim_a_verdict_from_its_cases(self):
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "thesis")
            subprocess.run([DRLAB, "suite", os.path.join(SOURCE, "experiments", "thesis.json"), "--quick", "--out", out,
                            "--quiet"], check=True)
            c = claims(out)
            self.assertGreater(len(c), 20)
            for claim in c.values():
                self.assertIn(claim["verdict"], ("reproduced", "differs"))
                self.assertTrue(claim["thesis"] and claim["ours"] and claim["where"] and claim["explanation"], claim)
            with open(os.path.join(out, "summary.json")) as f:
                summary = json.load(f)
            self.assertTrue(summary["suite"]["quick"])
            # Figure 30's counts are the two cases' vertex counts.
            by_study = {}
            for row in summary["cases"]:
                by_study.setdefault(row["study"], []).append(row)
            va = by_study["figure-30-algorithm-2"][0]["vertices"]
            vs = by_study["figure-30-shells"][0]["vertices"]
            self.assertTrue(c["figure-30-counts"]["ours"].startswith("%d / %d" % (va, vs)), c["figure-30-counts"])
            with open(os.path.join(out, "figures.json")) as f:
                figs = json.load(f)
            self.assertEqual(figs["schema"], "drlab.thesis-figures/1")
            fan = figs["figures"]["figure-22"]["runs"]
            self.assertEqual([r["n"] for r in fan], [16, 32, 64])
            self.assertTrue(all(r["worst_lfs_over_r"] > 1 for r in fan))
            self.assertLess(figs["figures"]["runner-overhead"]["aggregate_fraction"], 1)


if __name__ == "__main__":
    unittest.main()
