#!/usr/bin/env python3
"""Lake Superior (Figure 30) under both domains (issue #9): the thesis meshes Ω, the convex
hull of its 522-vertex input, which is the 518-vertex coastline (with its six islands) in a
bounding rectangle, meshed whole; Triangle's regions domain meshes only the water. The margin
of the rectangle is not given in the thesis, so it is a parameter here, swept.

For each engine of Figure 30 — (b) adaptive-shells, (a) Algorithm 2 then adaptive (`--augment
bra-all`), both at κ̂ = 26.45° (arcsin 2^{-7/6}) — and each domain, runs `drlab mesh`, then
`drlab verify DIR/domain.poly DIR/mesh` with the run's guarantee (as scripts/main.sh does), and
records vertices, triangles, status, verification and the angle range beside the thesis's
counts (1750 for (b), 6007 for (a)). Every number comes from the runs' own files.

Writes OUT/summary.json (schema drlab.lake-superior-domains/1, with the drlab `context` of the
runs) and OUT/table.md, and prints the table. Usage:

  python3 experiments/lake_superior_domains.py --superior ../shared/data/superior.poly
      [--drlab build/drlab] [--out results/lake-superior-domains] [--margins 0.02,0.05,0.1,0.25,0.5,1]
"""
import argparse
import json
import os
import shutil
import subprocess
import sys

ENGINES = [  # (label, engine, extra flags, thesis's vertex count)
    ("Fig. 30(b) adaptive-shells", "adaptive-shells", [], 1750),
    ("Fig. 30(a) Algorithm 2 + adaptive", "adaptive", ["--augment", "bra-all"], 6007),
]
KAPPA = "26.45"


def run(cmd, ok=(0,)):
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if r.returncode not in ok:
        sys.exit(f"failed ({r.returncode}): {' '.join(cmd)}\n{r.stdout}")
    return r.returncode


