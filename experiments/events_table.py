#!/usr/bin/env python3
"""The per-event checks of the main job (issue #12, requirement 6): for each engine with an event
log, one row per per-event claim and case --

  theorem | case | applicable | events | violations | worst ratio | empirical constant | thesis constant

-- over every input the main job meshed with it. Every number is read from the verify.json files
that results/main/summary.json lists (the checks `drlab verify --events ... --theorems all`
marks with details.per_event); nothing is typed. "applicable" counts the inputs on which the
check's hypotheses held (the reasons it did not, with the inputs, are in the JSON); the worst
ratio is the largest (left side / right side) over them, and the empirical and thesis constants
are those of that worst run (a theorem's constant depends on the input's theta*, so each row
names the input). Where a check measured without its hypothesis (details.measured_without_hypothesis:
Lemma 5.4.3 on input that breaks Assumption 5.4.1, Claim 6.1.2 without a stated gamma) the
largest measured value is given too, with no verdict. Writes JSON (schema drlab.events-table/1) and Markdown:

  python3 experiments/events_table.py results/main/summary.json --json results/main/events.json \\
      > results/main/events.md
"""
import argparse
import json
import os
import sys

SCHEMA = "drlab.events-table/1"


def input_name(run):
    return os.path.splitext(os.path.basename(run["input"]))[0]


def rows_of(check):
    """(case name, claim, events, violations, empirical, thesis constant, worst ratio, step) per
    case of one per-event check that applied; claims without cases give one row from their parts."""
    d = check["details"]
    if "cases" in d:
        for c in d["cases"]:
            yield {"case": c["case"], "claim": c["claim"], "events": c["events"], "violations": c["violations"],
                   "empirical_constant": c.get("empirical_constant"), "thesis_constant": c.get("thesis_constant"),
                   "worst_ratio": c.get("worst_ratio"), "worst_step": c.get("worst_step")}
        return
    violations = sum(p.get("count", 0) for p in d.get("parts", []))
    yield {"case": "", "claim": check["what"], "events": d.get("events_checked", 0), "violations": violations,
           "empirical_constant": None, "thesis_constant": None, "worst_ratio": None, "worst_step": None}


def build(summary):
    engines = {}
    for run in summary["runs"]:
        path = os.path.join(run["dir"], "verify.json")
        if not os.path.exists(path):
            continue
        report = json.load(open(path))
        checks = [c for c in report["checks"] if c["details"].get("per_event")]
        if not checks:
            continue
        table = engines.setdefault(run["engine"], {})
        for c in checks:
            d = c["details"]
            theorem = d.get("theorem", c["name"])
            if not d.get("applicable", False):
                key = (theorem, c["name"], None)
                row = table.setdefault(key, new_row(theorem, c["name"], "", c["what"]))
                row["inputs_total"] += 1
                row["not_applicable"].setdefault(d.get("hypothesis_not_met", "?"), []).append(input_name(run))
                # Measured where only the hypothesis fails (Lemma 5.4.3 without Assumption 5.4.1,
                # Claim 6.1.2 without a stated gamma): the largest value, no verdict.
                m = d.get("measured_without_hypothesis")
                if m and m.get("empirical_constant") is not None:
                    row["events_measured"] += m.get("events", 0)
                    if row["measured_max"] is None or m["empirical_constant"] > row["measured_max"]:
                        row["measured_max"] = m["empirical_constant"]
                        row["measured_input"] = input_name(run)
                continue
            for r in rows_of(c):
                key = (theorem, c["name"], r["case"])
                row = table.setdefault(key, new_row(theorem, c["name"], r["case"], r["claim"]))
                row["inputs_total"] += 1
                row["inputs_applicable"] += 1
                row["events"] += r["events"]
                row["violations"] += r["violations"]
                if r["worst_ratio"] is not None and (row["worst_ratio"] is None or r["worst_ratio"] > row["worst_ratio"]):
                    for k in ("worst_ratio", "worst_step", "empirical_constant", "thesis_constant"):
                        row[k] = r[k]
                    row["worst_input"] = input_name(run)
    out = {}
    for engine, table in engines.items():
        # The not-applicable tallies of a check whose cases applied elsewhere join each case's row.
        merged = {}
        for (theorem, name, case), row in table.items():
            if case is None:
                continue
            merged[(theorem, name, case)] = row
        for (theorem, name, case), row in table.items():
            if case is not None:
                continue
            targets = [r for (t, n, c), r in merged.items() if n == name]
            if not targets:
                merged[(theorem, name, "")] = row
                continue
            for t in targets:
                t["inputs_total"] += row["inputs_total"]
                t["events_measured"] += row["events_measured"]
                if row["measured_max"] is not None and (t["measured_max"] is None or
                                                        row["measured_max"] > t["measured_max"]):
                    t["measured_max"], t["measured_input"] = row["measured_max"], row["measured_input"]
                for why, inputs in row["not_applicable"].items():
                    t["not_applicable"].setdefault(why, []).extend(inputs)
        out[engine] = [merged[k] for k in merged]
    return out


