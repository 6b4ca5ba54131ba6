#!/usr/bin/env python3
"""The thesis's failure inputs (§2.4, Figures 5-8) through the engines, as the engines issue
states its claims: which runs end in a budget or the precision floor, which terminate, and
the shrink ratio per cycle the diagnostics measure. Optionally Lake Superior (Figure 30).

Writes results/failure-inputs/summary.json (schema drlab.failure-inputs/1) and prints the
same rows as a Markdown table. Every number comes from the runs' run.json files; nothing is
typed in. The summary carries the `context` of the drlab that made the runs (taken from their
run.json, schema drlab.run/2: version, revision, compiler, host, date). Usage:

  python3 experiments/failure_inputs.py [--drlab build/drlab] [--out results/failure-inputs]
                                        [--superior ../shared/data/superior.poly]
"""
import argparse
import json
import os
import subprocess
import sys

# (label, family, generator settings, mesh flags)
INPUTS = [
    ("ping-pong (Fig. 5)", "ping-pong", [], []),
    ("spiral (Fig. 6)", "spiral", [], []),
    ("recursion-1 (Fig. 7), in its box", "recursion-1", [], []),
    ("recursion-1, hull closed by segments", "recursion-1", ["box=false"], ["--domain", "hull"]),
    # The same under the closed diametral disc: the origin lies exactly on the closing edge's
    # diametral circle (S6 is perpendicular to S0), so only this disc sees it as encroaching.
    ("recursion-1, hull closed by segments, closed disc", "recursion-1", ["box=false"],
     ["--domain", "hull", "--disc", "closed"]),
    ("recursion-1, S0's midpoint given", "recursion-1", ["s0_midpoint=true"], []),
    ("recursion-2 (Fig. 8)", "recursion-2", [], []),
]
# (input family label prefix, engine, kappa) — the claims of section 2.4, then the terminating engines.
RUNS = [
    ("ping-pong", "ruppert", k) for k in (5, 20.7, 30)
] + [
    ("spiral", "ruppert", k) for k in (5, 20.7, 30)
] + [
    ("recursion-1 (Fig. 7)", "ruppert", k) for k in (2.5, 7)
] + [
    ("recursion-1, hull closed by segments", "ruppert", k) for k in (2.5, 7)
] + [
    ("recursion-1, hull closed by segments, closed disc", "ruppert", k) for k in (2.5, 7)
] + [
    ("recursion-1, S0", "ruppert", k) for k in (2.5, 6.9, 7)
] + [
    ("recursion-2", "ruppert", k) for k in (20, 31)
] + [
    (label, engine, k) for label in ("ping-pong", "spiral", "recursion-1 (Fig. 7)", "recursion-2")
    for engine, k in (("ruppert-shells", 20.7), ("adaptive-shells", 26.45), ("miller", 26.45))
]


def run(cmd):
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if r.returncode not in (0,):
        sys.exit(f"failed ({r.returncode}): {' '.join(cmd)}\n{r.stdout}")
    return r.stdout


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--drlab", default="build/drlab")
    ap.add_argument("--out", default="results/failure-inputs")
    ap.add_argument("--superior", help="path to superior.poly (Lake Superior, Figure 30); optional")
    ap.add_argument("--superior-box", default="0.1",
                    help="Lake Superior is meshed as the thesis does, in a rectangle (--domain hull --box M); "
                         "its margin is not given there: experiments/lake_superior_domains.py sweeps it")
    ap.add_argument("--time-limit", default="1", help="budget per run, seconds (every failure input reaches its end well within 2 s)")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    polys = {}
    for label, family, sets, flags in INPUTS:
        path = os.path.join(a.out, label.split(" (")[0].replace(" ", "_").replace(",", "").replace("'", "") + ".poly")
        cmd = [a.drlab, "generate", family, "--out", path]
        for s in sets:
            cmd += ["--set", s]
        run(cmd)
        polys[label] = (path, flags)
    rows = []
    for prefix, engine, kappa in RUNS:
        label = prefix if prefix in polys else next(l for l in polys if l.startswith(prefix))
        path, flags = polys[label]
        d = os.path.join(a.out, "runs", f"{os.path.basename(path)[:-5]}-{engine}-{kappa}")
        run([a.drlab, "mesh", path, "--engine", engine, "--min-angle", str(kappa), "--time-limit", a.time_limit,
             "--quiet", "--out", d] + flags)
        rows.append(summarize(label, engine, kappa, d))
    if a.superior:
        for engine, kappa, extra in (("adaptive-shells", 26.45, []), ("adaptive", 26.45, ["--augment", "bra-all"])):
            d = os.path.join(a.out, "runs", f"superior-{engine}-{'-'.join(extra) or 'plain'}")
            run([a.drlab, "mesh", a.superior, "--engine", engine, "--min-angle", str(kappa), "--quiet", "--out", d,
                 "--domain", "hull", "--box", a.superior_box] + extra)
            rows.append(summarize(f"Lake Superior in a box of margin {a.superior_box} (--domain hull)"
                                  + (" --augment bra-all" if extra else ""), engine, kappa, d))
    with open(os.path.join(a.out, "summary.json"), "w") as f:
        json.dump({"schema": "drlab.failure-inputs/1",
                   "context": run_context(rows[0]["dir"]) if rows else None,
                   "description": "thesis failure inputs (section 2.4) through the engines; one row per run",
                   "rows": rows}, f, indent=1)
        f.write("\n")
    print("| input | engine | κ | status | vertices | time (s) | shrink per cycle | smallest angle |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    for r in rows:
        ratio = "—" if r["shrink_ratio_per_cycle"] is None else f"{r['shrink_ratio_per_cycle']:.3f}"
        print(f"| {r['input']} | {r['engine']} | {r['kappa_deg']} | {r['status']} | {r['vertices']} | "
              f"{r['engine_seconds']:.3f} | {ratio} | {r['min_angle_deg']:.2f}° |")


def run_context(d):
    """The envelope context of a run's run.json (drlab.run/2 onwards; None before)."""
    return json.load(open(os.path.join(d, "run.json"))).get("context")


def summarize(label, engine, kappa, d):
    j = json.load(open(os.path.join(d, "run.json")))
    rep = j["engine_report"]
    cycle = rep.get("diagnostics", {}).get("cycle")
    return {"input": label, "engine": engine, "kappa_deg": kappa, "status": j["status"],
            "vertices": j["counts"]["output_vertices"], "engine_seconds": j["timings_s"]["engine"],
            "rejected_circumcenters": rep.get("rejected_circumcenters"),
            "shrink_ratio_per_cycle": None if not cycle else cycle["shrink_ratio_per_cycle"],
            "min_angle_deg": rep["angles_deg"]["min"], "max_angle_deg": rep["angles_deg"]["max"], "dir": d}


if __name__ == "__main__":
    main()
