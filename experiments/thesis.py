#!/usr/bin/python3
"""The thesis suite's results, tabulated: figure data and the claims table (issue #13).

    build/drlab suite experiments/thesis.json --out results/thesis
    /usr/bin/python3 experiments/thesis.py results/thesis

reads DIR/summary.json (drlab.suite-summary/1) and every case's case.json
(drlab.suite-case/1) and writes

    DIR/figures.json   drlab.thesis-figures/1: per figure, the series our runs measured
    DIR/claims.json    drlab.thesis-claims/1: every claim -- where in the thesis, its value,
                       our value, "reproduced" or "differs", and why
    DIR/claims.md      the same as a Markdown table (stdout too)
    DIR/tables.md      the empirical tables: Steiner points and minimum angle against kappa per
                       engine, the largest terminating kappa per input and engine (bisection),
                       the worst grading ratio beside each theorem's constant

Every "ours" value is computed here from the suite's JSON; the thesis's values are quoted
with their place. A claim that does not reproduce is listed with its evidence, never dropped.
Unknown fields are ignored; an unknown schema is an error (exit 2).
"""
import argparse
import collections
import json
import math
import os
import subprocess
import sys

SUMMARY_SCHEMA = "drlab.suite-summary/1"
CASE_SCHEMA = "drlab.suite-case/1"


def fail(msg):
    print("thesis.py: " + msg, file=sys.stderr)
    sys.exit(2)


def load(path, schema):
    try:
        with open(path) as f:
            j = json.load(f)
    except (OSError, ValueError) as e:
        fail("%s: %s" % (path, e))
    if j.get("schema") != schema:
        fail("%s: schema %r, expected %r" % (path, j.get("schema"), schema))
    return j


def cases_of(root):
    summary = load(os.path.join(root, "summary.json"), SUMMARY_SCHEMA)
    cases = []
    for row in summary["cases"]:
        c = load(os.path.join(root, "cases", row["id"], "case.json"), CASE_SCHEMA)
        c["_dir"] = os.path.join(root, "cases", row["id"])
        cases.append(c)
    return summary, cases


def study(cases, name):
    return [c for c in cases if c.get("study") == name]


def input_label(c):
    i = c["input"]
    if "file" in i:
        return os.path.basename(i["file"])
    params = ",".join("%s=%s" % (k, v) for k, v in sorted(i.get("params", {}).items()))
    label = i["generator"] + ("(" + params + ")" if params else "")
    return label + ("#%d" % i["seed"] if i.get("seed") else "")


def metric(c, *path, default=None):
    v = c.get("metrics", {})
    for p in path:
        if not isinstance(v, dict) or p not in v or v[p] is None:
            return default
        v = v[p]
    return v


def angles(c):
    """(min, max) angle of the case's mesh: run.json's for the refinement engines, else the
    runner's own from the mesh files."""
    a = metric(c, "angles_deg") or metric(c, "mesh_angles_deg") or {}
    return a.get("min"), a.get("max")


def alpha_deg(theta_deg, kappa_hat_deg):
    """Corollary 5.6.1 / Figure 26: min(kappa-hat, arctan(sin theta* / (2 - cos theta*)))."""
    t = math.radians(theta_deg)
    return min(kappa_hat_deg, math.degrees(math.atan(math.sin(t) / (2 - math.cos(t)))))


def fit_exponent(xs, ys):
    """Least-squares slope of log y against log x."""
    pts = [(math.log(x), math.log(y)) for x, y in zip(xs, ys) if x > 0 and y > 0]
    if len(pts) < 2:
        return None
    mx = sum(p[0] for p in pts) / len(pts)
    my = sum(p[1] for p in pts) / len(pts)
    sxx = sum((p[0] - mx) ** 2 for p in pts)
    if sxx == 0:
        return None
    return sum((p[0] - mx) * (p[1] - my) for p in pts) / sxx


def linear_fit(xs, ys):
    """Least squares y = a + b x: (a, b, R^2), or None for fewer than three points."""
    n = len(xs)
    if n < 3:
        return None
    mx, my = sum(xs) / n, sum(ys) / n
    sxx = sum((x - mx) ** 2 for x in xs)
    syy = sum((y - my) ** 2 for y in ys)
    if sxx == 0 or syy == 0:
        return None
    b = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx
    a = my - b * mx
    r2 = 1 - sum((y - a - b * x) ** 2 for x, y in zip(xs, ys)) / syy
    return a, b, r2


# "Grows in proportion to x" on a finite grid: a positive slope of the least-squares line y = a
# + b x, which explains the data (R^2 >= LINEAR_R2); the offset a is what other features of the
# input contribute. One criterion for every such claim, fixed before looking at any run.
LINEAR_R2 = 0.98


def linear_growth(xs, ys):
    fit = linear_fit(xs, ys)
    if fit is None:
        return False, "fewer than three points"
    a, b, r2 = fit
    return b > 0 and r2 >= LINEAR_R2, "y = %.4g + %.4g x, R² = %.4f" % (a, b, r2)


class Claims:
    def __init__(self):
        self.rows = []

    def add(self, cid, where, claim, thesis, ours, reproduced, why, evidence=None):
        self.rows.append({"id": cid, "where": where, "claim": claim, "thesis": thesis, "ours": ours,
                          "verdict": "reproduced" if reproduced else "differs", "explanation": why,
                          "evidence": evidence or {}})


def figure_1(cases, figs, claims):
    cdt = study(cases, "figure-1-cdt")
    quality = study(cases, "figure-1-quality")
    rows = []
    for c in cdt + quality:
        rows.append({"input": input_label(c), "engine": c["engine"], "outcome": c["outcome"], "case": c["id"],
                     "vertices": metric(c, "counts", "output_vertices"),
                     "min_angle_deg": angles(c)[0], "max_angle_deg": angles(c)[1]})
    figs["figure-1"] = {"what": "angle extremes of a constrained Delaunay mesh and a quality mesh of a Lake-Superior-like "
                                "domain", "runs": rows}
    for c in cdt:
        mn, mx = angles(c)
        claims.add("figure-1-cdt-angles", "Figure 1 (§1.2)", "a Delaunay mesh of Lake Superior has minimum angle around "
                   "0.9° and maximum around 177°", "0.9°, 177°", "%.2f°, %.2f°" % (mn, mx),
                   abs(mn - 0.9) <= 0.5 and abs(mx - 177) <= 2,
                   "our domain is the lake generator's synthetic coastline (%d vertices, θ* = %.2f°), not the "
                   "thesis's data; a CDT's extremes depend on how the coastline is sampled" %
                   (metric(c, "counts", "input_points"), metric(c, "guarantee", "theta_star_deg", default=float("nan"))),
                   {"case": c["id"]})
    for c in quality:
        mn, mx = angles(c)
        ok = c["outcome"] == "ok" and mn > 14 and mx < 125
        if ok:
            why = "%s at κ̂ = %s° on the lake-like domain, verified" % (c["engine"], c["options"].get("min_angle"))
        else:
            missed = ([] if mn > 14 else ["the smallest angle %.2f° is not above 14°" % mn]) + \
                     ([] if mx < 125 else ["the largest angle %.2f° is not below 125°" % mx])
            why = ("; ".join(missed) + " on the lake generator's coastline; the thesis's numbers describe its mesh of the "
                   "real lake, and §5.5's bound for this engine is %.2f°, which the verifier certified" %
                   metric(c, "guarantee", "max_angle_deg", default=float("nan")))
        claims.add("figure-1-quality-angles", "Figure 1 (§1.2)", "a quality Delaunay mesh of the domain has all angles "
                   "greater than 14° and less than 125°", "> 14°, < 125°", "%.2f°, %.2f° (%s, %s)" %
                   (mn, mx, c["engine"], c["outcome"]), ok, why, {"case": c["id"]})


