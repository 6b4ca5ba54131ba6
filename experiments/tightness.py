#!/usr/bin/env python3
"""The tightness study (issue 23, requirement 3): how close to its constant can any input come?

For every search of experiments/tightness.json -- one per per-event and output check that decides
on exact-hypothesis inputs -- a `drlab search` of the study's fixed budget maximises the check's
worst ratio (its verify.json /worst/ratio) over a space of inputs; beside it the worst ratio the
thesis suite's own cases reached (the corpus: the `worst_ratios` of SUITE_DIR/summary.json).

    python3 experiments/tightness.py results/thesis [--drlab build/drlab] [--jobs N] [--only CHECK]

writes SUITE_DIR/tightness/CHECK/ (each search's directory: search.json, trace.jsonl, summary.json,
best.poly), SUITE_DIR/tightness/tightness.json (drlab.tightness/1) and SUITE_DIR/tightness.md; then
`python3 plots/tightness.py SUITE_DIR/tightness/tightness.json` draws the figure, and
experiments/thesis.py adds the findings to the claims table (a constant reached within 10 %, a
violation, a bound loose by more than 10^3).
"""
import argparse
import json
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))

# Findings (requirement 5): a search-found ratio within 10 % of the thesis's constant (the ratio is
# the check's left side over its right side: 1 is the constant), and a bound loose by more than 10^3.
TIGHT = 0.9
LOOSE = 1e-3
ATTAINED = 0.99  # the supremum reached: the ratio within 1 % of the constant


def corpus_worst(suite_dir, checks):
    """Per (check, field), the largest value of the field over the thesis suite's cases where the
    check applies (case.json's metrics.checks: the scalars of the check's worst case), and the case
    that has it; and the number of cases read."""
    worst, n = {}, 0
    cases = os.path.join(suite_dir, "cases")
    for cid in sorted(os.listdir(cases)) if os.path.isdir(cases) else []:
        try:
            with open(os.path.join(cases, cid, "case.json")) as f:
                k = json.load(f)
        except (OSError, ValueError):
            continue
        n += 1
        got = ((k.get("metrics") or {}).get("checks") or {})
        for check, field in checks:
            row = got.get(check)
            if not isinstance(row, dict) or row.get("applicable") is not True:
                continue
            v = row.get(field)
            if isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) and \
                    ((check, field) not in worst or v > worst[(check, field)]["ratio"]):
                worst[(check, field)] = {"ratio": v, "case": k.get("id"), "study": k.get("study"), "input": k.get("input")}
    return worst, n


def search_config(study, s, study_dir):
    space = study["spaces"][s["space"]]
    inp = json.loads(json.dumps(space))
    if "file" in inp:
        inp["file"] = os.path.abspath(os.path.join(study_dir, inp["file"]))
    return {"schema": "drlab.search-config/1", "name": "tightness-" + s["check"],
            "description": "tightness study: %s's worst ratio over the space %s" % (s["check"], s["space"]),
            "objective": {"check": s["check"], "value": s.get("value", "/worst/ratio"), "goal": "maximise"},
            "input": inp, "engine": s["engine"],
            "options": dict({"max_steiner": 100000, "time_limit": 60}, **s.get("options", {})),
            "checks": {"time_limit_s": 600},
            "optimiser": study["optimiser"]}


def best_check(search_dir, summary, check):
    """The check's entry of the best case's verify.json (its constants), or None."""
    best = summary.get("best")
    if not best:
        return None
    try:
        with open(os.path.join(search_dir, "cases", best["case"], "verify.json")) as f:
            v = json.load(f)
    except (OSError, ValueError):
        return None
    return next((c for c in v.get("checks", []) if c.get("name") == check), None)


def classify(best, violations):
    if violations:
        return "violation"
    if best is None:
        return "no feasible input"
    if best >= ATTAINED:
        return "attained (within 1 %)"
    if best >= TIGHT:
        return "tight (within 10 %)"
    if best < LOOSE:
        return "loose (> 10^3)"
    return "between"


def fmt(x, digits=4):
    if x is None:
        return "—"
    if isinstance(x, float):
        return "%.*g" % (digits, x)
    return str(x)


