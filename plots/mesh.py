#!/usr/bin/python3
"""Draw a mesh that `drlab mesh` (or `drlab replay`) wrote, for looking rather than reading.

  /usr/bin/python3 plots/mesh.py DIR/mesh --out mesh.png [--events DIR/events.jsonl]
        [--min-angle DEG] [--colour-by-angle] [--window=X0,Y0,X1,Y1] [--title TEXT] [--summary-json FILE]

Reads DIR/mesh.node, DIR/mesh.ele and DIR/mesh.poly (Triangle's formats, as drlab writes
them); draws triangles thin, segments thick. With --events, vertices are coloured by the
kind that committed them (input, augment, presplit, midpoint, segment off-center, circumcenter). With
--min-angle, triangles with an angle below DEG are filled and, so that they show at the default
size however small they are, each is also marked by a hollow magenta circle at its centroid
(--no-markers leaves the fill alone). With --colour-by-angle, every triangle is
filled by its smallest angle (viridis, 0 to 60 degrees, with a colour bar as tall as the axes), and the triangles below
--min-angle are then marked by a red outline instead of a fill. --window zooms (a failure
cycle's picture repeats at smaller and smaller scales; zoom where the diagnostics of run.json
say the shortest subsegment is). The title, unless --title, comes from DIR/run.json beside the
mesh when there is one: engine, kappa, status, counts and the mesh's angle range. The output format follows the file's extension (.png, .svg,
.pdf). Uses Debian's python3-matplotlib (scripts/install-deps.sh), hence /usr/bin/python3.

--summary-json FILE writes what was drawn, read back from the figure's artists (schema
drlab.mesh-plot/1): triangles drawn, the .ele numbers of the filled small-angle triangles,
segments, vertices drawn per kind, the axes' limits and the triangles inside them, the small-angle
markers, the title, and the colour bar's height beside the axes'.
"""
import argparse
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import LineCollection, PolyCollection  # noqa: E402
from matplotlib.transforms import Bbox  # noqa: E402
from mpl_toolkits.axes_grid1 import make_axes_locatable  # noqa: E402

SMALL_ANGLE_FILL = "tab:red"
SMALL_ANGLE_MARKER = "magenta"  # not the fill's colour (nor the fill over white): the fill stays measurable
ANGLE_CMAP, ANGLE_MIN, ANGLE_MAX = "viridis", 0.0, 60.0
KIND_COLOURS = {"input": "black", "augment": "tab:purple", "presplit": "tab:brown", "midpoint": "tab:blue",
                "segment-offcenter": "tab:green",
                "circumcenter": "tab:orange"}


class InputProblem(Exception):
    """A malformed input file: its message is "FILE:LINE: what is wrong" (exit 2, no traceback)."""


def rows(path):
    """The non-comment, non-blank lines of a Triangle file, split into words, with their line numbers."""
    with open(path) as f:
        for number, line in enumerate(f, 1):
            line = line.split("#", 1)[0].split()
            if line:
                yield number, line


def read_mesh(prefix):
    def take(it, path, what):
        try:
            return next(it)
        except StopIteration:
            raise InputProblem("%s: the file ends before %s" % (path, what)) from None

    def number(path, line, words, k, kind, what):
        try:
            return kind(words[k])
        except (IndexError, ValueError):
            raise InputProblem("%s:%d: %s is not %s" % (
                path, line, what, "an integer" if kind is int else "a number")) from None

    node, ele, poly = prefix + ".node", prefix + ".ele", prefix + ".poly"
    it = rows(node)
    line, head = take(it, node, "the vertex count")
    n = number(node, line, head, 0, int, "the vertex count")
    ids, pts = [], []
    for _ in range(n):
        line, r = take(it, node, "vertex %d of %d" % (len(ids) + 1, n))
        ids.append(number(node, line, r, 0, int, "the vertex number"))
        x, y = number(node, line, r, 1, float, "x"), number(node, line, r, 2, float, "y")
        if not (math.isfinite(x) and math.isfinite(y)):
            raise InputProblem("%s:%d: a coordinate is not finite" % (node, line))
        pts.append((x, y))
    first = min(ids) if ids else 0

    def vertex(path, line, words, k):
        v = number(path, line, words, k, int, "a vertex index") - first
        if not 0 <= v < len(pts):
            raise InputProblem("%s:%d: vertex index %s is not one of the %d vertices of %s" % (
                path, line, words[k], len(pts), node))
        return v

    it = rows(ele)
    line, head = take(it, ele, "the triangle count")
    m = number(ele, line, head, 0, int, "the triangle count")
    tri_ids, tris = [], []
    for _ in range(m):
        line, r = take(it, ele, "triangle %d of %d" % (len(tris) + 1, m))
        tri_ids.append(number(ele, line, r, 0, int, "the triangle number"))
        tris.append([vertex(ele, line, r, k) for k in (1, 2, 3)])
    segs = []
    try:
        it = rows(poly)
        line, head = next(it)
        count = number(poly, line, head, 0, int, "the vertex count")
        for _ in range(count):  # points listed in the .poly itself: skip them
            take(it, poly, "the listed vertices' end")
        line, head = next(it)
        k = number(poly, line, head, 0, int, "the segment count")
        for _ in range(k):
            line, r = take(it, poly, "segment %d of %d" % (len(segs) + 1, k))
            segs.append([vertex(poly, line, r, 1), vertex(poly, line, r, 2)])
    except (FileNotFoundError, StopIteration):
        pass
    return pts, tris, segs, tri_ids