def figures_5_8(cases, figs, claims):
    runs = study(cases, "figures-5-8-ruppert") + study(cases, "figures-5-8-adaptive")
    figure_of = {"ping-pong": "Figure 5", "spiral": "Figure 6", "recursion-1": "Figure 7", "recursion-2": "Figure 8"}
    rows = []
    for c in runs:
        d = metric(c, "diagnostics") or {}
        cycle = d.get("cycle") or {}
        samples = d.get("shortest_subsegment_samples") or []
        rows.append({"input": input_label(c), "figure": figure_of.get(c["input"].get("generator")),
                     "engine": c["engine"], "kappa_deg": c["options"].get("min_angle"), "outcome": c["outcome"],
                     "vertices": metric(c, "counts", "output_vertices"),
                     "shrink_ratio_per_cycle": cycle.get("shrink_ratio_per_cycle"),
                     "shortest_subsegment": [{"step": s.get("step"), "length": s.get("length")} for s in samples]})
    figs["figures-5-8"] = {"what": "the shortest subsegment against step on the failure inputs, per engine", "runs": rows}
    for r in rows:
        fig = r["figure"]
        if r["engine"] == "ruppert" and fig in ("Figure 5", "Figure 6", "Figure 7"):
            halving = r["shrink_ratio_per_cycle"]
            ok = r["outcome"] in ("precision-floor", "budget-exhausted") and halving == 0.5
            claims.add("%s-ruppert-cycle" % r["input"], fig + " (§2.4)", "the Delaunay Refinement Algorithm does not "
                       "terminate: the configuration is scaled in half each cycle", "ratio 1/2 per cycle, no termination",
                       "%s, ratio %s" % (r["outcome"], halving), ok,
                       "the run ends at the precision floor with the cycle detected at ratio 0.5" if ok else
                       "the run %s (shrink ratio %s)" % (r["outcome"], halving), {"vertices": r["vertices"]})
        if r["engine"] == "ruppert" and fig == "Figure 8":
            ok = r["outcome"] == "ok"
            claims.add("recursion-2-ruppert-20.7", "Figure 8 (§2.4)", "Refinement Recursion (II) needs κ > π/6: at κ = "
                       "20.7° the Delaunay Refinement Algorithm terminates", "terminates at 20.7°", r["outcome"], ok,
                       "the endpoint triangle's angle π/6 + O(ε) is not attacked below 30°", {})
        if r["engine"] in ("ruppert-shells", "adaptive-shells", "miller") and fig:
            ok = r["outcome"] == "ok"
            claims.add("%s-%s-terminates" % (r["input"], r["engine"]), fig + " (§4.1, §6.1, §6.2)",
                       "concentric-shell splitting (and the algorithms built on it) terminate on the failure inputs",
                       "terminates", "%s: %s, %s vertices" % (r["engine"], r["outcome"], r["vertices"]), ok,
                       "ended ok and verified" if ok else "did not end ok", {})


def recursion_1_threshold(summary, cases, figs, claims):
    """Figure 7's threshold: the grid study's runs, the bisection's bracket, and the closed form
    of the triangle whose smallest angle the bracket meets, from the generated lengths."""
    rows = [{"s0_midpoint": c["input"]["params"]["s0_midpoint"], "kappa_deg": c["options"]["min_angle"],
             "outcome": c["outcome"], "vertices": metric(c, "counts", "output_vertices")}
            for c in study(cases, "recursion-1-threshold")]
    rows.sort(key=lambda r: (r["s0_midpoint"], r["kappa_deg"]))
    by_id = {c["id"]: c for c in cases}
    thesis = math.degrees(math.asin(1 / math.sqrt(73)))
    searches = []
    for b in summary.get("bisections") or []:
        if b.get("study") != "recursion-1-bisect":
            continue
        s0 = b["input"]["params"]["s0_midpoint"]
        row = {"s0_midpoint": s0, "status": b["status"], "terminating_deg": b["terminating"], "failing_deg": b["failing"],
               "probes": b["probes"], "closed_form_deg": None, "mesh_min_angle_deg": None, "triangle": None}
        ok_probe = next((p for p in b["probes"] if p["value"] == b["terminating"]), None)
        c = by_id.get(ok_probe["id"]) if ok_probe else None
        if c is not None:
            # Where refinement stops just below the switch, the skinny triangle it would attack next
            # is the mesh's smallest angle.
            row["mesh_min_angle_deg"] = angles(c)[0]
            try:
                lengths = json.load(open(os.path.join(c["_dir"], "input.json")))["properties"]["lengths"]
            except (OSError, ValueError, KeyError):
                lengths = None
            if lengths:
                l0, l6 = lengths[0], lengths[6]
                if s0:
                    # S0's midpoint m0 = (|S0|/2, 0), S6's midpoint and endpoint (0, -|S6|/2), (0, -|S6|):
                    # the angle at m0 is arctan(2|S6|/|S0|) - arctan(|S6|/|S0|).
                    row["closed_form_deg"] = math.degrees(math.atan(2 * l6 / l0) - math.atan(l6 / l0))
                    row["triangle"] = "S0's midpoint, S6's midpoint, S6's endpoint"
                else:
                    # The input's own triangle: S0's endpoint (|S0|, 0), the apex, S6's endpoint (0, -|S6|).
                    row["closed_form_deg"] = math.degrees(math.atan(l6 / l0))
                    row["triangle"] = "S0's endpoint, the apex, S6's endpoint"
        searches.append(row)
    figs["recursion-1-threshold"] = {"what": "Figure 7's input under ruppert: a kappa grid, and the bisection on kappa "
                                             "with the closed form of the triangle that decides it",
                                     "thesis_deg": thesis, "runs": rows, "bisections": searches}
    for r in searches:
        tag = "s0" if r["s0_midpoint"] else "plain"
        lo, hi, cf = r["terminating_deg"], r["failing_deg"], r["closed_form_deg"]
        bracketed = r["status"] == "bracketed" and lo is not None and hi is not None
        agrees = bracketed and cf is not None and lo <= cf < hi
        claims.add("recursion-1-threshold-%s" % tag, "Figure 7 (§2.4, §3.2)",
                   "on Refinement Recursion (I) the algorithm does not terminate unless κ <= arcsin(1/√73)%s" %
                   (" (S0's midpoint given)" if r["s0_midpoint"] else ""), "%.2f°" % thesis,
                   "switch in [%s°, %s°] by bisection (%d probes); closed form %s = %s°" %
                   ("%.4f" % lo if lo is not None else "?", "%.4f" % hi if hi is not None else "?", len(r["probes"]),
                    "arctan(2|S6|/|S0|) − arctan(|S6|/|S0|)" if r["s0_midpoint"] else "arctan(|S6|/|S0|)",
                    "%.4f" % cf if cf is not None else "?"),
                   bracketed and hi <= thesis + 0.005 and lo >= thesis - 0.005,
                   ("the bisection's bracket %s the closed form: the triangle that decides termination on the generated "
                    "input is %s (its smallest angle, %.4f°, is the terminating mesh's smallest), not Figure 7(b)'s "
                    "skinny triangle of angle arcsin((1 + 8ε)/√73)" %
                    ("contains" if agrees else "does not contain", r["triangle"], r["mesh_min_angle_deg"] or float("nan")))
                   if bracketed else "the bisection did not bracket a switch: %s" % r["status"],
                   {"bisection": {k: r[k] for k in ("status", "terminating_deg", "failing_deg")},
                    "closed_form_deg": cf, "mesh_min_angle_deg": r["mesh_min_angle_deg"],
                    "closed_form_in_bracket": agrees})


def verify_report(c):
    """The case's verify.json (drlab.verify/2) beside its case.json, or None: what a check reports in
    nested objects (case.json keeps only the scalars)."""
    try:
        with open(os.path.join(c["_dir"], "verify.json")) as f:
            return json.load(f)
    except (OSError, ValueError, KeyError):
        return None


def check_verdict(c, name):
    """The verifier's verdict of check `name` on case c (holds / FAILS / n/a / measured / undecided), or
    "not run"."""
    for chk in (verify_report(c) or {}).get("checks") or []:
        if chk.get("name") == name:
            return chk.get("verdict", "not run")
    return "not run"


def check_unmet(c, name):
    """The hypothesis an n/a or measured check names, or None."""
    for chk in (verify_report(c) or {}).get("checks") or []:
        if chk.get("name") == name:
            return (chk.get("unmet") or {}).get("hypothesis")
    return None


def check_details(c, name):
    v = verify_report(c) or {}
    for chk in v.get("checks") or []:
        if chk.get("name") == name:
            return chk.get("details") or {}
    return None


def figures_16_18(cases, figs, claims):
    rows = []
    for c in study(cases, "figures-16-18-augmenters"):
        checks = metric(c, "checks") or {}
        aug = metric(c, "augment") or {}
        if aug.get("points") is None:  # cdt has no engine report of them: the added vertices
            iv, ov = metric(c, "counts", "input_points"), metric(c, "counts", "output_vertices")
            aug = {"points": None if iv is None or ov is None else ov - iv}
        t412, t422 = checks.get("theorem-4.1.2") or {}, checks.get("theorem-4.2.2") or {}
        gamma = (check_details(c, "theorem-4.2.2") or {}).get("gamma") or {}
        label = input_label(c)
        rows.append({"input": label, "tag": "augment-demo" if label.startswith("augment-demo") else
                     os.path.splitext(label)[0], "case": c["id"],
                     "augmenter": c["options"].get("augment"), "outcome": c["outcome"],
                     "augmenting_points": aug.get("points"), "augmented_segments": aug.get("augmented_segments"),
                     "theorem_4_1_2": {"applicable": t412.get("applicable"), "passed": t412.get("passed"),
                                       "worst_ratio": t412.get("ratio")},
                     "theorem_4_2_2": {"applicable": t422.get("applicable"), "passed": t422.get("passed"),
                                       "worst_ratio": t422.get("ratio"), "gamma_lower": gamma.get("gamma_lower"),
                                       "gamma_upper": gamma.get("gamma_upper"), "witness_lower": gamma.get("witness_lower"),
                                       "claim_4_2_3": gamma.get("claim_4_2_3")}})
    figs["figures-16-18"] = {"what": "Algorithms 1-4 on the augmenter demo input and the L-shape", "runs": rows}
    for r in rows:
        for key, thm, kind in (("theorem_4_1_2", "Theorem 4.1.2", "γ-Bounded Reduction Augmenter"),
                               ("theorem_4_2_2", "Theorem 4.2.2", "γ-Feature Size Augmenter")):
            t = r[key]
            if not t["applicable"]:
                continue
            claims.add("%s-%s-%s" % (r["tag"], r["augmenter"], key), "%s (Figures 16, 18)" % thm,
                       "%s on %s: %s's lfs' >= σ lfs, for the γ that makes it a %s" %
                       (r["augmenter"], r["input"], thm, kind), "holds",
                       "%s (worst ratio %s)" %
                       ("holds" if t["passed"] else "fails",
                        None if t["worst_ratio"] is None else round(t["worst_ratio"], 4)), bool(t["passed"]),
                       "%s augmenting points; the verifier's exact check of the theorem's inequality" %
                       r["augmenting_points"], {})
    claim_4_2_3(rows, claims)


