#!/usr/bin/env python3
"""The theorem checks of the main job's verifications (drlab verify --theorems output) as a
Markdown table: one row per input and theorem, one cell per engine — the worst value beside
the bound when the check applied ("holds 1.319 ≤ 1.414", "FAILS ..."; for Theorems 4.1.2 / 4.2.2
the worst lfs'/lfs beside σ, the γ it was evaluated at and the σ the thesis states for the named
augmenter, with "claimed γ ... exceeded" where the augmenter's claimed γ is not met), or "n/a" with the
run's status when a hypothesis was not met. Every number comes from the verify.json files
the summary lists. Usage:

  python3 experiments/theorems_table.py results/main/summary.json > results/main/theorems.md
"""
import json
import os
import sys


def cell(verify_json, name):
    if not os.path.exists(verify_json):
        return "—"
    report = json.load(open(verify_json))
    c = next((c for c in report["checks"] if c["name"] == name), None)
    if c is None:
        return "—"
    d = c["details"]
    if not d.get("applicable", False):
        return "n/a"
    worst = c.get("worst") or {}
    if name == "lemma-2.5.6":
        v = worst.get("distance_over_d1")
        text = "—" if v is None else f"{v:.3f} ≤ 1.414"
    elif name == "lemma-5.5.3":
        text = f"{d['angles_at_most_kappa_hat']} angles ≤ κ̂, {d['case_b']} case (b)"
        if d.get("below_bound_off_segment"):
            text += f", {d['below_bound_off_segment']} below it opposite a midpoint rounded off its segment"
    elif name in ("theorem-4.1.2", "theorem-4.2.2"):
        g = d.get("gamma", {})
        gamma = g.get("gamma_used") if name == "theorem-4.1.2" else g.get("gamma_upper")
        if "ratio" not in worst:
            text = d.get("augmentation", {}).get("problem", "—")
        else:
            # 4.1.2: γ = max{2, max |S|/|S'|} exactly; 4.2.2: the upper end of γ's enclosure.
            rel = "" if name == "theorem-4.1.2" else "≤ "
            text = f"{worst['ratio']:.3g} ≥ σ {d['sigma']:.3g} (γ {rel}{gamma:.3g}"
            if "sigma_at_claimed_gamma" in d:
                text += f"; claimed σ {d['sigma_at_claimed_gamma']:.3g}"
            text += ")"
        if g.get("claim_holds") is False:  # the named algorithm's claimed gamma: a finding
            if g.get("pieces_exceeding_claim") or "gamma_squared_exact" in g:
                text += f"; claimed γ {g.get('claimed_gamma', 5):.4g} exceeded"
            else:
                text += f"; claimed γ {g.get('claimed_gamma', 5):.4g} undecided on {g.get('pieces_undecided')} pieces"
        if d.get("failures"):
            text += "; " + d["failures"][0]
    elif name == "corollary-2.5.7":
        b = d["bound"]
        text = f"{d['steiner_points']} ≤ {b['lower']:.4g} (count/bound ≤ {worst['count_over_bound']:.3g})"
    elif name == "corollary-5.6.1-counts":
        m, t = d["midpoints"], d["circumcenters"]
        text = (f"P_m {m['count']}/bound ≤ {worst['midpoints_over_bound']:.3g}, "
                f"P_t {t['count']}/bound ≤ {worst['circumcenters_over_bound']:.3g} (μ {d['mu']:.3g})")
    elif name in ("corollary-5.5.4", "corollary-5.6.1-angles"):
        b = d["bound"]
        lo = "" if b["min_angle_deg"] is None else f"{b['min_angle_deg']:.4g}° ≤ "
        text = f"{lo}[{worst['min_angle_deg']:.4g}°, {worst['max_angle_deg']:.4g}°] ≤ {b['max_angle_deg']:.4g}°"
    elif name == "mitchell-11":
        text = (f"∫ ≤ {d['integral_lfs_inverse_squared']['upper']:.4g} ≤ {d['left_side']:.4g} "
                f"(ratio ≤ {worst['integral_over_left_side']:.3g}, α {d['alpha_deg']:.3g}°)")
    else:
        text = json.dumps(worst)
    return ("holds " if c["passed"] else "**FAILS** ") + text


def main():
    summary = json.load(open(sys.argv[1]))
    runs = summary["runs"]
    engines = []
    for r in runs:
        if r["engine"] not in engines:
            engines.append(r["engine"])
    inputs = []
    for r in runs:
        if r["input"] not in inputs:
            inputs.append(r["input"])
    names = set()
    for r in runs:
        vj = os.path.join(r["dir"], "verify.json")
        if os.path.exists(vj):
            for c in json.load(open(vj))["checks"]:
                # The per-event checks have their own table (experiments/events_table.py).
                if "theorem" in c.get("details", {}) and not c["details"].get("per_event"):
                    names.add(c["name"])
    print("| input | check | " + " | ".join(engines) + " |")
    print("| --- | --- | " + " | ".join("---" for _ in engines) + " |")
    for name in sorted(names):
        for inp in inputs:
            cells = []
            for e in engines:
                r = next((r for r in runs if r["input"] == inp and r["engine"] == e), None)
                if r is None:
                    cells.append("—")
                    continue
                c = cell(os.path.join(r["dir"], "verify.json"), name)
                if r["status"] != "ok":
                    c += f" ({r['status']})"
                cells.append(c)
            print(f"| {os.path.basename(inp)[:-5]} | `{name}` | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
