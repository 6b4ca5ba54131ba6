#!/usr/bin/env python3
"""Theorem 7.3.2 (the lower bound of section 7.3) measured on the spiral mesh on n.

For each n: `drlab generate spiral-mesh --set n=N`, then `drlab verify --constrained
--theorems theorem-7.3.2,lemma-7.0.5,theorem-7.2.2` (the mesh is its own input PSLG, every
edge a segment; Chapter VII needs no diametral circles), and one table row from the report:
the smallest int_p^{q_i} 1/lfs_T over the spokes i <= n/2 (a rigorous enclosure [lo, hi]),
the theorem's bound (1 - eps_n) ln 2 (1/alpha) ln(1/alpha) with eps_n the smallest eps whose
N(eps) of the proof is <= n, the proof's (23) (h_alpha - 5) ln(1/alpha), the ratio of the
integral to ln 2 (1/alpha) ln(1/alpha) (the theorem says its liminf is >= 1), and the verdicts.
Theorem 7.3.2's is `measured` on every such mesh: the spiral's points are transcendental, so the
generator's doubles are their rounding, and the certified integrals against the bounds are a
measurement of that rounding (docs/theorem-checks.md).

Usage:
  python3 experiments/spiral_lower_bound.py [--drlab build/drlab] [--out results/spiral_lower_bound]
                                            [--n 10,20,40,60,80]
Writes OUT/table.md and OUT/table.json (and OUT/n<N>/ with the mesh and verify.json).
"""
import argparse
import json
import os
import subprocess
import sys


def run(cmd):
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode not in (0, 1):
        sys.exit(f"{' '.join(cmd)} exited {p.returncode}: {p.stderr}")
    return p.returncode


def verdict_text(r):
    """theorem-7.3.2's column: its verdict, and where measured what the measurement says."""
    if r["verdict"] != "measured":
        return r["verdict"] if r["verdict"] != "FAILS" else "**FAILS**"
    if r["below_bounds"]:
        return f"measured: **{r['below_bounds']} spoke(s) below a bound**"
    return "measured: every spoke ≥ both bounds" + (f" ({r['undecided']} not decided)" if r["undecided"] else "")


def check(report, name):
    return next(c for c in report["checks"] if c["name"] == name)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--drlab", default="build/drlab")
    ap.add_argument("--out", default="results/spiral_lower_bound")
    ap.add_argument("--n", default="10,20,40,60,80")
    ap.add_argument("--theorems", default="theorem-7.3.2,lemma-7.0.5,theorem-7.2.2")
    a = ap.parse_args()
    rows = []
    for n in [int(x) for x in a.n.split(",")]:
        d = os.path.join(a.out, f"n{n}")
        os.makedirs(d, exist_ok=True)
        poly = os.path.join(d, "spiral.poly")
        run([a.drlab, "generate", "spiral-mesh", "--set", f"n={n}", "--out", poly])
        vj = os.path.join(d, "verify.json")
        rc = run([a.drlab, "verify", poly, os.path.join(d, "spiral"), "--constrained", "--theorems", a.theorems,
                  "--out", vj])
        report = json.load(open(vj))
        c = check(report, "theorem-7.3.2")
        det, w = c["details"], c.get("worst") or {}
        # Measured on every mesh of doubles (the spiral's points are transcendental); "applicable"
        # here: the integrals were computed.
        computed = c.get("verdict") in ("holds", "FAILS", "measured", "undecided")
        row = {"n": n, "verify_exit": rc, "applicable": computed, "verdict": c.get("verdict"),
               "below_bounds": det.get("failures_theorem", 0) + det.get("failures_23", 0),
               "undecided": det.get("undecided", 0), "passed": c["passed"], "summary": c["summary"]}
        if computed:
            row.update({"alpha_deg": det["alpha_deg"], "h_alpha": det["h_alpha"], "eps_n": det["eps_n"],
                        "smallest_spoke": w["spoke"], "integral_lo": w["integral_lo"], "integral_hi": w["integral_hi"],
                        "bound_theorem": det["bound_theorem"], "bound_23": det["bound_23"],
                        "scale": det["ln2_over_alpha_ln_inv_alpha"],
                        "ratio_lo": w["integral_lo"] / det["ln2_over_alpha_ln_inv_alpha"],
                        "lfs_queries": det["lfs_queries"]})
        for other in ("lemma-7.0.5", "theorem-7.2.2"):
            if other in a.theorems:
                o = check(report, other)
                row[other] = {"passed": o["passed"], "summary": o["summary"], "worst": o.get("worst")}
        rows.append(row)
        print(f"n={n}: {c['summary']}", file=sys.stderr)
    json.dump({"schema": "drlab.spiral-lower-bound/1", "rows": rows}, open(os.path.join(a.out, "table.json"), "w"),
              indent=1)
    with open(os.path.join(a.out, "table.md"), "w") as f:
        f.write("| n | alpha (deg) | smallest int_p^q_i 1/lfs_T (i) | (1 - eps_n) ln2 (1/a) ln(1/a) (eps_n) | "
                "(h_a - 5) ln(1/a) | ratio to ln2 (1/a) ln(1/a) | 7.3.2 | 7.0.5 worst / bound | 7.2.2 worst / bound |\n")
        f.write("| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n")
        for r in rows:
            if not r["applicable"]:
                f.write(f"| {r['n']} | n/a | | | | | {r['summary']} | | |\n")
                continue
            m = r.get("lemma-7.0.5")
            t = r.get("theorem-7.2.2")
            mt = f"{m['worst']['log_ratio_over_bound']:.9f}" if m and m.get("worst") else "—"
            tt = (f"[{t['worst']['integral_lo']:.3f}, {t['worst']['integral_hi']:.3f}] ≤ {t['worst']['bound']:.3f}"
                  if t and t.get("worst") else "—")
            f.write(f"| {r['n']} | {r['alpha_deg']:.4f} | [{r['integral_lo']:.3f}, {r['integral_hi']:.3f}] "
                    f"({r['smallest_spoke']}) | {r['bound_theorem']:.3f} ({r['eps_n']:.3f}) | {r['bound_23']:.3f} | "
                    f"≥ {r['ratio_lo']:.4f} | {verdict_text(r)} | {mt} | {tt} |\n")
    print(open(os.path.join(a.out, "table.md")).read())


if __name__ == "__main__":
    main()
