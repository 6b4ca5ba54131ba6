#!/usr/bin/python3
"""plots/mesh.py draws what `drlab mesh` wrote: the triangles of mesh.ele, the small-angle
triangles filled (and only those, where they are), vertices by the kind that committed them.

Checked two ways: mesh.py's --summary-json (read back from the figure's artists) against what
this test computes from the mesh files and the event log itself, and the PNG's pixels (the
small-angle fill colour is present exactly when a small-angle triangle is drawn, inside a
small-angle triangle and not inside another). Run by ctest (tests/CMakeLists.txt) with
DRLAB (the drlab binary) and DRLAB_SOURCE_DIR in the environment; Debian's python3 with
python3-matplotlib and python3-numpy, stdlib unittest.
"""
import json
import math
import os
import subprocess
import sys
import tempfile
import unittest

import matplotlib

matplotlib.use("Agg")
import matplotlib.colors as mcolors  # noqa: E402
import matplotlib.image as mimage  # noqa: E402
import numpy as np  # noqa: E402

SOURCE = os.environ.get("DRLAB_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
DRLAB = os.environ.get("DRLAB", os.path.join(SOURCE, "build", "drlab"))
SCRIPT = os.path.join(SOURCE, "plots", "mesh.py")


def rows(path):
    with open(path) as f:
        for line in f:
            line = line.split("#", 1)[0].split()
            if line:
                yield line


def read_mesh(prefix):
    """{node id: (x, y)} and {triangle id: (id, id, id)}, numbered as the files number them."""
    it = rows(prefix + ".node")
    n = int(next(it)[0])
    nodes = {}
    for _ in range(n):
        r = next(it)
        nodes[int(r[0])] = (float(r[1]), float(r[2]))
    it = rows(prefix + ".ele")
    m = int(next(it)[0])
    tris = {}
    for _ in range(m):
        r = next(it)
        tris[int(r[0])] = tuple(int(v) for v in r[1:4])
    return nodes, tris


def smallest_angle(p, q, r):
    """Smallest angle of the triangle, in degrees, by the law of cosines (the test's own)."""
    a, b, c = (np.hypot(*np.subtract(u, v)) for u, v in ((q, r), (r, p), (p, q)))
    angles = [math.degrees(math.acos(max(-1.0, min(1.0, (y * y + z * z - x * x) / (2 * y * z)))))
              for x, y, z in ((a, b, c), (b, c, a), (c, a, b))]
    return min(angles)


def incentre(p, q, r):
    a, b, c = (np.hypot(*np.subtract(u, v)) for u, v in ((q, r), (r, p), (p, q)))
    s = a + b + c
    centre = (a * np.array(p) + b * np.array(q) + c * np.array(r)) / s
    area = abs((q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])) / 2
    return centre, 2 * area / s  # centre and inradius


def fill_fraction(png, fill):
    """Fraction of the image's pixels in the small-angle fill: `fill` at alpha 0.5 over white."""
    img = mimage.imread(png)[..., :3]
    target = 0.5 * np.array(mcolors.to_rgb(fill)) + 0.5
    return float(np.mean(np.all(np.abs(img - target) < 0.02, axis=-1)))


def ink_fraction(png):
    """Fraction of pixels that are not white: something was drawn."""
    img = mimage.imread(png)[..., :3]
    return float(np.mean(np.any(img < 0.9, axis=-1)))


