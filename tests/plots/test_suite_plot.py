#!/usr/bin/python3
"""plots/suite_plot.py on a hand-made summary.json: every row with a value is one point of its
series, in x order; null values are left out and counted; an unknown field is exit 2; the
picture is written. Debian's python3 with python3-matplotlib, stdlib unittest."""
import json
import os
import subprocess
import sys
import tempfile
import unittest

SOURCE = os.environ.get("DRLAB_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
SCRIPT = os.path.join(SOURCE, "plots", "suite_plot.py")


def row(engine, kappa, vertices, angle_min, augment="none"):
    return {"id": f"{engine}{kappa}{augment}", "index": 0, "study": "s", "input": {"file": "a/b.poly"},
            "engine": engine, "options": {"min_angle": kappa, "augment": augment}, "outcome": "ok", "status": "ok",
            "verified": True, "vertices": vertices, "triangles": None,
            "counts_by_kind": {"input": 4, "steiner": None if vertices is None else vertices - 4},
            "angles_deg": {"min": angle_min, "max": None}, "worst_ratios": {}}


class SuitePlot(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory(prefix="drlab_suite_plot_")
        self.dir = self.tmp.name
        rows = [row("ruppert", 20, 50, 20.5), row("ruppert", 10, 20, 10.2), row("ruppert", 30, None, None),
                row("cgal", 10, 30, 11.0), row("cgal", 20, 70, 21.0, "bra")]
        self.summary = os.path.join(self.dir, "summary.json")
        with open(self.summary, "w") as f:
            json.dump({"schema": "drlab.suite-summary/1", "suite": {"name": "mine"}, "cases": rows}, f)

    def tearDown(self):
        self.tmp.cleanup()

    def plot(self, *args):
        drawn = os.path.join(self.dir, "drawn.json")
        r = subprocess.run(["/usr/bin/python3", SCRIPT, self.summary, *args, "--summary-json", drawn],
                           capture_output=True, text=True)
        return r, (json.load(open(drawn)) if r.returncode == 0 else None)

    def test_one_series_per_engine_in_x_order_nulls_counted(self):
        r, d = self.plot("--x", "min_angle", "--y", "vertices", "--by", "engine")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(d["series"]["ruppert"], [{"x": 10, "y": 20}, {"x": 20, "y": 50}])
        self.assertEqual(d["series"]["cgal"], [{"x": 10, "y": 30}, {"x": 20, "y": 70}])
        self.assertEqual(d["without_value"], {"ruppert": 1})
        self.assertTrue(os.path.getsize(d["out"]) > 0)
        self.assertEqual(os.path.dirname(d["out"]), self.dir)  # beside the summary by default

    def test_dotted_metrics_and_categorical_options(self):
        r, d = self.plot("--x", "augment", "--y", "angles_deg.min", "--out", os.path.join(self.dir, "a.svg"))
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(d["categories"], ["none", "bra"])
        self.assertEqual(sorted(p["y"] for p in d["series"]["angles_deg.min"]), [10.2, 11.0, 20.5, 21.0])
        self.assertTrue(os.path.exists(os.path.join(self.dir, "a.svg")))

    def test_several_by_fields_and_where(self):
        r, d = self.plot("--x", "min_angle", "--y", "vertices", "--by", "engine,augment")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(d["series"]["cgal, bra"], [{"x": 20, "y": 70}])
        self.assertEqual(d["series"]["cgal, none"], [{"x": 10, "y": 30}])
        r, d = self.plot("--x", "min_angle", "--y", "vertices", "--where", "engine=cgal", "--where", "input=b.poly")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(d["series"]["vertices"], [{"x": 10, "y": 30}, {"x": 20, "y": 70}])
        # Without --by, engines share x values: points without a line, and a note on stderr.
        r, d = self.plot("--x", "min_angle", "--y", "vertices")
        self.assertEqual(d["points_only"], ["vertices"])
        self.assertIn("engine", r.stderr)

    def test_an_unknown_field_is_exit_two_naming_it(self):
        r, _ = self.plot("--x", "min_angle", "--y", "vertixes")
        self.assertEqual(r.returncode, 2)
        self.assertIn("vertixes", r.stderr)
        self.assertIn("vertices", r.stderr)  # the fields there are


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1] + sys.argv[1:])
