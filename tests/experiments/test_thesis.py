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


def write_suite(root, cases, summary_schema="drlab.suite-summary/1", bisections=None, inputs=None, files=None):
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
        if inputs and i in inputs:  # the generator's record beside it, as drlab generate writes it
            with open(os.path.join(root, "cases", c["id"], "input.json"), "w") as f:
                json.dump(inputs[i], f)
        for name, content in ((files or {}).get(i) or {}).items():  # verify.json, as the runner writes it
            with open(os.path.join(root, "cases", c["id"], name), "w") as f:
                json.dump(content, f)
        rows.append({"id": c["id"], "index": i})
    with open(os.path.join(root, "summary.json"), "w") as f:
        json.dump({"schema": summary_schema, "context": {}, "suite": {"name": "t"}, "cases": rows,
                   "runner": {"overhead_fraction": 0.01}, "bisections": bisections or []}, f)


def fan_case(n, worst):
    return {"study": "figure-22-fan", "input": {"generator": "fan", "params": {"n": n}, "seed": 0}, "engine": "adaptive",
            "metrics": {"checks": {"lemma-5.4.3": {"measured": {"empirical_constant": worst, "events": 10}}}}}


def quality_case(mn, mx):
    return {"study": "figure-1-quality", "input": {"generator": "lake", "params": {}, "seed": 0},
            "engine": "adaptive-shells", "options": {"min_angle": 26.45},
            "metrics": {"angles_deg": {"min": mn, "max": mx}, "guarantee": {"max_angle_deg": 137.06}}}


def recursion_probe(kappa, outcome, min_angle):
    return {"study": "recursion-1-bisect", "input": {"generator": "recursion-1", "params": {"s0_midpoint": False},
                                                     "seed": 0},
            "engine": "ruppert", "options": {"min_angle": kappa}, "outcome": outcome,
            "metrics": {"angles_deg": {"min": min_angle, "max": 140}}}


def recursion_bisection(lo, hi):
    return {"study": "recursion-1-bisect", "input": {"generator": "recursion-1", "params": {"s0_midpoint": False}},
            "engine": "ruppert", "options": {}, "option": "min_angle", "status": "bracketed", "terminating": lo,
            "failing": hi, "probes": [{"value": lo, "id": "%016x" % 0, "outcome": "ok"},
                                      {"value": hi, "id": "%016x" % 1, "outcome": "precision-floor"}]}


def augment_case(augmenter, gamma_lower, exceeding):
    """A figures-16-18 case of `augmenter` on the L-shape, with the verify.json whose theorem-4.2.2 check
    decided Claim 4.2.3's (3 + sqrt 13)/2 against `exceeding` pieces."""
    case = {"study": "figures-16-18-augmenters", "input": {"file": "../examples/l-shape.poly"}, "engine": "cdt",
            "options": {"augment": augmenter},
            "metrics": {"counts": {"input_points": 6, "output_vertices": 18},
                        "checks": {"theorem-4.2.2": {"applicable": True, "passed": True, "ratio": 0.131}}}}
    gamma = {"gamma_lower": gamma_lower, "gamma_upper": gamma_lower + 0.07,
             "witness_lower": {"from": [1.4343, 1.0], "to": [1.5657, 1.0], "input_segment": 3},
             "claim_4_2_3": {"gamma": 3.302775637731995, "pieces_exceeding": exceeding, "pieces_undecided": 0,
                             "holds": exceeding == 0}}
    report = {"schema": "drlab.verify/2", "checks": [{"name": "theorem-4.2.2", "details": {"gamma": gamma}}]}
    return case, report