def verify_args(run_json):
    g = run_json["guarantee"]
    args = ["--constrained"] if g["verify_mode"] == "constrained" else ["--disc", run_json["parameters"]["disc"]]
    # No slack: numbers of degrees go to the angles check (exact); the adaptive engines' closed-form
    # bounds are decided exactly by corollary-5.5.4 / corollary-5.6.1-angles (run.json beside the mesh).
    if run_json["status"] == "ok":
        if g.get("theorem") == "adaptive":
            args += ["--theorems", "corollary-5.5.4,corollary-5.6.1-angles"]
        else:
            if g["min_angle_deg"] is not None:
                args += ["--min-angle", repr(g["min_angle_deg"])]
            if g["max_angle_deg"] is not None:
                args += ["--max-angle", repr(g["max_angle_deg"])]
    return args


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--superior", required=True, help="path to superior.poly (../shared/data/superior.poly)")
    ap.add_argument("--drlab", default="build/drlab")
    ap.add_argument("--out", default="results/lake-superior-domains")
    ap.add_argument("--margins", default="0.02,0.05,0.1,0.25,0.5,1",
                    help="box margins, in units of the coastline's larger bounding-box side")
    ap.add_argument("--time-limit", default="60")
    a = ap.parse_args()
    margins = [float(m) for m in a.margins.split(",")]
    domains = [("regions", None), ("hull", None)] + [(d, m) for m in margins for d in ("regions", "hull")]
    rows = []
    for label, engine, extra, thesis in ENGINES:
        for kind, margin in domains:
            name = f"{engine}{'-' + '-'.join(extra).strip('-') if extra else ''}-{kind}" + \
                   (f"-box{margin:g}" if margin is not None else "")
            d = os.path.join(a.out, "runs", name)
            # A run's directory holds that run only (drlab mesh refuses one with this script's
            # verify.json of an earlier run in it): start it afresh.
            shutil.rmtree(d, ignore_errors=True)
            flags = ["--domain", kind] + (["--box", repr(margin)] if margin is not None else [])
            print(f"{label}: --domain {kind}" + (f" --box {margin:g}" if margin is not None else ""), file=sys.stderr)
            run([a.drlab, "mesh", a.superior, "--engine", engine, "--min-angle", KAPPA, "--time-limit", a.time_limit,
                 "--quiet", "--out", d] + extra + flags)
            j = json.load(open(os.path.join(d, "run.json")))
            vargs = verify_args(j)
            rc = run([a.drlab, "verify", os.path.join(d, "domain.poly"), os.path.join(d, "mesh"), "--out",
                      os.path.join(d, "verify.json")] + vargs, ok=(0, 1))
            dom = j["domain"]
            rows.append({
                "figure": label, "engine": engine, "flags": extra, "kappa_deg": float(KAPPA),
                "domain": kind, "box_margin": margin,
                "meshed_points": j["counts"]["input_points"] + dom["box_points_added"],
                "meshed_segments": j["counts"]["input_segments"] + dom["box_points_added"] + dom["hull_segments_added"],
                "holes_ignored": dom["holes_ignored"],
                "status": j["status"], "vertices": j["counts"]["output_vertices"],
                "triangles": j["counts"]["output_triangles"],
                "min_angle_deg": j["engine_report"]["angles_deg"]["min"],
                "max_angle_deg": j["engine_report"]["angles_deg"]["max"],
                "verify_args": vargs, "verifies": rc == 0, "thesis_vertices": thesis, "dir": d})
    os.makedirs(a.out, exist_ok=True)
    summary = {"schema": "drlab.lake-superior-domains/1",
               "description": "Lake Superior (Figure 30) meshed under the regions and hull domains, with and "
                              "without a bounding rectangle of several margins; one row per run",
               "context": json.load(open(os.path.join(rows[0]["dir"], "run.json"))).get("context"),
               "input": a.superior, "rows": rows}
    with open(os.path.join(a.out, "summary.json"), "w") as f:
        json.dump(summary, f, indent=1)
        f.write("\n")
    lines = ["| run (κ̂ = 26.45°) | domain | box margin | PSLG meshed (points / segments) | status | verifies | "
             "vertices | thesis | min / max angle |",
             "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for r in rows:
        lines.append(f"| {r['figure']} | {r['domain']} | {'—' if r['box_margin'] is None else format(r['box_margin'], 'g')} | "
                     f"{r['meshed_points']} / {r['meshed_segments']} | {r['status']} | {'yes' if r['verifies'] else 'NO'} | "
                     f"{r['vertices']} | {r['thesis_vertices']} | {r['min_angle_deg']:.2f}° / {r['max_angle_deg']:.2f}° |")
    table = "\n".join(lines) + "\n"
    with open(os.path.join(a.out, "table.md"), "w") as f:
        f.write(table)
    # The same vertex counts, one row per run and domain, one column per margin (README).
    heads = ["no box"] + [f"box {m:g}" for m in margins]
    compact = ["| vertices (κ̂ = 26.45°) | domain | " + " | ".join(heads) + " | thesis |",
               "| --- | --- | " + " | ".join("---" for _ in heads) + " | --- |"]
    for label, engine, extra, thesis in ENGINES:
        for kind in ("regions", "hull"):
            cells = []
            for m in [None] + margins:
                r = next(r for r in rows if r["figure"] == label and r["domain"] == kind and r["box_margin"] == m)
                cell = str(r["vertices"]) + ("" if r["status"] == "ok" else f" ({r['status']})")
                cells.append(cell + ("" if r["verifies"] else " NOT VERIFIED"))
            compact.append(f"| {label} | {kind} | " + " | ".join(cells) + f" | {thesis} |")
    compact_text = "\n".join(compact) + "\n"
    with open(os.path.join(a.out, "table_compact.md"), "w") as f:
        f.write(compact_text)
    print(table, end="")
    print()
    print(compact_text, end="")


if __name__ == "__main__":
    main()
