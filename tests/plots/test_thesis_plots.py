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

    def test_figures_27_28_draw_zeta_its_factors_and_every_measured_ratio(self):
        a27, a28 = self.draw("figure_27_28.py")
        d = fixture("figures-27-28")
        self.assertEqual((a27["yscale"], a28["yscale"]), ("log", "log"))
        z = [s for s in a27["series"] if s["label"] == "zeta(theta*)"][0]
        self.assertEqual(z["x"], [p["theta_star_deg"] for p in d["curve"]])
        self.assertEqual(z["y"], [p["zeta"] for p in d["curve"]])
        zt = [s for s in a28["series"] if s["label"].startswith("zeta_t")][0]
        self.assertEqual(zt["y"], [p["zeta_t"] for p in d["curve"]])
        measured = [s for s in a27["series"] if s["kind"] == "scatter"]
        self.assertEqual(sorted(y for s in measured for y in s["y"]), sorted(r["ratio_upper"] for r in d["runs"]))
        # Every measured ratio is below the curve at its theta*: the picture shows the gap.
        self.assertTrue(all(r["ratio_upper"] < r["zeta"] for r in d["runs"]))
        pt = [y for s in a28["series"] if s["kind"] == "scatter" and "P_t" in s["label"] for y in s["y"]]
        self.assertEqual(sorted(pt), sorted(r["circumcenters_upper"] for r in d["runs"]))

    def test_figures_36_37_draw_ruppert_constants_and_the_1000_line(self):
        a36, a37 = self.draw("figure_36_37.py")
        d = fixture("figures-36-37")
        zp = [s for s in a36["series"] if s["label"].startswith("zeta'")][0]
        self.assertEqual(zp["x"], [p["alpha_deg"] for p in d["curve"]])
        self.assertEqual(zp["y"], [p["zeta_prime"] for p in d["curve"]])
        zm = [s for s in a37["series"] if s["label"].startswith("zeta_m")][0]
        self.assertEqual(zm["y"], [p["zeta_m"] for p in d["curve"]])
        self.assertTrue(any(s["label"] == "1000" and s["y"] == [1000.0, 1000.0] for s in a37["series"]))
        measured = [s for s in a36["series"] if s["kind"] == "scatter"][0]
        self.assertEqual(measured["x"], [r["alpha_deg"] for r in d["runs"]])

    def test_figure_33_draws_the_curve_down_to_root_3_over_2(self):
        ax = self.draw("figure_33.py")[0]
        d = fixture("figure-33")
        c = ax["series"][0]
        self.assertEqual(c["y"], [p["value"] for p in d["curve"]])
        self.assertAlmostEqual(min(c["y"]), math.sqrt(3) / 2, places=9)
        self.assertEqual(c["x"][c["y"].index(min(c["y"]))], 60.0)

    def test_figure_35_draws_the_spoke_integrals_against_the_scale(self):
        ax = self.draw("figure_35.py")[0]
        runs = fixture("figure-35")["runs"]
        m = [s for s in ax["series"] if s["label"].startswith("measured")][0]
        self.assertEqual(m["y"], [r["integral_lo"] for r in runs])
        for x, r in zip(m["x"], runs):
            a = math.pi / r["n"]
            self.assertAlmostEqual(x, 1 / a * math.log(1 / a))
        ln2 = [s for s in ax["series"] if s["label"].startswith("ln 2")][0]
        self.assertAlmostEqual(ln2["y"][-1], math.log(2) * m["x"][-1])

    def test_kappa_sweep_draws_one_panel_per_input_and_the_bisection_brackets(self):
        axes = self.draw("kappa_sweep.py")
        d = fixture("kappa-sweep")
        inputs = sorted({r["input"] for r in d["runs"]})
        for ax, inp in zip(axes, inputs):
            self.assertEqual(ax["title"], inp)
            ok = [r for r in d["runs"] if r["input"] == inp and r["outcome"] == "ok" and r["steiner_points"] is not None]
            lines = [s for s in ax["series"] if s["kind"] == "line"]
            self.assertEqual(sum(len(s["x"]) for s in lines), len(ok))
        rows = [r for r in fixture("kappa-bisect")["rows"] if r["terminating_deg"] is not None and r["failing_deg"] is not None]
        brackets = axes[len(inputs)]["series"]
        self.assertEqual([s["x"] for s in brackets], [[r["terminating_deg"], r["failing_deg"]] for r in rows])

    def test_grading_ratios_draw_every_check_beside_the_bound(self):
        ax = self.draw("grading_ratios.py")[0]
        rows = [r for r in fixture("grading-ratios")["rows"] if r["worst_ratio"]]
        pts = sorted((y, x) for s in ax["series"] if s["kind"] == "scatter" for x, y in zip(s["x"], s["y"]))
        self.assertEqual([x for _, x in pts], [r["worst_ratio"] for r in rows])
        self.assertEqual(ax["xscale"], "log")
        self.assertTrue(all(x <= 1 for _, x in pts))
        # The distributions: one bubble per occupied bin of each row's histogram, on that row.
        dist = self.draw("grading_ratios.py")[1]
        bubbles = sorted((int(y), x) for s in dist["series"] if s["kind"] == "scatter" for x, y in zip(s["x"], s["y"]))
        want = sum(sum(1 for n in r["histogram"]["counts"] if n) for r in rows if r.get("histogram"))
        self.assertEqual(len(bubbles), want)
        for k, r in enumerate(rows):
            on_row = [x for y, x in bubbles if y == k]
            self.assertEqual(len(on_row), sum(1 for n in (r.get("histogram") or {"counts": []})["counts"] if n))

    def test_figure_7_threshold_draws_every_probe_and_the_closed_forms(self):
        ax = self.draw("figure_07_threshold.py")[0]
        d = fixture("recursion-1-threshold")
        probes = sum(len(b["probes"]) for b in d["bisections"]) + len(d["runs"])
        pts = sum(len(s["x"]) for s in ax["series"] if s["kind"] == "scatter")
        self.assertEqual(pts, probes)
        closed = sorted(s["x"][0] for s in ax["series"] if s["label"].startswith("closed form"))
        self.assertEqual(closed, sorted(b["closed_form_deg"] for b in d["bisections"]))
        thesis = [s for s in ax["series"] if s["label"].startswith("thesis")][0]
        self.assertAlmostEqual(thesis["x"][0], math.degrees(math.asin(1 / math.sqrt(73))))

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


    def test_the_tightness_figure_refuses_a_malformed_study(self):
        # A wrong schema, text that is not JSON, a rows field of the wrong type: exit 2 naming the
        # problem, no traceback, nothing written.
        for text in ('{"schema": "x"}', "[1", '{"schema": "drlab.tightness/1", "rows": 7}'):
            with tempfile.TemporaryDirectory() as d:
                path = os.path.join(d, "tightness.json")
                with open(path, "w") as f:
                    f.write(text)
                out = os.path.join(d, "fig")
                r = subprocess.run([PYTHON, os.path.join(PLOTS, "tightness.py"), path, "--out", out],
                                   capture_output=True, text=True)
                self.assertEqual(r.returncode, 2, text + ": " + r.stderr)
                self.assertNotIn("Traceback", r.stderr)
                self.assertFalse(any(n.startswith("fig") for n in os.listdir(d)), text)

    def test_every_script_refuses_a_malformed_figure_with_exit_two_and_no_traceback(self):
        # Issue 26: each figure script ended in a Python traceback when a figure's fields were
        # missing or of the wrong type. Each figure the scripts read is broken two ways (its list
        # fields replaced by a number: every script must exit 2 naming the file and write nothing;
        # its rows' fields dropped: exit 2 likewise, or a script whose rows' fields have defaults
        # may draw them empty), and no script may print a traceback.
        with open(FIXTURE) as f:
            good = json.load(f)
        # tightness.py reads the tightness study's tightness.json, not figures.json (its refusals:
        # test_the_tightness_figure_refuses_a_malformed_study below).
        scripts = sorted(n for n in os.listdir(PLOTS) if n.endswith(".py") and n not in ("mesh.py", "thesis_common.py", "suite_plot.py", "tightness.py"))
        self.assertEqual(len(scripts), 11)

        def wrong_types(fig):
            return {k: (7 if isinstance(v, (list, dict)) else v) for k, v in fig.items()}

        def rows_emptied(fig):
            return {k: ([{}] * len(v) if isinstance(v, list) and v and isinstance(v[0], dict) else v)
                    for k, v in fig.items()}

        for mutate in (wrong_types, rows_emptied):
            bad = json.loads(json.dumps(good))
            bad["figures"] = {k: mutate(v) for k, v in bad["figures"].items()}
            with tempfile.TemporaryDirectory() as d:
                path = os.path.join(d, "figures.json")
                with open(path, "w") as f:
                    json.dump(bad, f)
                for script in scripts:
                    with self.subTest(script=script, mutation=mutate.__name__):
                        out = os.path.join(d, script)
                        r = subprocess.run([PYTHON, os.path.join(PLOTS, script), path, "--out", out],
                                           capture_output=True, text=True)
                        self.assertNotIn("Traceback", r.stderr)
                        if mutate is rows_emptied and r.returncode == 0:
                            continue  # a script that reads its rows' fields with defaults draws them empty
                        self.assertEqual(r.returncode, 2, r.stderr)
                        self.assertIn(path, r.stderr)
                        self.assertFalse(os.path.exists(out + ".png"))

    def test_a_file_that_is_not_json_is_refused_with_its_line(self):
        with tempfile.TemporaryDirectory() as d:
            bad = os.path.join(d, "bad.json")
            with open(bad, "w") as f:
                f.write('{"schema": "drlab.thesis-figures/1",\n "figures": [1,, 2]}\n')
            r = subprocess.run([PYTHON, os.path.join(PLOTS, "figure_22.py"), bad, "--out", os.path.join(d, "x")],
                               capture_output=True, text=True)
            self.assertEqual(r.returncode, 2)
            self.assertNotIn("Traceback", r.stderr)
            self.assertIn("line 2", r.stderr)


if __name__ == "__main__":
    unittest.main()