# Claim 4.2.3's gamma and the one its proof gives (verify/hypotheses/constants.h derives it).
GAMMA_4_2_3 = (3 + math.sqrt(13)) / 2
GAMMA_ALGORITHMS_3_4 = (5 + math.sqrt(13)) / 2


def claim_4_2_3(rows, claims):
    """Claim 4.2.3 (Algorithms 3 and 4 are (3 + √13)/2-Feature Size Augmenters) against the verifier's
    exact decision on each fsa / fsa-all run (theorem-4.2.2's gamma.claim_4_2_3: pieces whose certified
    lower end of lfs(x)/|S'| exceeds (3 + √13)/2)."""
    runs = [r for r in rows if r["augmenter"] in ("fsa", "fsa-all") and r["theorem_4_2_2"]["claim_4_2_3"]]
    if not runs:
        return
    exceeded = [r for r in runs if r["theorem_4_2_2"]["claim_4_2_3"].get("pieces_exceeding", 0) > 0]
    worst = max(runs, key=lambda r: r["theorem_4_2_2"]["gamma_lower"] or 0)
    t = worst["theorem_4_2_2"]
    w = t.get("witness_lower") or {}
    where = "the piece %s-%s of input segment %s" % (w.get("from"), w.get("to"), w.get("input_segment")) if w else "?"
    ours = ("γ >= %.6f (certified lower end) on %s after %s, at %s; (3 + √13)/2 exceeded, exactly, on %d of %d fsa / "
            "fsa-all runs" % (t["gamma_lower"] or float("nan"), worst["input"], worst["augmenter"], where, len(exceeded),
                              len(runs)))
    why = ("the proof's third case bounds lfs(x) on a middle piece (p, q) of a segment (a, b) by |x − a| ∨ |x − b| ≤ "
           "2|a − b|/(1 + √13), which no point of (a, b) meets (|x − a| ∨ |x − b| ≥ |a − b|/2 > 2|a − b|/(1 + √13)); "
           "with the true bound |a − b| − t·min(l_a, l_b), t = 2/(1 + √13), the argument gives γ = (1 − t)/(1 − 2t) = "
           "(5 + √13)/2 ≈ %.4f, attained on the L-shape after Algorithm 4 (its unit segment (1, 1)-(2, 1), shortest "
           "length 1 at both ends: lfs(p) = |p − b| = 1 − t at the middle piece's end p). drlab uses the corrected γ "
           "wherever Algorithms 3-4's γ enters (theorem-4.2.2's claimed γ and σ = sin θ*/(8 + √13), "
           "corollary-5.7.3-optimality's μ and ζ, drlab constants)" % GAMMA_ALGORITHMS_3_4)
    if not exceeded:
        why = "no fsa / fsa-all run exceeded (3 + √13)/2 here; " + why
    claims.add("claim-4.2.3", "Claim 4.2.3 (§4.2)", "Algorithms 3 and 4 are (3 + √13)/2-Feature Size Augmenters",
               "γ = (3 + √13)/2 ≈ %.4f" % GAMMA_4_2_3, ours, not exceeded, why,
               {"case": worst["case"], "input": worst["input"], "augmenter": worst["augmenter"],
                "gamma_lower": t["gamma_lower"], "gamma_upper": t["gamma_upper"], "witness": w,
                "corrected_gamma": GAMMA_ALGORITHMS_3_4,
                "runs_exceeding": [{"input": r["input"], "augmenter": r["augmenter"],
                                    "gamma_lower": r["theorem_4_2_2"]["gamma_lower"]} for r in exceeded]})