def new_row(theorem, name, case, claim):
    return {"theorem": theorem, "check": name, "case": case, "claim": claim, "inputs_applicable": 0,
            "inputs_total": 0, "not_applicable": {}, "events": 0, "violations": 0, "worst_ratio": None,
            "worst_step": None, "worst_input": None, "empirical_constant": None, "thesis_constant": None,
            "events_measured": 0, "measured_max": None, "measured_input": None}


def fmt(x):
    return "—" if x is None else f"{x:.4g}"


def markdown(engines):
    lines = ["# Per-event checks of the main job", "",
             "Computed by experiments/events_table.py from the verify.json files of results/main/summary.json "
             "(`drlab verify --events DIR/events.jsonl --theorems all`). *applicable*: inputs on which the "
             "check's hypotheses held, of the inputs the engine meshed; *worst ratio*: the largest left side / "
             "(thesis constant x right side) over them (above 1 is a violation); the empirical and thesis constants "
             "are those of the worst run (the input in brackets). Why a check did not apply is in events.json.", ""]
    for engine in sorted(engines):
        lines += [f"## {engine}", "",
                  "| theorem | case | applicable | events | violations | worst ratio | empirical constant | "
                  "thesis constant |",
                  "|---|---|---|---|---|---|---|---|"]
        for r in engines[engine]:
            worst = fmt(r["worst_ratio"])
            if r["worst_input"]:
                worst += f" ({r['worst_input']}, step {r['worst_step']})"
            empirical = fmt(r["empirical_constant"])
            if r["measured_max"] is not None:  # where the hypothesis failed: measured, no verdict
                empirical += (f"; measured without the hypothesis: {fmt(r['measured_max'])} "
                              f"({r['measured_input']}, {r['events_measured']} events)")
            lines.append(f"| {r['theorem']} | {r['case'] or '—'} | {r['inputs_applicable']}/{r['inputs_total']} | "
                         f"{r['events']} | {r['violations']} | {worst} | {empirical} | "
                         f"{fmt(r['thesis_constant'])} |")
        lines.append("")
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("summary", help="results/main/summary.json (schema drlab.main-summary/1)")
    ap.add_argument("--json", help="also write the table as JSON here")
    a = ap.parse_args()
    summary = json.load(open(a.summary))
    if summary.get("schema") != "drlab.main-summary/1":
        sys.exit(f"{a.summary}: not a drlab.main-summary/1 file (schema {summary.get('schema')!r})")
    engines = build(summary)
    if a.json:
        doc = {"schema": SCHEMA,
               "what": "per engine, each per-event check and case of issue #12 over the main job's inputs: "
                       "inputs where it applied, events checked, violations, the worst ratio with its input and "
                       "step, and the empirical beside the thesis constant of that run",
               "context": summary.get("context"), "engines": engines}
        tmp = a.json + ".tmp"
        with open(tmp, "w") as f:
            json.dump(doc, f, indent=1)
            f.write("\n")
        os.replace(tmp, a.json)
    print(markdown(engines))


if __name__ == "__main__":
    main()
