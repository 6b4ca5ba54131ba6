#!/usr/bin/env python3
"""Coverage of the theorem checks as a measured result (issue 22, requirement 3): for every check
and engine, over every verify report of the main job (results/main/summary.json's runs) and of
suite directories (the thesis suite: results/thesis/cases/*/verify.json) --

  check | engine | runs | decided (holds / FAILS) | vacuous | n/a by reason | measured | undecided |
  events or items decided | worst ratio

-- computed from the reports alone; nothing is typed. A run is *decided* when the check's verdict
is holds or FAILS on at least one event (per-event checks: details.events_checked) or item (output
checks: details.items, or the mesh itself, one item, where a check reports no count); a holds over no
event is *vacuous* and is counted apart, never as coverage. n/a and measured runs are counted by the hypothesis they name (the report's
unmet.hypothesis, with its requirement). The worst ratio is the largest of a per-event check's
cases' worst_ratio (left side / right side; <= 1 where it holds), or an output check's first
numeric `worst` field, over decided runs.

The targets are issue 22's: every per-event grading check decides on at least 20 runs and 10,000
events, every output check on at least 20 runs; each row of the per-check summary says whether it
meets them, and where not, by how much. Writes JSON (schema drlab.coverage/1) and Markdown:

  python3 experiments/coverage.py --main results/main/summary.json --suite results/thesis \\
      --json results/main/coverage.json > results/main/coverage.md
"""
import argparse
import collections
import glob
import json
import os
import sys

SCHEMA = "drlab.coverage/1"
# The per-event grading checks requirement 3 names, and its targets.
GRADING = ["lemma-2.5.4", "lemma-3.2.5", "lemma-3.3.6", "claim-3.3.4", "lemma-5.3.3", "corollary-5.3.4",
           "lemma-5.4.3", "theorem-5.4.4", "lemma-5.7.1", "lemma-5.7.2", "claim-6.1.2", "lemma-6.1.4",
           "theorem-6.1.5", "theorem-6.2.3"]
RUNS_TARGET = 20
EVENTS_TARGET = 10000
MESH_CHECKS = {"complex", "delaunay", "conformality", "angles", "holes"}


def reports_of_main(summary_path):
    summary = json.load(open(summary_path))
    for run in summary["runs"]:
        path = os.path.join(run["dir"], "verify.json")
        if os.path.exists(path):
            yield "main", run["engine"], path


def reports_of_suite(root):
    for case_json in sorted(glob.glob(os.path.join(root, "cases", "*", "case.json"))):
        path = os.path.join(os.path.dirname(case_json), "verify.json")
        if not os.path.exists(path):
            continue
        case = json.load(open(case_json))
        engine = case.get("engine", "?")
        aug = (case.get("options") or {}).get("augment")
        if aug not in (None, "none"):
            engine += "+" + aug
        yield os.path.basename(os.path.normpath(root)), engine, path


def first_number(worst):
    if isinstance(worst, (int, float)) and not isinstance(worst, bool):
        return float(worst)
    if isinstance(worst, dict):
        for v in worst.values():
            if isinstance(v, (int, float)) and not isinstance(v, bool):
                return float(v)
    return None


def amount(check):
    """(per_event, events or items decided, worst ratio) of a check's report."""
    d = check.get("details") or {}
    if d.get("per_event"):
        n = d.get("events_checked")
        if n is None:
            n = sum(c.get("events", 0) for c in d.get("cases", []))
        ratios = [c["worst_ratio"] for c in d.get("cases", []) if isinstance(c.get("worst_ratio"), (int, float))]
        return True, int(n), max(ratios) if ratios else None
    if check.get("name") == "event-replay":  # every logged event re-derived
        return False, int(d.get("events") or 0), None
    # An output check without an item count (the optimality checks) decides one claim about the mesh.
    items = d.get("items")
    return False, int(items) if isinstance(items, (int, float)) else 1, first_number(check.get("worst"))


def new_cell():
    return {"runs": 0, "holds": 0, "fails": 0, "vacuous": 0, "undecided": 0, "not_applicable": collections.Counter(),
            "measured": collections.Counter(), "amount": 0, "worst_ratio": None, "per_event": False, "sources": set()}


def build(sources):
    cells = collections.defaultdict(new_cell)  # (check, engine) -> cell
    for source, engine, path in sources:
        try:
            report = json.load(open(path))
        except (OSError, ValueError) as e:
            sys.exit("coverage.py: %s: %s" % (path, e))
        for c in report.get("checks", []):
            name = c["name"]
            if name in MESH_CHECKS:
                continue
            cell = cells[(name, engine)]
            cell["runs"] += 1
            cell["sources"].add(source)
            per_event, n, worst = amount(c)
            cell["per_event"] = cell["per_event"] or per_event
            v = c.get("verdict")
            unmet = c.get("unmet") or {}
            reason = unmet.get("hypothesis") or "?"
            if unmet.get("requires"):
                reason += ": " + unmet["requires"]
            if v in ("holds", "FAILS"):
                if n == 0:
                    cell["vacuous"] += 1
                    continue
                cell["holds" if v == "holds" else "fails"] += 1
                cell["amount"] += n
                if worst is not None and (cell["worst_ratio"] is None or worst > cell["worst_ratio"]):
                    cell["worst_ratio"] = worst
            elif v == "n/a":
                cell["not_applicable"][reason] += 1
            elif v == "measured":
                cell["measured"][reason] += 1
            else:
                cell["undecided"] += 1
    return cells