def figure_22(cases, figs, claims):
    rows = []
    for c in study(cases, "figure-22-fan"):
        m = (metric(c, "checks", "lemma-5.4.3") or {}).get("measured") or {}
        rows.append({"n": c["input"]["params"]["n"], "outcome": c["outcome"],
                     "worst_lfs_over_r": m.get("empirical_constant"), "midpoints": m.get("events")})
    rows.sort(key=lambda r: r["n"])
    figs["figure-22"] = {"what": "the fan of n spokes under adaptive: worst lfs(m)/r over committed midpoints "
                                 "(Lemma 5.4.3, measured without Assumption 5.4.1)", "runs": rows}
    if not rows:
        return
    pts = [(r["n"], r["worst_lfs_over_r"]) for r in rows if r["worst_lfs_over_r"]]
    # Over the larger half of the n range (at small n the worst midpoint is set by other features
    # than the fan's angle).
    tail = pts[len(pts) // 2 - 1:] if len(pts) >= 4 else pts
    ok, fit = linear_growth([p[0] for p in tail], [p[1] for p in tail])
    k = fit_exponent([p[0] for p in tail], [p[1] for p in tail])
    claims.add("figure-22-growth", "Figure 22 (§5.4.1)", "lfs(m) = Ω(r/θ): the worst lfs(m)/r grows in proportion to "
               "1/θ = n/π", "linear in n", "%s at n = %s: %s (log-log exponent %s)" %
               ([round(p[1], 2) for p in tail], [p[0] for p in tail], fit, None if k is None else round(k, 3)), ok,
               "linear in n over the larger n" if ok else "the measured growth is not linear in n", {})


def figure_26(cases, figs, claims):
    rows = []
    for c in study(cases, "figure-26-corpus") + study(cases, "figure-26-corpus-shells"):
        theta = metric(c, "guarantee", "theta_star_deg")
        kappa = c["options"].get("min_angle")
        rows.append({"input": input_label(c), "engine": c["engine"], "augment": c["options"].get("augment", "none"),
                     "outcome": c["outcome"], "theta_star_deg": theta,
                     "min_angle_deg": angles(c)[0],
                     "guaranteed_deg": None if theta is None else alpha_deg(theta, kappa),
                     "verdict": check_verdict(c, "corollary-5.6.1-angles"),
                     "unmet": check_unmet(c, "corollary-5.6.1-angles")})
    curve = [{"theta_star_deg": t, "alpha_deg": alpha_deg(t, math.degrees(math.asin(2 ** (-7 / 6)))),
              "previous_bound_deg": math.degrees(math.asin(math.sin(math.radians(t) / 2) / math.sqrt(2)))}
             for t in [0.5 * i for i in range(1, 181)]]
    figs["figure-26"] = {"what": "the guaranteed minimum output angle against theta* (kappa-hat = arcsin 2^(-7/6)), "
                                 "the previous bound, and adaptive's measured minimum angles", "curve": curve, "runs": rows}
    if not rows:
        return
    # The claim is decided by the verifier's exact verdicts of corollary-5.6.1-angles (Corollaries 5.7.3 and
    # 6.1.6 for these runs: the same bounds, decided from MPFR brackets and the exact arctan comparison),
    # never by the double margins beside them, which are a reading (issue 22: a margin of -8.9e-14 degrees
    # was once reported as "at or above" the bound).
    ok_runs = [r for r in rows if r["outcome"] == "ok" and r["theta_star_deg"] is not None]
    verdicts = collections.Counter(r["verdict"] for r in ok_runs)
    unmet = collections.Counter(r["unmet"] for r in ok_runs if r["verdict"] == "n/a")
    fails = [r for r in ok_runs if r["verdict"] == "FAILS"]
    margin = min((r["min_angle_deg"] - r["guaranteed_deg"] for r in ok_runs if r["verdict"] in ("holds", "FAILS")),
                 default=None)
    claims.add("figure-26-bound", "Figure 26, Corollaries 5.7.3 and 6.1.6", "the adaptive algorithm's output has no "
               "angle below min(κ̂, arctan(sin θ*/(2 − cos θ*)))", "holds on every input",
               "%d of %d ok runs decided: %d hold, %d FAILS, %d undecided; %d n/a (%s); smallest margin of the decided "
               "runs %s° (a double reading); %d runs did not end ok" %
               (verdicts["holds"] + verdicts["FAILS"] + verdicts["undecided"], len(ok_runs), verdicts["holds"],
                verdicts["FAILS"], verdicts["undecided"], verdicts["n/a"],
                ", ".join("%s x%d" % kv for kv in sorted(unmet.items())) or "none",
                None if margin is None else "%.3g" % margin, len(rows) - len(ok_runs)),
               not fails and verdicts["undecided"] == 0 and verdicts["holds"] > 0,
               "each ok run's verdict of the verifier's exact corollary-5.6.1-angles check (drlab verify: holds / FAILS "
               "/ n/a with the unmet hypothesis); the minimum angle and its margin are doubles from atan2, shown only",
               {})


def figure_29(cases, figs, claims):
    rows = []
    for c in study(cases, "figure-29-sliver-pair"):
        rows.append({"theta_star_deg": c["input"]["params"]["theta"], "outcome": c["outcome"],
                     "triangles": metric(c, "counts", "output_triangles")})
    rows.sort(key=lambda r: r["theta_star_deg"])
    figs["figure-29"] = {"what": "the sliver pair after Algorithm 2 under adaptive: triangles against 1/theta*",
                         "runs": rows}
    if not rows:
        return
    pts = [(1 / math.radians(r["theta_star_deg"]), r["triangles"]) for r in rows
           if r["outcome"] == "ok" and r["triangles"]]
    ok, fit = linear_growth([p[0] for p in pts], [p[1] for p in pts])
    k = fit_exponent([p[0] for p in pts[:2]], [p[1] for p in pts[:2]])
    claims.add("figure-29-growth", "Figure 29 (§5.8)", "the algorithm fills the area between the augmented segments "
               "with Ω(1/θ*) triangles", "Ω(1/θ*)", "triangles %s at θ* = %s°: %s in x = 1/θ* (radians; log-log "
               "slope between the two smallest θ*: %s)" % ([p[1] for p in pts], [r["theta_star_deg"] for r in rows], fit,
                                                           None if k is None else round(k, 3)), ok,
               "linear in 1/θ*" if ok else "the triangle count does not grow linearly in 1/θ*", {})


def figure_30(cases, figs, claims):
    a2 = study(cases, "figure-30-algorithm-2")
    sh = study(cases, "figure-30-shells")
    rows = [{"engine": c["engine"], "augment": c["options"].get("augment", "none"), "outcome": c["outcome"],
             "case": c["id"],
             "vertices": metric(c, "counts", "output_vertices"), "input_vertices": metric(c, "counts", "input_points"),
             "min_angle_deg": angles(c)[0], "theta_star_deg": metric(c, "guarantee", "theta_star_deg")}
            for c in a2 + sh]
    figs["figure-30"] = {"what": "Lake-Superior-like domain: Algorithm 2 + adaptive against adaptive-shells", "runs": rows}
    if a2 and sh:
        va, vs = metric(a2[0], "counts", "output_vertices"), metric(sh[0], "counts", "output_vertices")
        ratio = va / vs if vs else None
        claims.add("figure-30-counts", "Figure 30 (§6.1)", "Algorithm 2 + adaptive makes more vertices than "
                   "adaptive-shells (6007 against 1750 on the 522-vertex Lake Superior)", "6007 / 1750 = 3.43",
                   "%s / %s = %s (%s, %s)" % (va, vs, None if ratio is None else round(ratio, 2), a2[0]["outcome"],
                                             sh[0]["outcome"]),
                   ratio is not None and ratio > 1,
                   "the same direction on the lake generator's %s-vertex synthetic coastline (θ* = 15.02°); the counts "
                   "themselves depend on the coastline" % metric(sh[0], "counts", "input_points"), {})
        for c in sh + a2:
            theta = metric(c, "guarantee", "theta_star_deg")
            mn = angles(c)[0]
            want = alpha_deg(theta, c["options"].get("min_angle"))
            claims.add("figure-30-min-angle-%s" % c["study"], "Figure 30 (§6.1)", "the minimum output angle is "
                       "arctan(sin θ*/(2 − cos θ*)) ≈ 14.07° at θ* = 15.02°", "14.07°", "%.3f° (bound %.3f°, %s)" %
                       (mn, want, c["engine"] + ("+" + c["options"]["augment"] if c["options"].get("augment") else "")),
                       c["outcome"] == "ok" and mn >= want - 1e-9 and abs(mn - 14.07) < 0.05,
                       "the smallest angle sits at the bound, at the θ* corner", {})


def kappa_bisections(summary, figs, claims):
    """The largest terminating kappa per input and engine by bisection (study kappa-bisect)."""
    rows = []
    for b in summary.get("bisections") or []:
        if b.get("study") != "kappa-bisect":
            continue
        i = b["input"]
        label = os.path.basename(i["file"]) if "file" in i else i["generator"] + ("#%d" % i["seed"] if i.get("seed") else "")
        rows.append({"input": label, "engine": b["engine"], "status": b["status"], "terminating_deg": b["terminating"],
                     "failing_deg": b["failing"], "probes": len(b["probes"]),
                     "max_steiner": b["options"].get("max_steiner")})
    figs["kappa-bisect"] = {"what": "the largest kappa at which each engine ends ok on each input, by bisection: "
                                    "[terminating, failing] (a run past max_steiner counts as not terminating)",
                            "rows": rows}
    r2 = next((r for r in rows if r["input"] == "recursion-2" and r["engine"] == "ruppert"), None)
    if r2 and r2["status"] == "bracketed":
        ok = r2["terminating_deg"] <= 30 < r2["failing_deg"] or abs(r2["terminating_deg"] - 30) <= 0.5
        claims.add("recursion-2-threshold-bisection", "Figure 8 (§2.4)", "Refinement Recursion (II) breaks the Delaunay "
                   "Refinement Algorithm for κ above π/6 + O(ε) and not below", "switch at 30° + O(ε)",
                   "switch in [%.4f°, %.4f°] by bisection (%d probes)" % (r2["terminating_deg"], r2["failing_deg"],
                                                                           r2["probes"]), ok,
                   "the bracket is within 0.5° of 30°" if ok else "the switch is not at 30°", {})


def kappa_tables(cases, figs, claims):
    rows = []
    for c in study(cases, "kappa-sweep"):
        rows.append({"input": input_label(c), "engine": c["engine"], "kappa_deg": c["options"]["min_angle"],
                     "outcome": c["outcome"], "steiner_points": metric(c, "steiner_points"),
                     "vertices": metric(c, "counts", "output_vertices"), "min_angle_deg": angles(c)[0]})
    largest = {}
    for r in rows:
        key = (r["input"], r["engine"])
        largest.setdefault(key, None)
        if r["outcome"] == "ok" and (largest[key] is None or r["kappa_deg"] > largest[key]):
            largest[key] = r["kappa_deg"]
    grid = sorted({r["kappa_deg"] for r in rows})
    figs["kappa-sweep"] = {"what": "Steiner count and minimum angle against kappa per engine and input", "grid_deg": grid,
                           "runs": rows,
                           "largest_terminating_kappa": [{"input": k[0], "engine": k[1], "kappa_deg": v,
                                                          "at_grid_top": v == max(grid) if grid else False}
                                                         for k, v in sorted(largest.items())]}
    # Figure 8 (Refinement Recursion (II)): the endpoint triangle's smallest angle is pi/6 + O(eps), so the
    # Delaunay Refinement Algorithm attacks it, and cycles, only for kappa above 30 degrees.
    r2 = sorted((r for r in rows if r["input"] == "recursion-2" and r["engine"] == "ruppert"),
                key=lambda r: r["kappa_deg"])
    if r2:
        ends = [r["kappa_deg"] for r in r2 if r["outcome"] == "ok"]
        fails = [r["kappa_deg"] for r in r2 if r["outcome"] != "ok"]
        ok = bool(ends) and bool(fails) and max(ends) <= 30 < min(fails)
        claims.add("recursion-2-threshold", "Figure 8 (§2.4)", "Refinement Recursion (II) breaks the Delaunay Refinement "
                   "Algorithm for κ above π/6 + O(ε) and not below", "switch at 30°",
                   "terminates at %s°, fails at %s°" % (ends, fails), ok,
                   "the switch lies between the grid's %s° and %s°" % (max(ends, default=None), min(fails, default=None)),
                   {})
    for (inp, engine), k in sorted(largest.items()):
        if engine == "ruppert" and inp in ("l-shape.poly", "square-with-hole.poly"):
            ok = k is not None and k >= 20
            claims.add("ruppert-%s-kappa" % inp, "Corollary 2.5.7 (§2.5)", "on input with θ* ≥ 60° (here 90°) the Delaunay "
                       "Refinement Algorithm terminates for κ ≤ arcsin(1/(2√2)) ≈ 20.7°", "terminates at κ ≤ 20.7°",
                       "largest terminating κ of the grid %s: %s°" % (grid, k), ok,
                       "terminated at every grid κ up to 20°" if ok else "failed below 20.7°", {})


def grading_ratios(cases, figs, claims):
    """The observed worst ratio (left side / right side) of every per-event check, per engine,
    beside the theorem's constant: how loose each proof is in practice."""
    table = {}
    for c in study(cases, "grading-ratios") + study(cases, "grading-ratios-adaptive"):
        for name, chk in (metric(c, "checks") or {}).items():
            if not chk.get("applicable"):
                continue
            key = (c["engine"], name)
            row = table.setdefault(key, {"engine": c["engine"], "check": name, "runs": 0, "passed": 0,
                                         "worst_ratio": None, "empirical_constant": None, "thesis_constant": None,
                                         "worst_input": None})
            row["runs"] += 1
            row["passed"] += bool(chk.get("passed"))
            r = chk.get("ratio")
            if r is not None and (row["worst_ratio"] is None or r > row["worst_ratio"]):
                row.update(worst_ratio=r, empirical_constant=chk.get("empirical_constant"),
                           thesis_constant=chk.get("thesis_constant"), worst_input=input_label(c))
            # The distribution over the decided events (verify.json: each case's ratio_histogram).
            for case in (check_details(c, name) or {}).get("cases") or []:
                h = case.get("ratio_histogram")
                if not h:
                    continue
                row.setdefault("events", 0)
                row["events"] += case.get("events", 0)
                if "histogram" not in row:
                    row["histogram"] = {"edges": h["edges"], "counts": [0] * len(h["counts"])}
                row["histogram"]["counts"] = [a + b for a, b in zip(row["histogram"]["counts"], h["counts"])]
    rows = [v for _, v in sorted(table.items())]
    figs["grading-ratios"] = {"what": "per engine and per-event check: applicable runs, passes, the worst observed "
                                      "ratio with its empirical and thesis constants, and the distribution of the "
                                      "decided events' ratios (histogram: events per bin of ratio / constant, summed "
                                      "over the check's cases and runs; events: their number)", "rows": rows}
    if not rows:
        return
    for row in rows:
        if row["worst_ratio"] is None:
            continue
        claims.add("grading-%s-%s" % (row["engine"], row["check"]), row["check"], "the inequality holds at every event "
                   "(left side / right side <= 1)", "<= 1", "worst %.4g (%.4g against %.4g, %s), %d of %d runs pass" %
                   (row["worst_ratio"], row["empirical_constant"] or float("nan"),
                    row["thesis_constant"] or float("nan"), row["worst_input"], row["passed"], row["runs"]),
                   row["passed"] == row["runs"] and row["worst_ratio"] <= 1,
                   "%s's logged runs replayed and checked exactly (verify --events)" % row["engine"], {})


KAPPA_HAT_MAX = math.degrees(math.asin(2 ** (-7 / 6)))  # section 5.8's kappa-hat, arcsin 2^(-7/6)


def constants_at(drlab, theta, kappa, alpha=None):
    """`drlab constants` (verify/hypotheses/constants.h) at theta*, kappa (and Chapter VII's alpha): name -> value."""
    cmd = [drlab, "constants", "--theta-star", repr(theta), "--kappa", repr(kappa)]
    if alpha is not None:
        cmd += ["--alpha", repr(alpha)]
    try:
        out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    except (OSError, subprocess.CalledProcessError) as e:
        fail("%s: %s" % (" ".join(cmd), e))
    return {c["name"]: c["value"] for c in json.loads(out)["constants"]}


# The constants the thesis states as numbers (issue 22, requirement 6), each beside ours from `drlab
# constants`: (claim id, where, what, the thesis's figure, how it is stated, theta*, kappa, constant's name).
# "about" claims are reproduced when ours rounds to the thesis's digits (within half a unit of its last
# quoted digit); "below" claims when ours is below the stated bound.
STATED_CONSTANTS = [
    ("constant-kappa-hat", "§1.3, Lemma 5.4.3", "κ̂ = arcsin 2^(−7/6)", "26.45", "about", 60, 20, "kappa_hat_max"),
    ("constant-largest-angle", "§1.3, Corollary 5.5.4", "no output angle above π − 2 arcsin((√3 − 1)/2)", "137.1",
     "about", 60, None, "max_output_angle_bound"),
    ("constant-theta-star-adaptive", "§1.3, §5.2", "the θ* above which arctan(sin θ*/(2 − cos θ*)) ≥ κ̂ (the "
     "adaptive variant is unnecessary)", "36.53", "about", 60, None, "theta_star_adaptive_unnecessary"),
    ("constant-kappa-rho-8", "Theorem 3.2.7", "at ρ = 8 the theorem needs κ < arcsin(1/(16√2))", "2.53", "about", 60,
     20, "kappa_max_cosines_worst"),
    ("constant-eta", "§5.4 (before Theorem 5.4.4)", "η < 14 for κ̂ ≤ arcsin 2^(−7/6)", "14", "below", 60, None,
     "eta_at_kappa_hat_max"),
    ("constant-ruppert-zeta-mitchell", "§1.2", "Ruppert's optimality constant through Mitchell's measure at κ = π/9",
     "1.1e6", "about", 90, 20, "ruppert_zeta_prime"),
    ("constant-whirl-tradeoff", "§7.3 (inequalities (18), (19))", "the α where inequalities (18) and (19) trade "
     "places", "37.59", "about", 60, 20, "whirl_tradeoff_alpha"),
]


def within_quoted_digits(ours, quoted):
    """Is `ours` within half a unit of the last digit of `quoted` (a decimal string, maybe with an exponent)?"""
    mant, _, exp = quoted.lower().partition("e")
    digits = len(mant.partition(".")[2])
    half = 0.5 * 10 ** (-digits) * 10 ** (int(exp) if exp else 0)
    return abs(ours - float(quoted)) <= half


def stated_constants(cases, figs, claims, drlab):
    kappa_hat = None
    rows = []
    for cid, where, what, quoted, how, theta, kappa, name in STATED_CONSTANTS:
        if kappa is None:  # at kappa-hat = arcsin 2^(-7/6) itself, as the thesis quotes these
            if kappa_hat is None:
                kappa_hat = constants_at(drlab, 60, 20)["kappa_hat_max"]
            kappa = kappa_hat
        ours = constants_at(drlab, theta, kappa).get(name)
        if ours is None:
            ok, text = False, "%s is undefined at theta* = %g, kappa = %.15g" % (name, theta, kappa)
        elif how == "below":
            ok, text = ours < float(quoted), "%s = %.6g (< %s: %s)" % (name, ours, quoted, ours < float(quoted))
        else:
            ok, text = within_quoted_digits(ours, quoted), "%s = %.8g" % (name, ours)
        rows.append({"id": cid, "constant": name, "theta_star_deg": theta, "kappa_deg": kappa, "thesis": quoted,
                     "stated": how, "ours": ours, "reproduced": ok})
        claims.add(cid, where, what, ("< " if how == "below" else "≈ ") + quoted, text, ok,
                   "drlab constants --theta-star %g --kappa %.15g (verify/hypotheses/constants.cpp): %s" %
                   (theta, kappa, "below the stated bound" if how == "below" else
                    "rounded to the thesis's digits (within half a unit of its last digit)"), {})
    figs["stated-constants"] = {"what": "the thesis's constants stated as numbers, beside drlab constants'", "rows": rows}


def optimality_runs(cases, name, check):
    """Per case of a study: the optimality check's measured upper bounds on |P'|/|P''|,
    |P_m|/|P''|, |P_t|/|P''| beside its zeta's (verify/theorems/theorems_counts.cpp), whether the
    theorem applied (else measured without the input-shape hypothesis it names)."""
    rows = []
    for c in study(cases, name):
        chk = (metric(c, "checks") or {}).get(check)
        if not chk:
            continue
        m = chk if chk.get("applicable") else (chk.get("measured") or {})
        if m.get("empirical_constant") is None:
            continue
        d = chk.get("details") or {}
        rows.append({"input": input_label(c), "augment": c["options"].get("augment", "none"),
                     "kappa_deg": c["options"].get("min_angle"), "outcome": c["outcome"],
                     "theta_star_deg": d.get("theta_star_deg"), "alpha_deg": m.get("alpha_deg"),
                     "applicable": bool(chk.get("applicable")), "hypothesis_not_met": chk.get("hypothesis_not_met"),
                     "certified": chk.get("passed") if chk.get("applicable") else m.get("verdict_if_it_applied") == "holds",
                     "ratio_upper": m["empirical_constant"], "on_segments_upper": m.get("on_segments_upper"),
                     "circumcenters_upper": m.get("circumcenters_upper"), "zeta": m.get("thesis_constant"),
                     "zeta_m": m.get("zeta_m"), "zeta_t": m.get("zeta_t"), "zeta_prime": m.get("zeta_prime")})
    return rows


def optimality_claim(claims, cid, where, what, rows):
    """Every measured |P'|/L at or below the run's own zeta (certified where the theorem applies)."""
    if not rows:
        return
    app = [r for r in rows if r["applicable"]]
    bad = [r for r in rows if not r["certified"]]
    lo = min(r["ratio_upper"] for r in rows)
    hi = max(r["ratio_upper"] for r in rows)
    zlo = min(r["zeta"] for r in rows)
    slack = min(r["zeta"] / r["ratio_upper"] for r in rows if r["ratio_upper"] > 0)
    claims.add(cid, where, what, "|P'| <= zeta |P''|",
               "|P'|/|P''| <= %.3g..%.3g against zeta >= %.3g (at least %.2g x below it) on %d runs, %d of them with "
               "the hypotheses met (certified), %d not certified" % (lo, hi, zlo, slack, len(rows), len(app), len(bad)),
               not bad, "upper bounds on |P'|/|P''| from certified lower bounds on every conforming mesh's size (|P|, "
               "the segment and area lfs integrals; verify/theorems/theorems_counts.cpp); where the augmented input breaks "
               "Assumption 5.4.1 or the input Assumption 2.2.1 the ratio is measured without a verdict", {})


def figures_27_28(cases, figs, claims, drlab):
    curve = []
    for t in [0.5] + [float(i) for i in range(1, 61)]:
        c = constants_at(drlab, t, KAPPA_HAT_MAX)
        curve.append({"theta_star_deg": t, "alpha_deg": alpha_deg(t, KAPPA_HAT_MAX), "zeta": c["zeta"],
                      "zeta_prime": c["zeta_prime"], "zeta_m": c["zeta_m"], "zeta_t": c["zeta_t"]})
    runs = optimality_runs(cases, "figures-27-28-optimality", "corollary-5.7.3-optimality")
    figs["figures-27-28"] = {"what": "section 5.8's zeta(theta*), zeta'(theta*), zeta_m, zeta_t (gamma = (5 + sqrt 13)/2, "
                                     "Algorithm 4's: Claim 4.2.3's (3 + sqrt 13)/2 is false; "
                                     "kappa-hat = arcsin 2^(-7/6)) and adaptive's measured upper bounds on |P'|/|P''|",
                             "curve": curve, "runs": runs}
    zmin = min(r["zeta"] for r in curve)
    claims.add("zeta-5.8-size", "§5.8, Figure 27", "ζ(θ*) is too large to be of practical use, taking values larger than "
               "1 × 10^7", "> 1e7", "least over θ* ∈ [0.5°, 60°]: %.4g (at θ* = %g°)" %
               (zmin, min(curve, key=lambda r: r["zeta"])["theta_star_deg"]), zmin > 1e7,
               "drlab constants on a 61-point θ* grid", {})
    modest = [r["zeta_prime"] / r["zeta"] for r in curve if r["theta_star_deg"] >= 30]
    small = [r["zeta_prime"] / r["zeta"] for r in curve if r["theta_star_deg"] <= 2]
    ok = 10 ** 0.5 <= min(modest) and max(modest) <= 10 ** 1.5 and min(small) >= 100
    claims.add("zeta-5.8-improvement", "§5.8, Figure 27", "the anisotropic packings improve on the naïve ζ' by about one "
               "order of magnitude for modest θ*, several for small θ*", "≈ 10× (modest θ*), ≫ 10× (small θ*)",
               "ζ'/ζ = %.3g..%.3g for θ* ≥ 30°, %.3g..%.3g for θ* ≤ 2°" % (min(modest), max(modest), min(small), max(small)),
               ok, "one order of magnitude read as 10^0.5..10^1.5 (3.16-31.6×), several as >= 100×; ζ'/ζ is least, %.3g, at θ* = %g°" % (min(modest), max((r for r in curve if r["theta_star_deg"] >= 30), key=lambda r: -r["zeta_prime"] / r["zeta"])["theta_star_deg"]), {})
    dom = all(r["zeta_t"] > r["zeta_m"] for r in curve)
    claims.add("zeta-5.8-t-dominates", "§5.8, Figure 28", "ζ_t (circumcenters) clearly dominates ζ_m (midpoints)",
               "ζ_t ≫ ζ_m", "ζ_t/ζ_m = %.3g..%.3g over the grid" % (min(r["zeta_t"] / r["zeta_m"] for r in curve),
                                                                   max(r["zeta_t"] / r["zeta_m"] for r in curve)),
               dom and min(r["zeta_t"] / r["zeta_m"] for r in curve) >= 10, "at least 10× at every θ* of the grid", {})
    zm = min(r["zeta_m"] for r in curve)
    claims.add("zeta-5.8-m-size", "§5.8, Figure 28", "ζ_m is also fairly large, at least 1 × 10^4", ">= 1e4",
               "least over the grid: %.4g" % zm, zm >= 1e4, "drlab constants", {})
    optimality_claim(claims, "corollary-5.7.3-measured", "Corollary 5.7.3, Figure 27",
                     "adaptive after a γ-augmenter outputs at most ζ(θ*) times the points of any conforming mesh with "
                     "angles >= α", runs)


def figures_36_37(cases, figs, claims, drlab):
    curve = []
    for a in [0.5 * i for i in range(1, 42)]:
        c = constants_at(drlab, 90, a)
        if c["ruppert_zeta"] is None:
            continue
        curve.append({"alpha_deg": a, "zeta": c["ruppert_zeta"], "zeta_prime": c["ruppert_zeta_prime"],
                      "zeta_m": c["ruppert_zeta_m"], "zeta_t": c["ruppert_zeta_t"]})
    runs = optimality_runs(cases, "figures-36-37-ruppert-optimality", "section-7.4-optimality")
    figs["figures-36-37"] = {"what": "section 7.4's zeta(alpha), zeta'(alpha), zeta_m, zeta_t for Ruppert's algorithm on "
                                     "non-acute input, and ruppert's measured upper bounds on |P'|/|P''| at kappa = alpha",
                             "curve": curve, "runs": runs}
    if not curve:
        return
    mid = [r["zeta_prime"] / r["zeta"] for r in curve if 5 <= r["alpha_deg"] <= 18]
    claims.add("zeta-7.4-improvement", "§7.4, Figure 36", "for Ruppert's algorithm the improved ζ(α) is about an order of "
               "magnitude below ζ'(α)", "≈ 10×", "ζ'/ζ = %.3g..%.3g for α ∈ [5°, 18°]" % (min(mid), max(mid)),
               10 ** 0.5 <= min(mid) and max(mid) <= 10 ** 1.5, "one order of magnitude read as 10^0.5..10^1.5 (3.16-31.6×)", {})
    band = [r for r in curve if 8 <= r["alpha_deg"] <= 16]
    claims.add("zeta-7.4-m-below-1000", "§7.4, Figure 37", "for α between 8° and 16° ζ_m(α) takes values less than 1000",
               "< 1000", "ζ_m = %.4g..%.4g on α ∈ [8°, 16°] (least %.4g at α = %g°)" %
               (min(r["zeta_m"] for r in band), max(r["zeta_m"] for r in band), min(r["zeta_m"] for r in curve),
                min(curve, key=lambda r: r["zeta_m"])["alpha_deg"]),
               all(r["zeta_m"] < 1000 for r in band), "drlab constants on a 0.5° grid", {})
    optimality_claim(claims, "section-7.4-measured", "§7.4, Figure 36", "Ruppert's algorithm on non-acute input outputs "
                     "at most ζ(α) times the points of any conforming mesh with angles >= α", runs)


def figure_33(cases, figs, claims, drlab):
    curve = [{"alpha_deg": a, "value": constants_at(drlab, 60, 20, a)["figure33_value"]}
             for a in [0.5 * i for i in range(1, 121)]]
    figs["figure-33"] = {"what": "Lemma 7.2.1's sqrt(h^2 + 1) tan(alpha)/2 g_alpha(-arctan(1/h)) against alpha",
                         "curve": curve}
    low = min(curve, key=lambda r: r["value"])
    decreasing = all(b["value"] < a["value"] for a, b in zip(curve, curve[1:]))
    claims.add("figure-33-minimum", "Lemma 7.2.1, Figure 33", "the function takes its minimal value √3/2 at α = π/3 "
               "(and decreases on (0, π/3])", "√3/2 ≈ 0.8660 at 60°", "%.10f at %g°, %s on the 0.5° grid" %
               (low["value"], low["alpha_deg"], "decreasing" if decreasing else "not monotone"),
               low["alpha_deg"] == 60 and abs(low["value"] - math.sqrt(3) / 2) < 1e-9 and decreasing,
               "drlab constants --alpha on a 120-point grid", {})


def figure_35(cases, figs, claims):
    rows = []
    for c in study(cases, "figure-35-spiral-mesh"):
        lo = (metric(c, "checks") or {}).get("theorem-7.3.2") or {}
        up = (metric(c, "checks") or {}).get("theorem-7.2.2") or {}
        d = lo.get("details") or {}
        # Measured on every mesh of doubles (the spiral's points are transcendental: verify's
        # theorem-7.3.2 row); a report without a verdict field is one from before verdicts.
        verdict = lo.get("verdict") or ("holds" if lo.get("applicable") else "n/a")
        if verdict not in ("holds", "FAILS", "measured"):
            continue
        a = math.radians(d["alpha_deg"])
        rows.append({"n": c["input"]["params"]["n"], "alpha_deg": d["alpha_deg"], "spoke": lo.get("spoke"),
                     "integral_lo": lo.get("integral_lo"), "integral_hi": lo.get("integral_hi"),
                     "inv_alpha_ln_inv_alpha": 1 / a * math.log(1 / a),
                     "bound_theorem": d.get("bound_theorem"), "bound_23": d.get("bound_23"), "eps_n": d.get("eps_n"),
                     "verdict": verdict,
                     # every spoke certified at or above both bounds (a measurement where measured)
                     "passed": d.get("failures_theorem", 0) == 0 and d.get("failures_23", 0) == 0
                     and d.get("undecided", 0) == 0,
                     "half_edge_bound_passed": up.get("passed"),
                     "worst_half_edge_over_bound": up.get("integral_over_bound")})
    rows.sort(key=lambda r: r["n"])
    figs["figure-35"] = {"what": "the spiral mesh on n: the smallest certified int_p^q_i 1/lfs_T over the spokes i <= n/2 "
                                 "against (1/alpha) ln(1/alpha), alpha = pi/n", "runs": rows}
    if not rows:
        return
    ratios = [r["integral_lo"] / r["inv_alpha_ln_inv_alpha"] for r in rows]
    claims.add("theorem-7.3.2-spiral", "Theorem 7.3.2, Corollary 7.3.3, Figure 35", "on the spiral mesh the spoke "
               "integrals grow like (1/α) ln(1/α): at least (1 − ε) ln 2 (1/α) ln(1/α) for large n",
               "ratio to (1/α) ln(1/α) >= (1 − ε) ln 2 → ln 2 ≈ 0.693",
               "smallest spoke integral / ((1/α) ln(1/α)) = %s for n = %s; every spoke at or above both bounds: %s "
               "(verify: %s, the meshes being the spiral's points rounded)" %
               (", ".join("%.3f" % x for x in ratios), [r["n"] for r in rows], all(r["passed"] for r in rows),
                "/".join(sorted({r["verdict"] for r in rows}))),
               all(r["passed"] for r in rows) and min(ratios) >= math.log(2) * 0.5,
               "certified integrals (verify theorem-7.3.2); the theorem's (1 − ε_n) is vacuous below n ≈ 46, so the "
               "ratio itself is compared with ln 2 / 2 (Corollary 7.3.3's ε = 1/2)", {})
    claims.add("theorem-7.2.2-spiral", "Theorem 7.2.2", "every half-edge integral is at most min{(18), (19)}",
               "<= 1", "worst half-edge integral / bound: %s" % ", ".join("%.3f" % (r["worst_half_edge_over_bound"] or 0)
                                                                        for r in rows),
               all(r["half_edge_bound_passed"] for r in rows), "certified integrals (verify theorem-7.2.2)", {})


def lake_superior(summary, cases, figs, claims):
    """Figures 1 and 30 on the thesis's own Lake Superior (the superior-* studies, which run only
    with drlab suite --define SUPERIOR=PATH): the lake alone (regions) beside the thesis's domain
    Omega (the coastline in a rectangle of margin M, meshed whole), with the counts the thesis
    gives."""
    skipped = [s["study"] for s in summary.get("skipped_studies") or [] if s.get("study", "").startswith("superior")]
    rows = []
    for c in cases:
        if not c.get("study", "").startswith("superior-"):
            continue
        mn, mx = angles(c)
        rows.append({"study": c["study"], "engine": c["engine"], "augment": c["options"].get("augment", "none"),
                     "domain": c["options"].get("domain"), "box": c["options"].get("box"), "outcome": c["outcome"],
                     "case": c["id"], "vertices": metric(c, "counts", "output_vertices"),
                     "input_vertices": metric(c, "counts", "input_points"), "min_angle_deg": mn, "max_angle_deg": mx,
                     "theta_star_deg": metric(c, "guarantee", "theta_star_deg")})
    figs["lake-superior"] = {"what": "Lake Superior itself (drlab suite --define SUPERIOR=PATH): Figures 1 and 30, the "
                                     "lake only (domain regions) and the thesis's Omega (domain hull, box M)",
                             "runs": rows, "skipped_studies": skipped}
    if not rows:
        return

    def where(r):
        return "Ω, M = %g" % r["box"] if r["box"] is not None else ("lake only" if r["domain"] == "regions" else "hull")

    for r in (r for r in rows if r["study"] == "superior-figure-1-cdt" or
              (r["study"] == "superior-figure-1-omega" and r["engine"] == "cdt")):
        claims.add("superior-figure-1-cdt-angles-%s" % where(r).replace(" ", ""), "Figure 1 (§1.2)", "a Delaunay mesh of Lake Superior "
                   "has minimum angle around 0.9° and maximum around 177°", "0.9°, 177°",
                   "%.2f°, %.2f° (%s, %d vertices)" % (r["min_angle_deg"], r["max_angle_deg"], where(r), r["vertices"]),
                   abs(r["min_angle_deg"] - 0.9) <= 0.5 and abs(r["max_angle_deg"] - 177) <= 2,
                   "the constrained Delaunay triangulation of the thesis's data (superior.poly), compared within "
                   "0.5° and 2°: %s" % ("it matches" if abs(r["min_angle_deg"] - 0.9) <= 0.5 and
                                        abs(r["max_angle_deg"] - 177) <= 2 else
                                        "the extremes of a CDT are fixed by the data and the domain, and none of the "
                                        "lake alone, its hull, or the rectangle gives the thesis's pair (Figure 1 "
                                        "does not say which domain or triangulation it shows)"), {"case": r["case"]})
    for r in (r for r in rows if r["study"] == "superior-figure-1-quality" or
              (r["study"] == "superior-figure-1-omega" and r["engine"] != "cdt")):
        ok = r["outcome"] == "ok" and r["min_angle_deg"] > 14 and r["max_angle_deg"] < 125
        claims.add("superior-figure-1-quality-%s" % where(r).replace(" ", ""), "Figure 1 (§1.2)", "a quality Delaunay mesh of Lake "
                   "Superior has all angles greater than 14° and less than 125°", "> 14°, < 125°",
                   "%.2f°, %.2f° (adaptive-shells, %s, %s)" % (r["min_angle_deg"], r["max_angle_deg"], where(r),
                                                               r["outcome"]), ok,
                   "as the thesis says" if ok else
                   "the hull of the bare coastline has corners sharper than the lake's own (θ* = %.3g°), so §5.6's "
                   "bound is lower there" % (r["theta_star_deg"] or float("nan")) if r["domain"] == "hull" and
                   r["box"] is None else
                   "; ".join(([] if r["min_angle_deg"] > 14 else ["the smallest angle %.2f° is not above 14°" %
                                                                  r["min_angle_deg"]]) +
                             ([] if r["max_angle_deg"] < 125 else ["the largest angle %.2f° is not below 125°" %
                                                                   r["max_angle_deg"]])) +
                   " on the thesis's data (§5.5 bounds this engine's largest angle by 137.06° only)",
                   {"case": r["case"]})
    thesis_counts = {"superior-figure-30-algorithm-2": 6007, "superior-figure-30-shells": 1750}
    for name, count in thesis_counts.items():
        mine = [r for r in rows if r["study"] in (name, name + "-omega") and r["outcome"] == "ok"]
        if not mine:
            continue
        omega = [r for r in mine if r["box"] is not None]
        lake = [r for r in mine if r["box"] is None]
        near = [r for r in omega if abs(r["vertices"] - count) <= 0.1 * count]
        what = "Algorithm 2 + adaptive" if "algorithm-2" in name else "adaptive-shells"
        claims.add(name + "-count", "Figure 30 (§6.1)", "%s meshes the 522-vertex Lake Superior with %d vertices" %
                   (what, count), "%d" % count,
                   "Ω: %s; lake only: %s" % (", ".join("%d (M = %g)" % (r["vertices"], r["box"]) for r in omega),
                                           ", ".join("%d" % r["vertices"] for r in lake)),
                   bool(near), ("within 10 %% of the thesis's count at M = %s (the thesis does not give M, so the "
                                "criterion is some M of the grid); the lake alone needs fewer points" %
                                ", ".join("%g" % r["box"] for r in near)) if near else
                   "no margin M of the grid comes within 10 % of the thesis's count", {})
    for r in rows:
        if r["study"].startswith("superior-figure-30") and r["outcome"] == "ok" and r["theta_star_deg"] is not None:
            want = alpha_deg(r["theta_star_deg"], 26.45)
            claims.add("%s-min-angle-%s" % (r["study"], where(r).replace(" ", "")), "Figure 30 (§6.1)",
                       "the minimum output angle is arctan(sin θ*/(2 − cos θ*)) ≈ 14.07° at θ* = 15.02°", "14.07°",
                       "%.3f° (bound %.3f° at θ* = %.3f°, %s, %s)" % (r["min_angle_deg"], want, r["theta_star_deg"],
                                                                     r["engine"], where(r)),
                       r["min_angle_deg"] >= want - 1e-9 and abs(r["min_angle_deg"] - 14.07) < 0.05,
                       "Lake Superior itself; the smallest angle sits at the bound", {"case": r["case"]})


def runner_overhead(summary, cases, figs):
    fr = [c["runner"]["overhead_s"] / c["runner"]["case_wall_s"] for c in cases
          if c.get("runner") and c["runner"].get("case_wall_s")]
    fr.sort()
    agg = summary.get("runner") or {}
    figs["runner-overhead"] = {"what": "the suite runner's own time per case (its wall time minus its steps')",
                               "aggregate_fraction": agg.get("overhead_fraction"),
                               "median_fraction": fr[len(fr) // 2] if fr else None,
                               "p90_fraction": fr[int(0.9 * (len(fr) - 1))] if fr else None, "cases": len(fr)}


def tables(figs):
    """The empirical tables of issue #13, as Markdown: Steiner points and minimum angle against
    kappa per engine and input, the largest terminating kappa per input and engine (bisection),
    and the worst observed grading ratio beside each theorem's constant."""
    out = []
    sweep = figs.get("kappa-sweep") or {}
    grid = sweep.get("grid_deg") or []
    if sweep.get("runs"):
        out += ["## Steiner points / minimum angle against κ", "",
                "Each cell: Steiner points / smallest angle (°) of an ok run, or the outcome of one that did not end ok.",
                ""]
        for inp in sorted({r["input"] for r in sweep["runs"]}):
            out += ["### " + inp, "", "| engine | " + " | ".join("κ = %g°" % k for k in grid) + " |",
                    "| --- |" + " --- |" * len(grid)]
            for e in sorted({r["engine"] for r in sweep["runs"] if r["input"] == inp}):
                cells = []
                for k in grid:
                    r = next((r for r in sweep["runs"] if r["input"] == inp and r["engine"] == e and r["kappa_deg"] == k),
                             None)
                    if r is None:
                        cells.append("")
                    elif r["outcome"] == "ok":
                        cells.append("%s / %.2f" % (r["steiner_points"], r["min_angle_deg"]))
                    else:
                        cells.append(r["outcome"])
                out.append("| %s | %s |" % (e, " | ".join(cells)))
            out.append("")
    bis = (figs.get("kappa-bisect") or {}).get("rows") or []
    if bis:
        engines = sorted({r["engine"] for r in bis})
        out += ["## The largest κ that terminates (bisection)", "",
                "[terminating, failing) in degrees: the run ends ok at the first, not at the second (budget-exhausted or "
                "precision-floor, within the study's Steiner-point budget); `fails at` / `ok at` when the range's end "
                "already decides.", "", "| input | " + " | ".join(engines) + " |", "| --- |" + " --- |" * len(engines)]
        for inp in sorted({r["input"] for r in bis}):
            cells = []
            for e in engines:
                r = next((r for r in bis if r["input"] == inp and r["engine"] == e), None)
                if r is None:
                    cells.append("")
                elif r["status"] in ("bracketed", "probe-limit"):
                    cells.append("[%.2f, %.2f)" % (r["terminating_deg"], r["failing_deg"]))
                elif r["status"] == "fails-at-low":
                    cells.append("fails at %g" % r["failing_deg"])
                elif r["status"] == "terminates-at-high":
                    cells.append("ok at %g" % r["terminating_deg"])
                else:
                    cells.append(r["status"])
            out.append("| %s | %s |" % (inp, " | ".join(cells)))
        out.append("")
    gr = (figs.get("grading-ratios") or {}).get("rows") or []
    if gr:
        out += ["## Worst observed grading ratio against each theorem's constant", "",
                "| engine | check | applicable runs | passed | worst ratio | empirical constant | thesis constant | "
                "worst input |", "| --- | --- | --- | --- | --- | --- | --- | --- |"]
        fmt = lambda v: "" if v is None else "%.4g" % v
        for r in gr:
            out.append("| %s | %s | %d | %d | %s | %s | %s | %s |" % (r["engine"], r["check"], r["runs"], r["passed"],
                                                                    fmt(r["worst_ratio"]), fmt(r["empirical_constant"]),
                                                                    fmt(r["thesis_constant"]), r["worst_input"] or ""))
        out.append("")
    return "\n".join(out)


def markdown(claims):
    out = ["| claim | where | thesis | ours | verdict | why |", "| --- | --- | --- | --- | --- | --- |"]
    for r in claims.rows:
        out.append("| %s | %s | %s | %s | **%s** | %s |" % (r["claim"], r["where"], r["thesis"], r["ours"], r["verdict"],
                                                            r["explanation"]))
    n = len(claims.rows)
    d = sum(r["verdict"] == "differs" for r in claims.rows)
    out.append("")
    out.append("%d claims: %d reproduced, %d differ." % (n, n - d, d))
    return "\n".join(out) + "\n"


def tightness_findings(suite_dir, claims):
    """Issue 23, requirement 5: the tightness study's findings (experiments/tightness.py, run before
    this script into SUITE_DIR/tightness/) as claims, each with its input: a constant the search came
    within 10 % of, a violation, a bound the search leaves loose by more than 10^3."""
    try:
        with open(os.path.join(suite_dir, "tightness", "tightness.json")) as f:
            t = json.load(f)
    except (OSError, ValueError):
        return
    for r in t.get("rows", []):
        best, finding = r.get("search_best"), r.get("finding", "")
        if best is None or not any(finding.startswith(k) for k in ("attained", "tight", "violation", "loose")):
            continue
        where = os.path.join("tightness", r["check"], "best.poly")
        constant = r.get("thesis_constant")
        thesis = "ratio <= 1 (constant %s)" % ("%.4g" % constant if isinstance(constant, (int, float)) else "as stated")
        ours = "search's worst ratio %.6g over %s evaluations (corpus %s), at %s" % (
            best, r.get("evaluations"), "%.4g" % r["corpus_worst"] if r.get("corpus_worst") is not None else "—", where)
        if finding.startswith("violation"):
            why = "a violation under hypotheses that hold: %s (minimised: %s)" % (
                r.get("violations"), (r.get("violation") or {}).get("poly"))
            ok = False
        elif finding.startswith("attained"):
            why = "the search reaches the thesis's constant within 1 %%: the bound is attained (ratio %.6g)" % best
            ok = True
        elif finding.startswith("tight"):
            why = "the search comes within 10 %% of the thesis's constant: the bound is tight (ratio %.6g)" % best
            ok = True
        else:
            why = ("the search's worst is %.3g of the bound, loose by more than 10^3 on its space (%s, engine %s)" %
                   (best, r.get("space"), r.get("engine")))
            ok = True
        claims.add("tightness-" + r["check"], r["check"], "the check's constant (issue 23 tightness study)", thesis,
                   ours, ok, why, {"search_dir": r.get("search_dir"), "best_case": r.get("best_case"),
                                   "parameters": r.get("best_parameters")})


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dir", help="the thesis suite's directory (drlab suite experiments/thesis.json --out DIR)")
    ap.add_argument("--drlab", default="build/drlab",
                    help="the drlab binary whose `drlab constants` gives the figures' curves (default build/drlab)")
    ap.add_argument("--no-curves", action="store_true",
                    help="leave out the constants' curves (Figures 27-28, 33, 36-37) and their claims, which take "
                         "about 220 runs of `drlab constants` (the tests of verdicts on hand-made suites)")
    args = ap.parse_args()
    summary, cases = cases_of(args.dir)
    figs, claims = {}, Claims()
    recursion_1_threshold(summary, cases, figs, claims)
    kappa_bisections(summary, figs, claims)
    lake_superior(summary, cases, figs, claims)
    for f in (figure_1, figures_5_8, figures_16_18, figure_22, figure_26, figure_29, figure_30, kappa_tables,
              grading_ratios, figure_35):
        f(cases, figs, claims)
    for f in () if args.no_curves else (figures_27_28, figure_33, figures_36_37, stated_constants):
        f(cases, figs, claims, args.drlab)
    runner_overhead(summary, cases, figs)
    tightness_findings(args.dir, claims)
    context = summary.get("context")
    suite = summary.get("suite")
    with open(os.path.join(args.dir, "figures.json.tmp"), "w") as f:
        json.dump({"schema": "drlab.thesis-figures/1", "context": context, "suite": suite, "figures": figs}, f, indent=1)
    with open(os.path.join(args.dir, "claims.json.tmp"), "w") as f:
        json.dump({"schema": "drlab.thesis-claims/1", "context": context, "suite": suite, "claims": claims.rows}, f,
                  indent=1)
    md = markdown(claims)
    with open(os.path.join(args.dir, "claims.md.tmp"), "w") as f:
        f.write(md)
    with open(os.path.join(args.dir, "tables.md.tmp"), "w") as f:
        f.write("# The thesis suite's empirical tables\n\n" + tables(figs))
    for name in ("figures.json", "claims.json", "claims.md", "tables.md"):
        os.replace(os.path.join(args.dir, name + ".tmp"), os.path.join(args.dir, name))
    sys.stdout.write(md)


if __name__ == "__main__":
    main()