def read_kinds(path):
    """Vertex id -> the kind that committed it, from an events.jsonl; InputProblem on a bad line."""
    kinds = {}
    with open(path) as f:
        for number, line in enumerate(f, 1):
            if not line.strip():
                continue
            try:
                e = json.loads(line)
            except (ValueError, RecursionError) as err:
                raise InputProblem("%s:%d: not a JSON object (%s)" % (path, number, err)) from None
            if not isinstance(e, dict):
                raise InputProblem("%s:%d: not a JSON object" % (path, number))
            if "id" in e and e.get("kind") != "rejected":
                if not isinstance(e["id"], int) or isinstance(e["id"], bool) or not isinstance(e.get("kind"), str):
                    raise InputProblem("%s:%d: an event's id must be an integer and its kind a string" % (path, number))
                kinds[e["id"]] = e["kind"]
    return kinds


def min_angle_deg(a, b, c):
    def ang(p, q, r):
        ux, uy, vx, vy = q[0] - p[0], q[1] - p[1], r[0] - p[0], r[1] - p[1]
        return math.degrees(math.atan2(abs(ux * vy - uy * vx), ux * vx + uy * vy))
    return min(ang(a, b, c), ang(b, c, a), ang(c, a, b))


def title_from_run(prefix, pts, polys):
    """The title from run.json beside the mesh (None when there is none): what ran and how it ended."""
    path = os.path.join(os.path.dirname(prefix) or ".", "run.json")
    try:
        with open(path) as f:
            run = json.load(f)
    except (OSError, ValueError):
        return None
    par = run.get("parameters") or {}
    angles = [min_angle_deg(*p) for p in polys]
    rng = (run.get("engine_report") or {}).get("angles_deg") or {}
    lo = rng.get("min", min(angles) if angles else None)
    hi = rng.get("max")
    kappa = par.get("min_angle_deg")
    parts = [f"{run.get('engine', '?')}", f"κ = {kappa:g}°" if isinstance(kappa, (int, float)) else None,
             f"{run.get('status', '?')}"]
    counts = f"{len(pts)} vertices, {len(polys)} triangles"
    if isinstance(lo, (int, float)) and isinstance(hi, (int, float)):
        counts += f", angles {lo:.2f}°–{hi:.2f}°"
    elif isinstance(lo, (int, float)):
        counts += f", smallest angle {lo:.2f}°"
    return ", ".join(p for p in parts if p) + "\n" + counts


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("prefix", help="mesh prefix: PREFIX.node, PREFIX.ele, PREFIX.poly")
    ap.add_argument("--out", required=True, help="output image (.png, .svg, .pdf)")
    ap.add_argument("--events", help="events.jsonl of the run: colour vertices by kind")
    ap.add_argument("--min-angle", type=float, help="fill triangles with an angle below this (degrees)")
    ap.add_argument("--colour-by-angle", action="store_true",
                    help="fill every triangle by its smallest angle (viridis, 0-60 degrees); --min-angle then outlines")
    ap.add_argument("--window", help="X0,Y0,X1,Y1: the region to draw (write --window=... when X0 is negative)")
    ap.add_argument("--no-markers", action="store_true", help="with --min-angle: fill only, no centroid markers")
    ap.add_argument("--title", default=None, help="the title (default: from DIR/run.json, else the mesh's counts)")
    ap.add_argument("--summary-json", help="also write what was drawn to this JSON file")
    a = ap.parse_args(argv)
    window = None
    if a.window:
        try:
            window = [float(v) for v in a.window.split(",")]
            if len(window) != 4 or not all(math.isfinite(v) for v in window):
                raise ValueError
        except ValueError:
            print(f"plots/mesh.py: --window {a.window}: expected four finite numbers X0,Y0,X1,Y1", file=sys.stderr)
            return 2
    try:
        pts, tris, segs, tri_ids = read_mesh(a.prefix)
        kinds = read_kinds(a.events) if a.events else None
    except InputProblem as e:
        print(f"plots/mesh.py: {e}", file=sys.stderr)
        return 2
    except (OSError, UnicodeDecodeError) as e:
        print(f"plots/mesh.py: cannot read mesh {a.prefix}.*: {e}", file=sys.stderr)
        return 2
    fig, ax = plt.subplots(figsize=(8, 8))
    polys = [[pts[v] for v in t] for t in tris]
    cbar = None
    if a.colour_by_angle:
        mesh_art = ax.add_collection(PolyCollection(polys, array=[min_angle_deg(*p) for p in polys], cmap=ANGLE_CMAP,
                                                    clim=(ANGLE_MIN, ANGLE_MAX), edgecolors="0.6", linewidths=0.3))
        # A colour bar as tall as the axes (an axes of its own beside them, not a share of the figure).
        cax = make_axes_locatable(ax).append_axes("right", size="4%", pad=0.1)
        cbar = fig.colorbar(mesh_art, cax=cax, label="triangle's smallest angle (degrees)")
    else:
        mesh_art = ax.add_collection(PolyCollection(polys, facecolors="none", edgecolors="0.6", linewidths=0.3))
    bad_ids, bad_art, marker_art = [], None, None
    if a.min_angle is not None:
        bad_ids = [i for i, p in enumerate(polys) if min_angle_deg(*p) < a.min_angle]
        if a.colour_by_angle:
            bad_art = ax.add_collection(PolyCollection([polys[i] for i in bad_ids], facecolors="none",
                                                       edgecolors=SMALL_ANGLE_FILL, linewidths=1.0))
        else:
            bad_art = ax.add_collection(PolyCollection([polys[i] for i in bad_ids], facecolors=SMALL_ANGLE_FILL,
                                                       edgecolors="none", alpha=0.5))
        if bad_ids and not a.no_markers:
            # A triangle a few micrometres wide is invisible at 8 inches: its centroid gets a ring
            # of fixed screen size.
            cx = [sum(p[0] for p in polys[i]) / 3 for i in bad_ids]
            cy = [sum(p[1] for p in polys[i]) / 3 for i in bad_ids]
            marker_art = ax.scatter(cx, cy, s=60, facecolors="none", edgecolors=SMALL_ANGLE_MARKER, linewidths=1.0,
                                    zorder=4, label=f"angle < {a.min_angle:g}°")
    seg_art = ax.add_collection(LineCollection([[pts[s[0]], pts[s[1]]] for s in segs], colors="black", linewidths=1.2))
    kind_arts = {}
    if kinds is not None:
        for kind, colour in KIND_COLOURS.items():
            xy = [pts[v] for v, k in kinds.items() if k == kind and v < len(pts)]
            if xy:
                kind_arts[kind] = ax.scatter([p[0] for p in xy], [p[1] for p in xy], s=4, color=colour, label=kind,
                                             zorder=3)
    if kind_arts or marker_art is not None:
        ax.legend(loc="upper right", fontsize=8, markerscale=2)
    if a.window:
        x0, y0, x1, y1 = window
        ax.set_xlim(x0, x1)
        ax.set_ylim(y0, y1)
    elif pts:
        ax.autoscale_view()
    ax.set_aspect("equal")
    title = a.title or title_from_run(a.prefix, pts, polys) or f"{a.prefix}: {len(pts)} vertices, {len(tris)} triangles"
    ax.set_title(title, fontsize=10)
    fig.savefig(a.out, dpi=150, bbox_inches="tight")
    if a.summary_json:
        (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()

        view = Bbox.from_extents(min(x0, x1), min(y0, y1), max(x0, x1), max(y0, y1))

        def inside(path):  # the (filled) triangle meets the axes' window
            return path.intersects_bbox(view, filled=True)

        summary = {
            "schema": "drlab.mesh-plot/1",
            "mesh": a.prefix,
            "out": a.out,
            "triangles_drawn": len(mesh_art.get_paths()),
            "triangles_in_window": sum(1 for p in mesh_art.get_paths() if inside(p)),
            "min_angle_deg": a.min_angle,
            "small_angle_fill": SMALL_ANGLE_FILL,
            "small_angle_mark": "outline" if a.colour_by_angle else "fill",
            # Read back from the artist: each triangle's colour value (its smallest angle), in .ele order.
            "colour_by_angle": None if not a.colour_by_angle else {
                "cmap": mesh_art.get_cmap().name, "vmin": mesh_art.get_clim()[0], "vmax": mesh_art.get_clim()[1],
                "values": {str(tri_ids[i]): float(v) for i, v in enumerate(mesh_art.get_array())}},
            "small_angle_triangles_filled": 0 if bad_art is None else len(bad_art.get_paths()),
            "small_angle_triangles": [tri_ids[i] for i in bad_ids],  # numbered as in .ele
            "segments_drawn": len(seg_art.get_segments()),
            "vertices_drawn_by_kind": {k: len(art.get_offsets()) for k, art in kind_arts.items()},
            "window": {"xmin": x0, "xmax": x1, "ymin": y0, "ymax": y1},
            "small_angle_markers": 0 if marker_art is None else len(marker_art.get_offsets()),
            "small_angle_marker": SMALL_ANGLE_MARKER,
            "title": title,
            # The colour bar's and the axes' heights on the page (after layout): equal when fitted.
            "colorbar": None if cbar is None else {
                "height": cbar.ax.get_position().height, "axes_height": ax.get_position().height},
        }
        with open(a.summary_json, "w") as f:
            json.dump(summary, f, indent=1)
            f.write("\n")
    print(f"wrote {a.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
