#!/usr/bin/python3
"""plots/figure_*.py (issue #13, requirement 5), on a frozen figures.json
(tests/plots/fixtures/thesis-figures.json, written by experiments/thesis.py from a run of the
thesis suite): each script writes PNG and PDF, and what it drew -- read back from the figure's
artists (--summary-json) -- is the fixture's data: the axes, their labels and scales, and every
series' values. An unknown schema is refused with exit 2; the fixture's unknown field is ignored.
"""
import json
import math
import os
import subprocess
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
PLOTS = os.path.join(HERE, "..", "..", "plots")
FIXTURE = os.path.join(HERE, "fixtures", "thesis-figures.json")
PYTHON = "/usr/bin/python3"  # Debian's, which python3-matplotlib serves


def fixture(key):
    with open(FIXTURE) as f:
        return json.load(f)["figures"][key]


class ThesisPlots(unittest.TestCase):
    def draw(self, script):
        self.tmp = tempfile.TemporaryDirectory()
        out = os.path.join(self.tmp.name, "fig")
        summary = os.path.join(self.tmp.name, "drawn.json")
        subprocess.run([PYTHON, os.path.join(PLOTS, script), FIXTURE, "--out", out, "--summary-json", summary],
                       check=True)
        for ext in (".png", ".pdf"):
            self.assertGreater(os.path.getsize(out + ext), 1000, ext)
        with open(out + ".png", "rb") as f:
            self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
        with open(summary) as f:
            d = json.load(f)
        self.assertEqual(d["schema"], "drlab.thesis-plot/1")
        return d["axes"]

    def tearDown(self):
        if hasattr(self, "tmp"):
            self.tmp.cleanup()

    def test_figure_22_draws_the_measured_ratios_against_n(self):
        ax = self.draw("figure_22.py")[0]
        runs = [r for r in fixture("figure-22")["runs"] if r["worst_lfs_over_r"]]
        self.assertEqual((ax["xscale"], ax["yscale"]), ("log", "log"))
        self.assertIn("n", ax["xlabel"])
        measured = [s for s in ax["series"] if s["label"].startswith("measured")][0]
        self.assertEqual(measured["x"], [r["n"] for r in runs])
        self.assertEqual(measured["y"], [r["worst_lfs_over_r"] for r in runs])
        fit = [s for s in ax["series"] if s["label"].startswith("least squares")][0]
        self.assertEqual(fit["x"], [r["n"] for r in runs][len(runs) // 2 - 1:])

    def test_figure_26_draws_the_bound_and_every_ok_run(self):
        ax = self.draw("figure_26.py")[0]
        d = fixture("figure-26")
        bound = [s for s in ax["series"] if s["label"].startswith("guaranteed")][0]
        self.assertEqual(bound["y"], [p["alpha_deg"] for p in d["curve"]])
        # Its plateau is arcsin 2^(-7/6) = 26.45 degrees.
        self.assertAlmostEqual(max(bound["y"]), math.degrees(math.asin(2 ** (-7 / 6))), places=9)
        scatter = [s for s in ax["series"] if s["kind"] == "scatter"]
        ok = [r for r in d["runs"] if r["outcome"] == "ok" and r["theta_star_deg"] is not None]
        self.assertEqual(sum(len(s["x"]) for s in scatter), len(ok))
        self.assertEqual(sorted(y for s in scatter for y in s["y"]), sorted(r["min_angle_deg"] for r in ok))

    def test_figure_29_draws_triangles_against_one_over_theta(self):
        ax = self.draw("figure_29.py")[0]
        runs = [r for r in fixture("figure-29")["runs"] if r["outcome"] == "ok"]
        s = ax["series"][0]
        self.assertEqual(s["y"], [r["triangles"] for r in runs])
        for x, r in zip(s["x"], runs):
            self.assertAlmostEqual(x, 1 / math.radians(r["theta_star_deg"]))

    def test_figures_5_8_draw_one_panel_per_input_with_each_engine(self):
        axes = self.draw("figure_05_08.py")
        runs = fixture("figures-5-8")["runs"]
        inputs = sorted({r["input"] for r in runs})
        self.assertEqual(len(axes), len(inputs))
        for ax, inp in zip(axes, inputs):
            self.assertIn(inp, ax["title"])
            self.assertEqual(ax["yscale"], "log")
            mine = [r for r in runs if r["input"] == inp and r["shortest_subsegment"]]
            self.assertEqual(len(ax["series"]), len(mine))
            for r in mine:
                s = [s for s in ax["series"] if s["label"].startswith(r["engine"] + " (")][0]
                self.assertEqual(s["y"], [p["length"] for p in r["shortest_subsegment"] if p["length"]])

    def test_an_unknown_schema_is_refused(self):
        with tempfile.TemporaryDirectory() as d:
            bad = os.path.join(d, "bad.json")
            with open(bad, "w") as f:
                json.dump({"schema": "drlab.thesis-figures/99", "figures": {}}, f)
            r = subprocess.run([PYTHON, os.path.join(PLOTS, "figure_22.py"), bad, "--out", os.path.join(d, "x")],
                               capture_output=True, text=True)
            self.assertEqual(r.returncode, 2)
            self.assertIn("drlab.thesis-figures/99", r.stderr)
            self.assertFalse(os.path.exists(os.path.join(d, "x.png")))


if __name__ == "__main__":
    unittest.main()