def per_check(cells):
    out = {}
    for (name, engine), cell in cells.items():
        t = out.setdefault(name, {"check": name, "per_event": cell["per_event"], "runs": 0, "decided_runs": 0,
                                  "fails": 0, "amount": 0, "engines_deciding": []})
        t["per_event"] = t["per_event"] or cell["per_event"]
        t["runs"] += cell["runs"]
        decided = cell["holds"] + cell["fails"]
        t["decided_runs"] += decided
        t["fails"] += cell["fails"]
        t["amount"] += cell["amount"]
        if decided:
            t["engines_deciding"].append(engine)
    for t in out.values():
        t["engines_deciding"].sort()
        t["target_runs"] = RUNS_TARGET
        t["target_events"] = EVENTS_TARGET if t["check"] in GRADING else None
        t["meets_target"] = t["decided_runs"] >= RUNS_TARGET and (t["target_events"] is None or
                                                                   t["amount"] >= EVENTS_TARGET)
    return out


def to_json(cells, checks, inputs):
    rows = []
    for (name, engine), c in sorted(cells.items()):
        rows.append({"check": name, "engine": engine, "per_event": c["per_event"], "runs": c["runs"],
                     "holds": c["holds"], "fails": c["fails"], "vacuous": c["vacuous"], "undecided": c["undecided"],
                     "not_applicable": dict(c["not_applicable"]), "measured": dict(c["measured"]),
                     "events_or_items_decided": c["amount"], "worst_ratio": c["worst_ratio"],
                     "sources": sorted(c["sources"])})
    return {"schema": SCHEMA,
            "what": "per check and engine, over the verify reports of the sources: runs decided (holds / FAILS on at "
                    "least one event or item), vacuous (holds on none), n/a and measured by the hypothesis they name, "
                    "undecided; events (per-event checks) or items (output checks) decided; the worst ratio",
            "sources": inputs, "targets": {"runs": RUNS_TARGET, "events": EVENTS_TARGET, "grading_checks": GRADING},
            "checks": [checks[k] for k in sorted(checks)], "rows": rows}


def fmt_counter(c):
    return "; ".join("%s x%d" % (k, v) for k, v in sorted(c.items(), key=lambda kv: -kv[1])) or "—"


def markdown(j):
    out = ["# Coverage of the theorem checks", "",
           "Computed by `experiments/coverage.py` from the verify reports of: %s. A run is decided when the "
           "verdict is holds or FAILS on at least one event or item; holds on none is vacuous, counted apart. "
           "Targets (issue 22): every per-event grading check decided on >= %d runs and >= %d events, every output "
           "check on >= %d runs." % (", ".join(j["sources"]), RUNS_TARGET, EVENTS_TARGET, RUNS_TARGET), "",
           "## Per check", "",
           "| check | kind | runs | decided runs | FAILS | events / items decided | engines deciding | target |",
           "| --- | --- | --- | --- | --- | --- | --- | --- |"]
    for t in j["checks"]:
        if t["meets_target"]:
            target = "met"
        else:
            short = []
            if t["decided_runs"] < RUNS_TARGET:
                short.append("%d runs short" % (RUNS_TARGET - t["decided_runs"]))
            if t["target_events"] is not None and t["amount"] < EVENTS_TARGET:
                short.append("%d events short" % (EVENTS_TARGET - t["amount"]))
            target = "**not met** (" + ", ".join(short) + ")"
        out.append("| %s | %s | %d | %d | %d | %d | %s | %s |" % (
            t["check"], "per-event" if t["per_event"] else "output", t["runs"], t["decided_runs"], t["fails"],
            t["amount"], ", ".join(t["engines_deciding"]) or "—", target))
    out += ["", "## Per check and engine", "",
            "| check | engine | runs | holds | FAILS | vacuous | undecided | n/a (by hypothesis) | measured | "
            "events / items decided | worst ratio |",
            "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for r in j["rows"]:
        out.append("| %s | %s | %d | %d | %d | %d | %d | %s | %s | %d | %s |" % (
            r["check"], r["engine"], r["runs"], r["holds"], r["fails"], r["vacuous"], r["undecided"],
            fmt_counter(r["not_applicable"]), fmt_counter(r["measured"]), r["events_or_items_decided"],
            "—" if r["worst_ratio"] is None else "%.4g" % r["worst_ratio"]))
    return "\n".join(out) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--main", action="append", default=[], help="a main-job summary.json (repeatable)")
    ap.add_argument("--suite", action="append", default=[], help="a suite output directory (repeatable)")
    ap.add_argument("--json", help="write the JSON (schema %s) here" % SCHEMA)
    a = ap.parse_args()
    if not a.main and not a.suite:
        ap.error("give at least one --main or --suite")
    sources = []
    for m in a.main:
        if not os.path.exists(m):
            sys.exit("coverage.py: %s: no such file" % m)
        sources += list(reports_of_main(m))
    for s in a.suite:
        if not os.path.isdir(s):
            sys.exit("coverage.py: %s: not a directory" % s)
        sources += list(reports_of_suite(s))
    cells = build(sources)
    j = to_json(cells, per_check(cells), a.main + a.suite)
    if a.json:
        with open(a.json + ".tmp", "w") as f:
            json.dump(j, f, indent=1)
        os.replace(a.json + ".tmp", a.json)
    sys.stdout.write(markdown(j))


if __name__ == "__main__":
    main()
