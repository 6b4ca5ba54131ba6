#!/usr/bin/env python3
"""Edge lengths of chew's meshes, in units of h: Chew's first algorithm (§1.2; Chew 1989)
promises every edge in [h, 2h] (edges between input and pre-split vertices only as the input
allows). Generates a few inputs with θ* >= 30°, runs `drlab mesh --engine chew` on each and
bins the length / h of every distinct edge of the output (h read from run.json's
engine_report.chew.h). Prints a Markdown table; every number comes from the output files.

  python3 experiments/chew_edges.py [--drlab build/drlab] [--work /tmp/chew-edges]
"""
import argparse
import json
import math
import os
import subprocess
import sys
from fractions import Fraction

# (label, generator family, settings, seed, --h; 0 = the default rule)
INPUTS = [
    ("regular 24-gon (random-polygon roughness=0), h = 0.05", "random-polygon",
     ["vertices=24", "holes=0", "roughness=0"], 1, 0.05),
    ("lake, 60 vertices, θ* = 40°, default h / 4", "lake",
     ["vertices=60", "islands=0", "theta=40", "roughness=0.3"], 3, None),
    ("lake, 200 vertices, θ* = 35°, 2 islands, default h", "lake",
     ["vertices=200", "islands=2", "theta=35", "roughness=0.3"], 7, 0),
]
BINS = [(0, 0.5), (0.5, 1), (1, 1.25), (1.25, 1.5), (1.5, 1.75), (1.75, 2), (2, math.inf)]
LABELS = ["[0, 0.5)", "[0.5, 1)", "[1, 1.25)", "[1.25, 1.5)", "[1.5, 1.75)", "[1.75, 2]", "> 2"]


def run(cmd):
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if r.returncode != 0:
        sys.exit("failed: " + " ".join(cmd) + "\n" + r.stdout)


def read_rows(path):
    rows = []
    with open(path) as f:
        for line in f:
            line = line.split("#")[0].split()
            if line:
                rows.append(line)
    return rows


def edges_over_h(out_dir):
    rj = json.load(open(os.path.join(out_dir, "run.json")))
    h = rj["engine_report"]["chew"]["h"]
    nodes = read_rows(os.path.join(out_dir, "mesh.node"))
    pts = {int(r[0]): (float(r[1]), float(r[2])) for r in nodes[1:]}
    eles = read_rows(os.path.join(out_dir, "mesh.ele"))
    edges = set()
    for r in eles[1:]:
        a, b, c = int(r[1]), int(r[2]), int(r[3])
        for u, v in ((a, b), (b, c), (c, a)):
            edges.add((min(u, v), max(u, v)))
    # (length / h)², exactly (Fractions of the doubles), so that a piece of exactly h is
    # binned as [1, 1.25), not by a rounded square root.
    H = Fraction(h) ** 2
    ratios = [((Fraction(pts[u][0]) - Fraction(pts[v][0])) ** 2 + (Fraction(pts[u][1]) - Fraction(pts[v][1])) ** 2) / H
              for u, v in edges]
    return rj, h, ratios


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--drlab", default="build/drlab")
    ap.add_argument("--work", default="/tmp/chew-edges")
    a = ap.parse_args()
    os.makedirs(a.work, exist_ok=True)
    print("| input | status | h | edges | " + " | ".join(LABELS) + " | min, max |")
    print("| --- | --- | --- | --- | " + " | ".join("---" for _ in LABELS) + " | --- |")
    for i, (label, family, settings, seed, h) in enumerate(INPUTS):
        poly = os.path.join(a.work, f"in{i}.poly")
        cmd = [a.drlab, "generate", family, "--seed", str(seed), "--out", poly]
        for s in settings:
            cmd += ["--set", s]
        run(cmd)
        out = os.path.join(a.work, f"out{i}")
        if h is None:  # a quarter of the default h: run once to read it
            run([a.drlab, "mesh", poly, "--engine", "chew", "--out", out, "--quiet"])
            h = json.load(open(os.path.join(out, "run.json")))["engine_report"]["chew"]["h"] / 4
        run([a.drlab, "mesh", poly, "--engine", "chew", "--h", repr(h), "--out", out, "--quiet"])
        rj, hh, ratios = edges_over_h(out)
        def in_bin(r2, lo, hi):  # r2 = (length / h)²; the bounds are exact binary fractions
            lo2, hi2 = Fraction(lo) ** 2, (Fraction(hi) ** 2 if hi != math.inf else None)
            if hi == 2:
                return lo2 <= r2 <= hi2
            if hi2 is None:
                return r2 > lo2
            return lo2 <= r2 < hi2
        counts = [sum(1 for r in ratios if in_bin(r, lo, hi)) for lo, hi in BINS]
        print(f"| {label} | {rj['status']} | {hh:.4g} | {len(ratios)} | "
              + " | ".join(str(c) for c in counts) + f" | {math.sqrt(min(ratios)):.3f}, {math.sqrt(max(ratios)):.3f} |")


if __name__ == "__main__":
    main()
