#!/usr/bin/env python3
"""Evidence for docs/exact-inputs.md (issue 22, requirement 2): runs the engines with --events on
pythagorean-fans inputs, verifies every run's log (--theorems events; --theorems all adds the output checks), and tabulates, per
per-event check and engine configuration, the verdicts (holds / FAILS / n/a with the unmet
hypothesis / measured / undecided) and the events decided.

    python3 scripts/exact_inputs_evidence.py --drlab build/drlab --seeds 1,2,3 --out /tmp/evidence

Writes OUT/table.md, OUT/summary.json and, per run, OUT/<input>-s<seed>/<config>/ (mesh, run.json,
events.jsonl, verify.json). One run at a time (the machine is shared).
"""
import argparse
import json
import os
import subprocess
import sys
from collections import OrderedDict

EVENT_CHECKS = [
    "claim-2.3.1", "claim-3.3.4", "lemma-3.2.5", "lemma-3.3.6", "lemma-5.3.3", "corollary-5.3.4",
    "lemma-2.5.4", "lemma-5.7.1", "lemma-5.7.2", "claim-6.1.2", "lemma-6.1.4", "theorem-6.1.5",
    "lemma-5.4.3", "theorem-5.4.4", "theorem-6.2.3",
]

# The inputs: the small-angle defaults (theta* in [2, 3] degrees) and the Chapter III setting
# (angle_min >= 45, at most 6 spokes: Assumption 3.2.1 too).
INPUTS = OrderedDict([
    ("small", []),
    ("ch3", ["--set", "angle_min=45", "--set", "spokes_min=4", "--set", "spokes_max=6", "--set", "cols=6",
             "--set", "rows=6", "--set", "levels=6"]),
])

# (name, inputs it runs on, mesh options). kappa for ruppert 0.5 on the small input: Lemma
# 2.5.4 needs kappa < arcsin(1/(2 rho sqrt 2)), rho = 1/(2 sin(theta*/2)) (Theorem 3.3.8), about
# 0.73 degrees at theta* = 2.06; on ch3 (theta* >= 45) Theorem 3.3.8's bound is about 15.7.
# ruppert and ruppert-shells at kappa >= 5 do not terminate on the small input (precision-floor
# after ~10^4 points; docs/exact-inputs.md), so they run there at kappa 0.5 and 1 only.
CONFIGS = [
    ("ruppert k=0.5", ["small"], ["--engine", "ruppert", "--min-angle", "0.5"]),
    ("ruppert-shells k=1", ["small"], ["--engine", "ruppert-shells", "--min-angle", "1"]),
    ("ruppert k=15", ["ch3"], ["--engine", "ruppert", "--min-angle", "15"]),
    ("ruppert k=20", ["ch3"], ["--engine", "ruppert", "--min-angle", "20"]),
    ("ruppert-shells k=20", ["ch3"], ["--engine", "ruppert-shells", "--min-angle", "20"]),
    ("adaptive k^=25", ["small", "ch3"], ["--engine", "adaptive", "--min-angle", "25"]),
    ("adaptive-shells k^=25", ["small", "ch3"], ["--engine", "adaptive-shells", "--min-angle", "25"]),
    ("miller midpoint k^=25", ["small", "ch3"], ["--engine", "miller", "--miller-split", "midpoint", "--min-angle", "25"]),
    ("miller shells k^=25", ["small"], ["--engine", "miller", "--min-angle", "25"]),
    # The explicit exact option: shells at U 2^k, U the input's own length unit (its sidecar's
    # properties.shell_unit; "UNIT" below is replaced by it).
    ("ruppert-shells U k=1", ["small"], ["--engine", "ruppert-shells", "--min-angle", "1", "--shell-unit", "UNIT"]),
    ("ruppert-shells U k=20", ["ch3"], ["--engine", "ruppert-shells", "--min-angle", "20", "--shell-unit", "UNIT"]),
    ("adaptive-shells U k^=25", ["small", "ch3"],
     ["--engine", "adaptive-shells", "--min-angle", "25", "--shell-unit", "UNIT"]),
    ("miller shells U k^=25", ["small"], ["--engine", "miller", "--min-angle", "25", "--shell-unit", "UNIT"]),
    ("adaptive+bra-all k^=25", ["small"], ["--engine", "adaptive", "--augment", "bra-all", "--min-angle", "25"]),
    ("adaptive+fsa-all k^=25", ["small"], ["--engine", "adaptive", "--augment", "fsa-all", "--min-angle", "25"]),
    ("adaptive+bra-all U k^=25", ["small", "ch3"],
     ["--engine", "adaptive", "--augment", "bra-all", "--augment-unit", "UNIT", "--min-angle", "25"]),
]


def run(cmd, **kw):
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, **kw)
    return r