def markdown(rows, corpus_cases):
    out = ["# Tightness of the theorem checks (issue 23)", "",
           "Per check: the thesis's constant (the check's own, at the best input), the worst ratio (left side over "
           "right side; 1 is the constant) over the thesis suite's %d cases, and a `drlab search`'s best over its "
           "space (experiments/tightness.json; each search's directory under tightness/CHECK/, its input "
           "best.poly)." % corpus_cases, "",
           "| check | thesis constant | corpus worst | search best | best / corpus | evaluations (infeasible) | "
           "finding | input |",
           "| --- | --- | --- | --- | --- | --- | --- | --- |"]
    for r in rows:
        params = ", ".join("%s = %s" % (k.split(".", 1)[-1], fmt(v, 6)) for k, v in (r["best_parameters"] or {}).items())
        out.append("| `%s` | %s | %s | %s | %s | %s (%s) | %s | %s |" % (
            r["check"], fmt(r["thesis_constant"]), fmt(r["corpus_worst"]), fmt(r["search_best"]),
            fmt(r["factor"], 3), r["evaluations"], r["infeasible"], r["finding"],
            ("`tightness/%s/best.poly` (%s)" % (r["check"], params)) if r["search_best"] is not None else "—"))
    out.append("")
    notes = [r for r in rows if r.get("note")]
    if notes:
        out.append("Notes:")
        out.append("")
        for r in notes:
            out.append("- `%s`: %s" % (r["check"], r["note"]))
        out.append("")
    twice = [r for r in rows if r["factor"] is not None and r["factor"] >= 2]
    attained = [r for r in rows if r["search_best"] is not None and r["search_best"] >= ATTAINED]
    out.append("On %d of %d checks the search's best is at least twice the corpus's worst (%s); on %d the supremum "
               "is attained, the ratio within 1 %% of the constant (%s)." % (
                   len(twice), len(rows), ", ".join("`%s`" % r["check"] for r in twice) or "none", len(attained),
                   ", ".join("`%s`" % r["check"] for r in attained) or "none"))
    out.append("")
    return "\n".join(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("suite_dir", help="the thesis suite's directory (its summary.json is the corpus)")
    ap.add_argument("--drlab", default="build/drlab")
    ap.add_argument("--config", default=os.path.join(HERE, "tightness.json"))
    ap.add_argument("--jobs", type=int, default=0)
    ap.add_argument("--only", action="append", default=[], help="run only these checks (repeatable)")
    args = ap.parse_args()
    with open(args.config) as f:
        study = json.load(f)
    study_dir = os.path.dirname(os.path.abspath(args.config))
    out_dir = os.path.join(args.suite_dir, "tightness")
    os.makedirs(out_dir, exist_ok=True)
    field = lambda s: s.get("value", "/worst/ratio").rsplit("/", 1)[-1]
    corpus, corpus_cases = corpus_worst(args.suite_dir, [(s["check"], field(s)) for s in study["searches"]])
    rows = []
    for s in study["searches"]:
        if args.only and s["check"] not in args.only:
            continue
        sdir = os.path.join(out_dir, s["check"])
        os.makedirs(sdir, exist_ok=True)
        cfg = os.path.join(sdir, "search.json")
        with open(cfg, "w") as f:
            json.dump(search_config(study, s, study_dir), f, indent=1)
        cmd = [args.drlab, "search", cfg, "--out", sdir, "--quiet"] + (["--jobs", str(args.jobs)] if args.jobs else [])
        rc = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        error = rc.stderr.strip()[-400:] if rc.returncode not in (0, 1) else None
        try:
            with open(os.path.join(sdir, "summary.json")) as f:
                summary = json.load(f)
        except (OSError, ValueError):
            summary = {}
        best = (summary.get("best") or {}).get("value")
        entry = best_check(sdir, summary, s["check"]) or {}
        w = entry.get("worst") or {}
        cw = corpus.get((s["check"], field(s)))
        rows.append({"check": s["check"], "value": s.get("value", "/worst/ratio"), "engine": s["engine"], "space": s["space"], "options": s.get("options", {}),
                     "thesis_constant": w.get("thesis_constant"), "empirical_constant": w.get("empirical_constant"),
                     "corpus_worst": cw["ratio"] if cw else None, "corpus_case": cw,
                     "search_best": best, "best_parameters": (summary.get("best") or {}).get("parameters"),
                     "best_case": (summary.get("best") or {}).get("case"),
                     "factor": best / cw["ratio"] if best is not None and cw and cw["ratio"] > 0 else None,
                     "evaluations": summary.get("evaluations"), "infeasible": summary.get("infeasible"),
                     "violations": summary.get("violations"), "violation": summary.get("violation"),
                     "finding": classify(best, summary.get("violations")), "note": s.get("note"), "error": error,
                     "search_dir": os.path.relpath(sdir, args.suite_dir)})
        print("tightness %-20s best %s corpus %s (%s evaluations, %s infeasible)%s" % (
            s["check"], fmt(best), fmt(rows[-1]["corpus_worst"]), summary.get("evaluations"), summary.get("infeasible"),
            " ERROR " + error if error else ""), file=sys.stderr)
    if args.only:
        # The other checks' rows as an earlier run left them.
        try:
            with open(os.path.join(out_dir, "tightness.json")) as f:
                kept = [r for r in json.load(f).get("rows", []) if r.get("check") not in args.only]
        except (OSError, ValueError):
            kept = []
        order = [s["check"] for s in study["searches"]]
        rows = sorted(kept + rows, key=lambda r: order.index(r["check"]) if r["check"] in order else len(order))
    doc = {"schema": "drlab.tightness/1", "study": study.get("name"), "config": os.path.relpath(args.config),
           "corpus": {"suite": os.path.join(args.suite_dir, "summary.json"), "cases": corpus_cases},
           "optimiser": study["optimiser"], "rows": rows}
    with open(os.path.join(out_dir, "tightness.json.tmp"), "w") as f:
        json.dump(doc, f, indent=1)
    os.replace(os.path.join(out_dir, "tightness.json.tmp"), os.path.join(out_dir, "tightness.json"))
    with open(os.path.join(args.suite_dir, "tightness.md.tmp"), "w") as f:
        f.write(markdown(rows, corpus_cases))
    os.replace(os.path.join(args.suite_dir, "tightness.md.tmp"), os.path.join(args.suite_dir, "tightness.md"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
