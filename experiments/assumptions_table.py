#!/usr/bin/env python3
"""docs/input-assumptions.md's table: for each examples/*.poly, what `drlab info` says
about the thesis's input assumptions (its "assumptions" block, verify/hypotheses/assumptions.h).
Usage: python3 experiments/assumptions_table.py [path/to/drlab]

Every cell comes from the drlab binary's JSON; nothing is typed in."""
import glob
import json
import os
import subprocess
import sys

DRLAB = sys.argv[1] if len(sys.argv) > 1 else "build/drlab"
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
NAMES = ["Assumption 2.2.1", "Assumption 3.2.1", "Assumption 3.3.3", "Assumption 5.4.1"]


def witness(w):
    if not w:
        return ""
    keys = [k for k in ("vertex", "segments", "segment", "uncovered", "degrees", "degree", "product", "ess",
                        "ess_minus_1", "two_minus_ess", "deviation") if k in w]
    if "ess" in w:  # the nearer power of two only
        keys.remove("two_minus_ess" if w["ess"] < 1.5 else "ess_minus_1")
    out = []
    for k in keys:
        v = w[k]
        if isinstance(v, float):
            short = f"{v:.4g}"
            # an essential ratio a rounding away from 1 must not read as 1
            out.append(f"{k} {short if float(short) == v or short not in ('1', '2') else repr(v)}")
        else:
            out.append(f"{k} {v}")
    return " (" + ", ".join(out) + ")"


print("| file | θ* | d | 2.2.1 | 3.2.1 | 3.3.3 | 5.4.1 | first failing part, witness | theorems whose input hypotheses hold |")
print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
for path in sorted(glob.glob(os.path.join(ROOT, "examples", "*.poly"))):
    j = json.loads(subprocess.run([DRLAB, "info", "--json", path], check=True, capture_output=True, text=True).stdout)
    a = {x["name"]: x for x in j["assumptions"]["assumptions"]}
    cells = ["yes" if a[n]["holds"] else "no" for n in NAMES]
    failing = []
    for n in NAMES:
        for p in a[n]["parts"]:
            if not p["holds"] and not p["condition"].startswith("Assumption"):
                failing.append(f"{n.split()[1]}{p['condition'].split()[0]}{witness(p['witness'])}")
                break
    theorems = [t["name"] for t in j["assumptions"]["theorems"] if t["input_hypotheses_hold"]]
    ts = j["assumptions"]["theta_star_deg"]
    print(f"| {os.path.basename(path)} | {'—' if ts is None else f'{ts:.2f}°'} | {j['assumptions']['max_degree']['degree']} | "
          + " | ".join(cells) + f" | {'; '.join(failing) or '—'} | {', '.join(theorems) or 'none'} |")
