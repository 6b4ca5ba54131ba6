#!/usr/bin/python3
"""experiments/coverage.py (issue 22, requirement 3): the coverage table is computed from the
verify reports alone. On hand-made main-job and suite directories: a holds over no event is
vacuous, never coverage; n/a and measured runs are counted by the hypothesis they name; events
are summed over decided runs; the worst ratio is the largest; a check meets its target only with
20 decided runs (and 10,000 events for a grading check), and a FAILS run counts as decided.
"""
import json
import os
import subprocess
import sys
import tempfile
import unittest

SOURCE = os.environ.get("DRLAB_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
SCRIPT = os.path.join(SOURCE, "experiments", "coverage.py")


def per_event(name, verdict, events, worst=None, unmet=None):
    c = {"name": name, "verdict": verdict, "what": name,
         "details": {"per_event": True, "events_checked": events,
                     "cases": [{"case": "x", "claim": "x", "events": events, "violations": 0, "worst_ratio": worst}]}}
    if unmet:
        c["unmet"] = {"hypothesis": unmet, "requires": "a requirement"}
    return c


def write_main(root, reports):
    runs = []
    for i, (engine, checks) in enumerate(reports):
        d = os.path.join(root, "run%d" % i)
        os.makedirs(d)
        with open(os.path.join(d, "verify.json"), "w") as f:
            json.dump({"schema": "drlab.verify/2", "checks": checks}, f)
        runs.append({"input": "x.poly", "engine": engine, "dir": d})
    path = os.path.join(root, "summary.json")
    with open(path, "w") as f:
        json.dump({"schema": "drlab.main-summary/1", "runs": runs}, f)
    return path


def coverage(args):
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "c.json")
        subprocess.run([sys.executable, SCRIPT] + args + ["--json", out], check=True, stdout=subprocess.DEVNULL)
        return json.load(open(out))


class Coverage(unittest.TestCase):
    def test_counts_follow_the_reports(self):
        with tempfile.TemporaryDirectory() as d:
            reports = [("adaptive", [per_event("lemma-5.4.3", "holds", 600, 0.25)]) for _ in range(19)]
            reports.append(("adaptive", [per_event("lemma-5.4.3", "FAILS", 500, 1.5)]))
            reports.append(("adaptive", [per_event("lemma-5.4.3", "holds", 0)]))  # vacuous
            reports.append(("miller", [per_event("lemma-5.4.3", "n/a", 0, unmet="engine")]))
            reports.append(("adaptive", [per_event("lemma-5.4.3", "measured", 7, unmet="Assumption 5.4.1")]))
            j = coverage(["--main", write_main(d, reports)])
        rows = {(r["check"], r["engine"]): r for r in j["rows"]}
        a = rows[("lemma-5.4.3", "adaptive")]
        self.assertEqual((a["runs"], a["holds"], a["fails"], a["vacuous"]), (22, 19, 1, 1))
        self.assertEqual(a["events_or_items_decided"], 19 * 600 + 500)
        self.assertEqual(a["worst_ratio"], 1.5)
        self.assertEqual(a["measured"], {"Assumption 5.4.1: a requirement": 1})
        self.assertEqual(rows[("lemma-5.4.3", "miller")]["not_applicable"], {"engine: a requirement": 1})
        check = {c["check"]: c for c in j["checks"]}["lemma-5.4.3"]
        self.assertEqual(check["decided_runs"], 20)
        self.assertTrue(check["meets_target"])  # 20 runs, 11,900 events

    def test_a_target_is_missed_by_one_run_or_too_few_events(self):
        with tempfile.TemporaryDirectory() as d:
            j = coverage(["--main", write_main(d, [("ruppert", [per_event("lemma-2.5.4", "holds", 1000)])
                                                   for _ in range(19)])])
        self.assertFalse({c["check"]: c for c in j["checks"]}["lemma-2.5.4"]["meets_target"])
        with tempfile.TemporaryDirectory() as d:
            j = coverage(["--main", write_main(d, [("ruppert", [per_event("lemma-2.5.4", "holds", 499)])
                                                   for _ in range(20)])])
        c = {c["check"]: c for c in j["checks"]}["lemma-2.5.4"]
        self.assertEqual(c["amount"], 9980)
        self.assertFalse(c["meets_target"])

    def test_suite_cases_are_read_with_their_engine_and_augmenter(self):
        with tempfile.TemporaryDirectory() as d:
            case = os.path.join(d, "cases", "0000")
            os.makedirs(case)
            with open(os.path.join(case, "case.json"), "w") as f:
                json.dump({"engine": "adaptive", "options": {"augment": "bra-all"}}, f)
            with open(os.path.join(case, "verify.json"), "w") as f:
                json.dump({"checks": [{"name": "corollary-5.6.1-angles", "verdict": "holds",
                                       "details": {"items": 36}, "worst": {"min_angle_deg": 20.0}}]}, f)
            j = coverage(["--suite", d])
        (r,) = j["rows"]
        self.assertEqual((r["engine"], r["holds"], r["events_or_items_decided"]), ("adaptive+bra-all", 1, 36))


if __name__ == "__main__":
    unittest.main()