class MeshPlot(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory(prefix="drlab_plot_")
        cls.dir = cls.tmp.name
        # The 30° wedge meshed by ruppert: triangles with different smallest angles, and
        # input and Steiner vertices, in a small mesh.
        cls.run_dir = os.path.join(cls.dir, "wedge")
        subprocess.run([DRLAB, "mesh", os.path.join(SOURCE, "examples", "wedge-30.poly"), "--engine", "ruppert",
                        "--events", "--quiet", "--out", cls.run_dir], check=True)
        cls.prefix = os.path.join(cls.run_dir, "mesh")
        cls.events = os.path.join(cls.run_dir, "events.jsonl")
        cls.nodes, cls.tris = read_mesh(cls.prefix)
        cls.angle = {t: smallest_angle(*(cls.nodes[v] for v in tri)) for t, tri in cls.tris.items()}
        # A threshold in the widest gap between distinct smallest angles, so that rounding in
        # mesh.py's own angle cannot put a triangle on the other side of it.
        values = sorted(set(round(a, 6) for a in cls.angle.values()))
        assert len(values) >= 2, values
        gap = max(range(len(values) - 1), key=lambda i: values[i + 1] - values[i])
        cls.threshold = (values[gap] + values[gap + 1]) / 2

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def draw(self, name, *args):
        png, summary = os.path.join(self.dir, name + ".png"), os.path.join(self.dir, name + ".json")
        subprocess.run(["/usr/bin/python3", SCRIPT, self.prefix, "--events", self.events, "--out", png,
                        "--summary-json", summary, *args], check=True, stdout=subprocess.DEVNULL)
        with open(summary) as f:
            return png, json.load(f)

    def test_every_triangle_and_segment_is_drawn(self):
        png, s = self.draw("all")
        self.assertEqual(s["schema"], "drlab.mesh-plot/1")
        self.assertEqual(s["triangles_drawn"], len(self.tris))
        self.assertEqual(s["triangles_in_window"], len(self.tris))
        poly = list(rows(self.prefix + ".poly"))
        self.assertEqual(poly[0][0], "0")  # drlab's mesh.poly lists no points: the segment header follows
        self.assertEqual(s["segments_drawn"], int(poly[1][0]))
        self.assertGreater(s["segments_drawn"], 0)
        # The whole mesh is in the axes' window.
        xs, ys = zip(*self.nodes.values())
        w = s["window"]
        self.assertLessEqual(w["xmin"], min(xs))
        self.assertGreaterEqual(w["xmax"], max(xs))
        self.assertLessEqual(w["ymin"], min(ys))
        self.assertGreaterEqual(w["ymax"], max(ys))
        self.assertGreater(ink_fraction(png), 0.01)  # lines, not an empty canvas
        # No --min-angle: nothing filled, no pixel of the fill colour.
        self.assertEqual(s["small_angle_triangles_filled"], 0)
        self.assertEqual(fill_fraction(png, s["small_angle_fill"]), 0.0)

    def test_vertices_are_coloured_by_the_kind_that_committed_them(self):
        _, s = self.draw("kinds")
        kinds = {}
        with open(self.events) as f:
            for line in f:
                e = json.loads(line)
                if "id" in e and e.get("kind") != "rejected":
                    kinds[e["id"]] = e["kind"]
                    # The event's id is the vertex's position in mesh.node (mesh.py's assumption).
                    node = self.nodes[e["id"] + min(self.nodes)]
                    self.assertEqual((e["x"], e["y"]), node, e)
        expected = {}
        for k in kinds.values():
            expected[k] = expected.get(k, 0) + 1
        self.assertEqual(s["vertices_drawn_by_kind"], expected)
        self.assertEqual(sum(expected.values()), len(self.nodes))  # every vertex, once
        self.assertEqual(expected.get("input"), 7)  # wedge-30.poly's seven points
        self.assertGreater(len(expected), 1)  # and Steiner points of some kind

    def test_exactly_the_small_angle_triangles_are_filled(self):
        small = sorted(t for t, a in self.angle.items() if a < self.threshold)
        self.assertTrue(0 < len(small) < len(self.tris), (self.threshold, self.angle))
        png, s = self.draw("small", "--min-angle", repr(self.threshold))
        self.assertEqual(s["small_angle_triangles"], small)
        self.assertEqual(s["small_angle_triangles_filled"], len(small))
        some = fill_fraction(png, s["small_angle_fill"])
        self.assertGreater(some, 0.0)
        # Above every angle: every triangle filled, and more of the picture in the fill colour.
        png_all, s_all = self.draw("every", "--min-angle", "61")
        self.assertEqual(s_all["small_angle_triangles"], sorted(self.tris))
        self.assertGreater(fill_fraction(png_all, s_all["small_angle_fill"]), some)
        # Below every angle: none.
        png_none, s_none = self.draw("none", "--min-angle", "1")
        self.assertEqual(s_none["small_angle_triangles"], [])
        self.assertEqual(fill_fraction(png_none, s_none["small_angle_fill"]), 0.0)

    def test_the_fill_is_where_the_small_angle_triangles_are(self):
        # Zoomed into the inside of one triangle, the picture is mostly fill if it has a small
        # angle and has none of it if not.
        for t, a in sorted(self.angle.items()):
            centre, r = incentre(*(self.nodes[v] for v in self.tris[t]))
            h = r / 3
            window = f"--window={centre[0] - h!r},{centre[1] - h!r},{centre[0] + h!r},{centre[1] + h!r}"
            png, s = self.draw(f"zoom{t}", "--min-angle", repr(self.threshold), window)
            self.assertEqual(s["triangles_in_window"], 1, t)
            frac = fill_fraction(png, s["small_angle_fill"])
            if a < self.threshold:
                self.assertGreater(frac, 0.3, (t, a))
            else:
                self.assertEqual(frac, 0.0, (t, a))

    def test_colour_by_angle_fills_each_triangle_with_its_smallest_angles_colour(self):
        png, s = self.draw("colour", "--colour-by-angle", "--min-angle", repr(self.threshold))
        c = s["colour_by_angle"]
        self.assertEqual((c["cmap"], c["vmin"], c["vmax"]), ("viridis", 0.0, 60.0))
        self.assertEqual(sorted(int(t) for t in c["values"]), sorted(self.tris))
        for t, v in c["values"].items():
            self.assertAlmostEqual(v, self.angle[int(t)], places=6)
        self.assertEqual(s["small_angle_mark"], "outline")
        # Zoomed into a triangle's inside, the picture is its colour on the scale.
        cmap = matplotlib.colormaps["viridis"]
        for t, a in sorted(self.angle.items())[:6]:
            centre, r = incentre(*(self.nodes[v] for v in self.tris[t]))
            h = r / 4
            window = f"--window={centre[0] - h!r},{centre[1] - h!r},{centre[0] + h!r},{centre[1] + h!r}"
            png, _ = self.draw(f"colour{t}", "--colour-by-angle", window)
            img = mimage.imread(png)[..., :3]
            target = np.array(cmap(a / 60.0)[:3])
            frac = float(np.mean(np.all(np.abs(img - target) < 0.03, axis=-1)))
            self.assertGreater(frac, 0.3, (t, a))

    def test_small_angle_triangles_are_marked_at_their_centroids(self):
        small = sorted(t for t, a in self.angle.items() if a < self.threshold)
        png, s = self.draw("marked", "--min-angle", repr(self.threshold))
        self.assertEqual(s["small_angle_markers"], len(small))
        # The markers are drawn in their own colour, which the whole-mesh picture shows.
        img = mimage.imread(png)[..., :3]
        marker = np.array(mcolors.to_rgb(s["small_angle_marker"]))
        self.assertGreater(float(np.mean(np.all(np.abs(img - marker) < 0.05, axis=-1))), 0.0)
        _, s_off = self.draw("unmarked", "--min-angle", repr(self.threshold), "--no-markers")
        self.assertEqual(s_off["small_angle_markers"], 0)
        self.assertEqual(s_off["small_angle_triangles_filled"], len(small))

    def test_the_title_comes_from_run_json(self):
        with open(os.path.join(self.run_dir, "run.json")) as f:
            run = json.load(f)
        _, s = self.draw("title")
        self.assertIn(run["engine"], s["title"])
        self.assertIn(run["status"], s["title"])
        self.assertIn(f"{len(self.nodes)} vertices", s["title"])
        self.assertIn(f"{len(self.tris)} triangles", s["title"])
        self.assertIn(f"{run['parameters']['min_angle_deg']:g}", s["title"])
        _, s_given = self.draw("given", "--title", "mine")
        self.assertEqual(s_given["title"], "mine")

    def test_the_colour_bar_is_as_tall_as_the_axes(self):
        _, s = self.draw("bar", "--colour-by-angle")
        c = s["colorbar"]
        self.assertAlmostEqual(c["height"] / c["axes_height"], 1.0, delta=0.02)

    def test_a_missing_mesh_is_exit_two_and_no_picture(self):
        png = os.path.join(self.dir, "n.png")
        r = subprocess.run(["/usr/bin/python3", SCRIPT, os.path.join(self.dir, "nothing"), "--out", png],
                           stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        self.assertEqual(r.returncode, 2)
        self.assertIn("cannot read mesh", r.stderr)
        self.assertFalse(os.path.exists(png))

    def broken_copy(self, name, edit_ele=None, edit_events=None):
        """A copy of the wedge's mesh (and events) with one file edited; returns (prefix, events)."""
        d = os.path.join(self.dir, name)
        os.makedirs(d, exist_ok=True)
        for ext in (".node", ".ele", ".poly"):
            with open(self.prefix + ext) as f:
                text = f.read()
            if ext == ".ele" and edit_ele:
                text = edit_ele(text)
            with open(os.path.join(d, "mesh" + ext), "w") as f:
                f.write(text)
        with open(self.events) as f:
            text = f.read()
        if edit_events:
            text = edit_events(text)
        events = os.path.join(d, "events.jsonl")
        with open(events, "w") as f:
            f.write(text)
        return os.path.join(d, "mesh"), events

    def refused(self, prefix, events):
        png = os.path.join(self.dir, "refused.png")
        r = subprocess.run(["/usr/bin/python3", SCRIPT, prefix, "--events", events, "--out", png],
                           stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertNotIn("Traceback", r.stderr)
        self.assertFalse(os.path.exists(png))
        return r.stderr

    def test_a_triangle_index_out_of_range_is_exit_two_with_its_line(self):
        # Issue 26: a bad triangle index was an IndexError traceback. The first triangle's first
        # corner is made an index past the last vertex; the message names the .ele and that line.
        n = len(self.nodes)

        def edit(text):
            lines = text.split("\n")
            content = [i for i, line in enumerate(lines) if line.split("#", 1)[0].split()]
            first_triangle = content[1]  # content[0] is the header
            words = lines[first_triangle].split()
            words[1] = str(n + 5)
            lines[first_triangle] = " ".join(words)
            self.broken_line = first_triangle + 1
            return "\n".join(lines)
        prefix, events = self.broken_copy("bad-index", edit_ele=edit)
        err = self.refused(prefix, events)
        self.assertIn("mesh.ele:%d:" % self.broken_line, err)

    def test_a_non_json_events_line_is_exit_two_with_its_line(self):
        def edit(text):
            lines = text.split("\n")
            lines[2] = "{not json"
            return "\n".join(lines)
        prefix, events = self.broken_copy("bad-events", edit_events=edit)
        err = self.refused(prefix, events)
        self.assertIn("events.jsonl:3:", err)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1] + sys.argv[1:])