def events_of(check):
    d = check.get("details", {})
    if "events_checked" in d:
        return d["events_checked"]
    n = 0
    for c in d.get("cases", []) or []:
        n += c.get("events", 0) or 0
    return n


def reason(check):
    u = check.get("unmet")
    r = ""
    if u:
        r = u.get("hypothesis") or u.get("requires") or "?"
    else:
        r = check.get("details", {}).get("hypothesis_not_met", "")
    return r.split(" (")[0]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--drlab", default="build/drlab")
    ap.add_argument("--seeds", default="1,2,3")
    ap.add_argument("--out", required=True)
    ap.add_argument("--time-limit", default="120")
    # "events": the per-event checks only (the output checks certify integrals: minutes a run)
    ap.add_argument("--theorems", default="events")
    a = ap.parse_args()
    seeds = [int(s) for s in a.seeds.split(",")]
    os.makedirs(a.out, exist_ok=True)
    # table[config][check] = {"verdicts": {verdict(reason): count}, "events": decided events}
    table = OrderedDict()
    runs = []
    for inp, extra in INPUTS.items():
        for seed in seeds:
            stem = os.path.join(a.out, f"{inp}-s{seed}")
            os.makedirs(stem, exist_ok=True)
            poly = stem + "/input.poly"
            r = run([a.drlab, "generate", "pythagorean-fans", *extra, "--seed", str(seed), "--out", poly])
            if r.returncode != 0:
                sys.exit(r.stderr)
            unit = repr(json.load(open(stem + "/input.json"))["properties"]["shell_unit"])
            for name, on, opts in CONFIGS:
                if inp not in on:
                    continue
                opts = [unit if o == "UNIT" else o for o in opts]
                d = os.path.join(stem, name.replace(" ", "_").replace("^", "h").replace("=", ""))
                r = run([a.drlab, "mesh", poly, *opts, "--events", "--quiet", "--time-limit", a.time_limit, "--max-steiner", "20000", "--out", d])
                if r.returncode != 0:
                    print("mesh failed:", name, inp, seed, r.stderr, file=sys.stderr)
                    continue
                status = json.load(open(d + "/run.json")).get("status")
                cmd = [a.drlab, "verify", d + "/domain.poly", d + "/mesh", "--events", d + "/events.jsonl",
                       "--theorems", a.theorems, "--out", d + "/verify.json"]
                if os.path.exists(d + "/augmented.poly"):
                    aug = [o for o in opts if o in ("bra", "bra-all", "fsa", "fsa-all")]  # noqa
                    cmd += ["--augmented", d + "/augmented.poly", "--augmenter", aug[0]]
                r = run(cmd)
                if not os.path.exists(d + "/verify.json"):
                    print("verify failed:", name, inp, seed, r.stderr, file=sys.stderr)
                    continue
                rep = json.load(open(d + "/verify.json"))
                key = f"{name} [{inp}]"
                row = table.setdefault(key, OrderedDict())
                nev = sum(1 for _ in open(d + "/events.jsonl"))
                runs.append({"input": inp, "seed": seed, "config": name, "status": status, "log_lines": nev,
                             "dir": d})
                for c in rep["checks"]:
                    if c["name"] not in EVENT_CHECKS and c["name"] != "event-replay":
                        continue
                    v = c["verdict"]
                    label = v if v in ("holds", "FAILS", "undecided") else f"{v}: {reason(c)}"
                    cell = row.setdefault(c["name"], {"verdicts": {}, "events": 0, "runs": 0})
                    cell["verdicts"][label] = cell["verdicts"].get(label, 0) + 1
                    cell["runs"] += 1
                    if v in ("holds", "FAILS"):
                        cell["events"] += events_of(c)
                print(f"{inp} s{seed} {name}: {status}, {nev} log lines", file=sys.stderr)
    json.dump({"seeds": seeds, "runs": runs, "table": table}, open(a.out + "/summary.json", "w"), indent=1)
    with open(a.out + "/table.md", "w") as f:
        for inp in INPUTS:
            configs = [k for k in table if k.endswith(f"[{inp}]")]
            f.write(f"\n#### input `{inp}` (seeds {a.seeds})\n\n")
            f.write("| check | " + " | ".join(c[: -len(inp) - 3] for c in configs) + " |\n")
            f.write("| --- |" + " --- |" * len(configs) + "\n")
            for chk in ["event-replay"] + EVENT_CHECKS:
                cells = []
                for cfg in configs:
                    cell = table[cfg].get(chk)
                    if not cell:
                        cells.append("")
                        continue
                    vs = "; ".join(f"{k} ×{n}" for k, n in sorted(cell["verdicts"].items()))
                    if cell["events"]:
                        vs += f" **{cell['events']} ev**"
                    cells.append(vs)
                f.write(f"| `{chk}` | " + " | ".join(cells) + " |\n")
    print(open(a.out + "/table.md").read())


if __name__ == "__main__":
    main()