def claims(root, curves=False):
    # The constants' curves (about 220 runs of drlab constants) only where a test reads them: the
    # verdict tests' hand-made suites have no such studies.
    subprocess.run([sys.executable, SCRIPT, root, "--drlab", DRLAB] + ([] if curves else ["--no-curves"]), check=True,
                   stdout=subprocess.DEVNULL)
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

    def test_recursion_1_threshold_is_the_bisections_bracket_beside_the_closed_form(self):
        # |S6| = 0.126, |S0| = 1: the closed form arctan(0.126) = 7.1814 degrees, computed from the
        # generator's lengths; a bracket around it agrees with it and differs from the thesis's 6.72.
        lengths = {"properties": {"lengths": [1.0, 0.7081, 0.501, 0.3546, 0.251, 0.1778, 0.126]}}
        with tempfile.TemporaryDirectory() as d:
            write_suite(d, [recursion_probe(7.177, "ok", 7.1814), recursion_probe(7.182, "precision-floor", 5.0)],
                        bisections=[recursion_bisection(7.177, 7.182)], inputs={0: lengths})
            c = claims(d)["recursion-1-threshold-plain"]
            self.assertEqual(c["verdict"], "differs", c)
            self.assertIn("7.1814", c["ours"])
            self.assertTrue(c["evidence"]["closed_form_in_bracket"])
            self.assertAlmostEqual(c["evidence"]["closed_form_deg"], 7.18142, places=4)
        with tempfile.TemporaryDirectory() as d:  # a bracket about 6.72 reproduces the thesis
            write_suite(d, [recursion_probe(6.718, "ok", 6.72), recursion_probe(6.722, "precision-floor", 5.0)],
                        bisections=[recursion_bisection(6.718, 6.722)], inputs={0: lengths})
            c = claims(d)["recursion-1-threshold-plain"]
            self.assertEqual(c["verdict"], "reproduced", c)
            self.assertFalse(c["evidence"]["closed_form_in_bracket"])

    def test_claim_4_2_3_differs_where_the_verifier_found_its_gamma_exceeded(self):
        # The verifier's exact decision (pieces above (3 + sqrt 13)/2) decides the row, not a
        # rounded gamma; the explanation names the proof's wrong step and the corrected gamma.
        with tempfile.TemporaryDirectory() as d:
            (c1, v1), (c2, v2) = augment_case("fsa-all", 4.302776, 2), augment_case("fsa", 2.5, 0)
            write_suite(d, [c1, c2], files={0: {"verify.json": v1}, 1: {"verify.json": v2}})
            c = claims(d)["claim-4.2.3"]
            self.assertEqual(c["verdict"], "differs", c)
            self.assertIn("4.302776", c["ours"])
            self.assertIn("1 of 2", c["ours"])
            self.assertIn("l-shape.poly", c["ours"])
            self.assertIn("|x − a| ∨ |x − b| ≤ 2|a − b|/(1 + √13)", c["explanation"])
            self.assertIn("(5 + √13)/2", c["explanation"])
            self.assertAlmostEqual(c["evidence"]["corrected_gamma"], (5 + 13 ** 0.5) / 2, places=12)
        with tempfile.TemporaryDirectory() as d:
            c1, v1 = augment_case("fsa-all", 3.2, 0)
            write_suite(d, [c1], files={0: {"verify.json": v1}})
            self.assertEqual(claims(d)["claim-4.2.3"]["verdict"], "reproduced")

    def test_figure_26_is_decided_by_the_verifiers_exact_verdicts_not_the_double_margin(self):
        # A run whose double minimum angle reads 8.9e-14 degrees below the bound but whose exact check
        # holds reproduces; one the verifier FAILS differs, whatever its margin reads; n/a runs are
        # counted apart by the hypothesis they name.
        def case(i, margin, verdict, unmet=None):
            alpha = 14.910772
            c = {"study": "figure-26-corpus", "input": {"generator": "small-angle-fan", "params": {}, "seed": i},
                 "engine": "adaptive", "options": {"min_angle": 26.45, "augment": "bra-all"},
                 "metrics": {"angles_deg": {"min": alpha + margin, "max": 120},
                             "guarantee": {"theta_star_deg": 16.061884610268628}}}
            chk = {"name": "corollary-5.6.1-angles", "verdict": verdict, "details": {}}
            if unmet:
                chk["unmet"] = {"hypothesis": unmet}
            return c, {"schema": "drlab.verify/2", "checks": [chk]}
        with tempfile.TemporaryDirectory() as d:
            (c1, v1), (c2, v2) = case(1, -8.9e-14, "holds"), case(2, 0.5, "n/a", "input assumption")
            write_suite(d, [c1, c2], files={0: {"verify.json": v1}, 1: {"verify.json": v2}})
            row = claims(d)["figure-26-bound"]
            self.assertEqual(row["verdict"], "reproduced", row)
            self.assertIn("1 hold, 0 FAILS", row["ours"])
            self.assertIn("input assumption x1", row["ours"])
        with tempfile.TemporaryDirectory() as d:
            (c1, v1), (c2, v2) = case(1, 0.5, "holds"), case(2, 1e-3, "FAILS")
            write_suite(d, [c1, c2], files={0: {"verify.json": v1}, 1: {"verify.json": v2}})
            self.assertEqual(claims(d)["figure-26-bound"]["verdict"], "differs")
        with tempfile.TemporaryDirectory() as d:  # nothing decided: no claim of reproduction
            c1, v1 = case(1, 0.5, "n/a", "engine")
            write_suite(d, [c1], files={0: {"verify.json": v1}})
            self.assertEqual(claims(d)["figure-26-bound"]["verdict"], "differs")

    def test_the_stated_constants_are_ours_from_drlab_constants_rounded_to_the_thesis_digits(self):
        sys.path.insert(0, os.path.join(SOURCE, "experiments"))
        import thesis
        self.assertTrue(thesis.within_quoted_digits(1.067e6, "1.1e6"))
        self.assertFalse(thesis.within_quoted_digits(1.16e6, "1.1e6"))
        self.assertTrue(thesis.within_quoted_digits(137.0586, "137.1"))
        self.assertFalse(thesis.within_quoted_digits(137.0, "137.1"))
        rows = thesis.Claims()
        figs = {}
        thesis.stated_constants([], figs, rows, DRLAB)
        ids = {r["id"]: r for r in rows.rows}
        for cid in ("constant-kappa-hat", "constant-largest-angle", "constant-theta-star-adaptive",
                    "constant-kappa-rho-8", "constant-eta", "constant-ruppert-zeta-mitchell", "constant-whirl-tradeoff"):
            self.assertIn(cid, ids)
        # Ours are drlab constants' values: kappa-hat is arcsin 2^(-7/6), the largest angle arccos(1 - sqrt 3).
        got = {r["id"]: r["ours"] for r in figs["stated-constants"]["rows"]}
        import math
        self.assertAlmostEqual(got["constant-kappa-hat"], math.degrees(math.asin(2 ** (-7 / 6))), places=10)
        self.assertAlmostEqual(got["constant-largest-angle"], math.degrees(math.acos(1 - math.sqrt(3))), places=10)
        self.assertLess(got["constant-eta"], 14)
        for r in rows.rows:
            self.assertEqual(r["verdict"], "reproduced" if figs["stated-constants"]["rows"][
                [x["id"] for x in figs["stated-constants"]["rows"]].index(r["id"])]["reproduced"] else "differs")

    def test_the_exact_studies_units_are_the_generators_own(self):
        # experiments/thesis.json's exact-* studies pass --shell-unit / --augment-unit as a number:
        # it must be the pythagorean-fans input's own properties.shell_unit at the studies' params,
        # else the "exact" runs would round (docs/exact-inputs.md).
        with open(os.path.join(SOURCE, "experiments", "thesis.json")) as f:
            studies = [s for s in json.load(f)["studies"] if s["name"].startswith("exact-")]
        self.assertGreaterEqual(len(studies), 5)
        checked = 0
        for s in studies:
            for key in ("shell_unit", "augment_unit"):
                if key not in s.get("options", {}):
                    continue
                for inp in s["inputs"] + s.get("quick", {}).get("inputs", []):
                    self.assertEqual(inp["generator"], "pythagorean-fans")
                    with tempfile.TemporaryDirectory() as d:
                        cmd = [DRLAB, "generate", "pythagorean-fans", "--seed", "1", "--out", os.path.join(d, "p.poly")]
                        for k, v in (inp.get("params") or {}).items():
                            cmd += ["--set", "%s=%s" % (k, json.dumps(v))]
                        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
                        with open(os.path.join(d, "p.json")) as f:
                            unit = json.load(f)["properties"]["shell_unit"]
                    self.assertEqual(s["options"][key], unit, (s["name"], inp))
                    checked += 1
        self.assertGreater(checked, 0)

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
            # Lake Superior's own data where the shared data is (CI has it): the superior-* studies.
            superior = os.path.join(SOURCE, "..", "shared", "data", "superior.poly")
            defines = ["--define", "SUPERIOR=" + os.path.abspath(superior)] if os.path.exists(superior) else []
            subprocess.run([DRLAB, "suite", os.path.join(SOURCE, "experiments", "thesis.json"), "--quick", "--out", out,
                            "--quiet"] + defines, check=True)
            c = claims(out, curves=True)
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
            # Figure 7's threshold by bisection: each search bracketed to its tolerance, the
            # closed form of the deciding triangle inside the bracket.
            for b in summary["bisections"]:
                self.assertEqual(b["status"], "bracketed", b)
                self.assertLessEqual(b["failing"] - b["terminating"], b["tolerance"])
            for tag in ("plain", "s0"):
                self.assertTrue(c["recursion-1-threshold-%s" % tag]["evidence"]["closed_form_in_bracket"])
            # Figures 27, 36: every measured |P'|/|P''| bound is below its zeta; Figure 33's least value.
            for key in ("figures-27-28", "figures-36-37"):
                runs = figs["figures"][key]["runs"]
                self.assertTrue(runs, key)
                self.assertTrue(all(r["ratio_upper"] < r["zeta"] for r in runs))
            self.assertEqual(c["figure-33-minimum"]["verdict"], "reproduced")
            # Claim 4.2.3 is refuted by Algorithm 4 on the L-shape, from the verifier's report.
            self.assertEqual(c["claim-4.2.3"]["verdict"], "differs", c["claim-4.2.3"])
            self.assertIn("l-shape.poly", c["claim-4.2.3"]["ours"])
            # The empirical tables: each bracket of the largest terminating kappa is the bisection's.
            with open(os.path.join(out, "tables.md")) as f:
                tables = f.read()
            for b in summary["bisections"]:
                if b["study"] == "kappa-bisect" and b["status"] == "bracketed":
                    self.assertIn("[%.2f, %.2f)" % (b["terminating"], b["failing"]), tables)
            lake = figs["figures"]["lake-superior"]
            if not defines:
                self.assertTrue(lake["skipped_studies"])
                self.assertFalse(lake["runs"])
                return
            # Figure 30's counts on the real lake are the superior cases' own vertex counts.
            counts = {(r["study"], r["box"]): r["vertices"] for r in lake["runs"]}
            for name in ("superior-figure-30-shells", "superior-figure-30-algorithm-2"):
                ours = c[name + "-count"]["ours"]
                self.assertIn("%d (M = 0.02)" % counts[(name + "-omega", 0.02)], ours)
                self.assertIn("lake only: %d" % counts[(name, None)], ours)
            # The coastline has 518 vertices; its CDT in the rectangle, the thesis's "522 vertices".
            for r in lake["runs"]:
                self.assertEqual(r["input_vertices"], 518, r)
                if r["engine"] == "cdt":
                    self.assertEqual(r["vertices"], 522 if r["box"] is not None else 518, r)


if __name__ == "__main__":
    unittest.main()
