#!/usr/bin/python3
"""Plot any metric of a suite's cases against any of their options.

  /usr/bin/python3 plots/suite_plot.py SUMMARY --x OPTION --y METRIC [--by FIELD[,FIELD...]]
        [--where FIELD=VALUE]... [--out FILE] [--log-y] [--title TEXT] [--summary-json FILE]

SUMMARY is DIR/summary.json of `drlab suite` (or DIR itself). Every case row is one point:
--x names a mesh option of the configuration (min_angle, max_steiner, augment, ...; looked up
in the row's "options" first) or any field of the row; --y any numeric field of the row, a
dotted path into its objects (vertices, triangles, engine_s, angles_deg.min, angles_deg.max,
counts_by_kind.circumcenter, counts_by_kind.steiner, worst_ratios.NAME: docs/suite.md lists the
row's fields); --by groups the points into one line per value (engine, input, study, status,
outcome, or an option; several fields, comma-separated: one line per combination), and
--where FIELD=VALUE keeps the rows whose FIELD reads VALUE (an input reads as its file's name or
its generator's). A series with several points at one x (a field that varies and is not in
--by) is drawn as points without a line, and a note names the fields that vary. Rows whose y is null (a case without a mesh; a metric the engine
does not record) are left out and counted in the legend. Non-numeric x values (augment names)
are placed in their order of appearance.

The picture goes to --out (default: DIR/plot-METRIC-vs-OPTION[-by-FIELD].png; the format follows
the extension). --summary-json writes what was drawn (schema drlab.suite-plot/1): per series, the
points in order. Exit 2 with a message naming the field when no row has it. Debian's
python3-matplotlib (scripts/install-deps.sh), hence /usr/bin/python3.
"""
import argparse
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

MISSING = object()


def lookup(row, path):
    """The value at a dotted path of the row (MISSING when a step is absent)."""
    v = row
    for part in path.split("."):
        if isinstance(v, dict) and part in v:
            v = v[part]
        else:
            return MISSING
    return v


def field(row, name, prefer_options):
    if prefer_options:
        v = lookup(row.get("options") or {}, name)
        if v is not MISSING:
            return v
    return lookup(row, name)


def label(v):
    if isinstance(v, dict):
        if "file" in v:
            return os.path.basename(str(v["file"]))
        if "generator" in v:
            params = ",".join(f"{k}={p}" for k, p in sorted((v.get("params") or {}).items()))
            return v["generator"] + (f"({params})" if params else "") + (f" s{v['seed']}" if v.get("seed") else "")
        return json.dumps(v, sort_keys=True)
    return str(v)


def fields_of(rows):
    names = set()

    def walk(v, prefix):
        if isinstance(v, dict):
            for k, x in v.items():
                walk(x, f"{prefix}.{k}" if prefix else k)
        else:
            names.add(prefix)
    for r in rows:
        walk({k: v for k, v in r.items() if k != "options"}, "")
        for k in (r.get("options") or {}):
            names.add(k)
    return sorted(names)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("summary", help="DIR/summary.json of drlab suite, or DIR")
    ap.add_argument("--x", required=True, help="an option (min_angle, ...) or a field of the case rows")
    ap.add_argument("--y", required=True, help="a numeric field, dotted into objects (angles_deg.min, vertices, ...)")
    ap.add_argument("--by", help="one line per value of this field, or comma-separated fields (engine, input, ...)")
    ap.add_argument("--where", action="append", default=[], metavar="FIELD=VALUE",
                    help="keep only the rows whose FIELD reads VALUE (repeatable)")
    ap.add_argument("--out", help="output image (default: DIR/plot-Y-vs-X[-by-FIELD].png)")
    ap.add_argument("--log-y", action="store_true", help="logarithmic y axis")
    ap.add_argument("--title", help="the title (default: the suite's name)")
    ap.add_argument("--summary-json", help="also write what was drawn to this JSON file")
    a = ap.parse_args(argv)
    path = os.path.join(a.summary, "summary.json") if os.path.isdir(a.summary) else a.summary
    try:
        with open(path) as f:
            summary = json.load(f)
        rows = summary["cases"]
    except (OSError, ValueError, KeyError, TypeError) as e:
        print(f"plots/suite_plot.py: cannot read the suite summary {path}: {e}", file=sys.stderr)
        return 2
    by = [b for b in (a.by or "").split(",") if b]
    where = []
    for w in a.where:
        if "=" not in w:
            print(f"plots/suite_plot.py: --where {w}: expected FIELD=VALUE", file=sys.stderr)
            return 2
        where.append(tuple(w.split("=", 1)))
    for name, prefer in [(a.x, True), (a.y, False)] + [(b, True) for b in by] + [(f, True) for f, _ in where]:
        if not any(field(r, name, prefer) is not MISSING for r in rows):
            print(f"plots/suite_plot.py: no case of {path} has the field '{name}' (fields: "
                  f"{', '.join(fields_of(rows))})", file=sys.stderr)
            return 2
    series, skipped, categories = {}, {}, []
    def reads(value, wanted):
        if label(value) == wanted:
            return True
        return isinstance(value, dict) and wanted in (os.path.basename(str(value.get("file", ""))), value.get("generator"))
    rows = [r for r in rows if all(reads(field(r, f, True), v) for f, v in where)]
    for r in rows:
        x, y = field(r, a.x, True), field(r, a.y, False)
        group = ", ".join(label(field(r, b, True)) for b in by) if by else a.y
        if x is MISSING or x is None or not isinstance(y, (int, float)) or isinstance(y, bool):
            skipped[group] = skipped.get(group, 0) + 1
            continue
        if not isinstance(x, (int, float)) or isinstance(x, bool):
            x = label(x)
            if x not in categories:
                categories.append(x)
        series.setdefault(group, []).append((x, y))
    categorical = bool(categories)
    fig, ax = plt.subplots(figsize=(7, 4.5))
    drawn, notes = {}, []
    for group in sorted(series):
        pts = series[group]
        key = (lambda p: categories.index(p[0]) if isinstance(p[0], str) else p[0])
        pts.sort(key=lambda p: (key(p), p[1]))
        xs = [categories.index(p[0]) if categorical else p[0] for p in pts]
        n_skip = skipped.get(group, 0)
        name = group + (f" ({n_skip} without a value)" if n_skip else "")
        repeated = len(set(xs)) < len(xs)
        ax.plot(xs, [p[1] for p in pts], marker="o", markersize=4, linewidth=0 if repeated else 1, label=name)
        drawn[group] = [{"x": p[0], "y": p[1]} for p in pts]
        if repeated:
            notes.append(group)
    if categorical:
        ax.set_xticks(range(len(categories)), categories)
    if a.log_y:
        ax.set_yscale("log")
    ax.set_xlabel(a.x)
    ax.set_ylabel(a.y)
    ax.grid(True, alpha=0.3)
    if drawn:
        ax.legend(fontsize=8, title=",".join(by) or None)
    if notes:
        varying = [k for k in ("input", "study", "engine") + tuple(sorted({o for r in rows for o in (r.get("options") or {})}))
                   if k not in by and k != a.x and len({label(field(r, k, True)) for r in rows}) > 1]
        print(f"plots/suite_plot.py: several points at one {a.x} in {', '.join(notes)}: drawn as points; "
              f"these fields vary too: {', '.join(varying) or '(none)'} (add them to --by, or --where)", file=sys.stderr)
    suite = (summary.get("suite") or {}).get("name", "")
    ax.set_title(a.title or f"{suite}: {a.y} against {a.x}" + (f" by {', '.join(by)}" if by else ""), fontsize=10)
    out = a.out or os.path.join(os.path.dirname(os.path.abspath(path)),
                                f"plot-{a.y}-vs-{a.x}" + (f"-by-{'-'.join(by)}" if by else "") + ".png")
    fig.savefig(out, dpi=150, bbox_inches="tight")
    if a.summary_json:
        with open(a.summary_json, "w") as f:
            json.dump({"schema": "drlab.suite-plot/1", "summary": path, "out": out, "x": a.x, "y": a.y, "by": by or None,
                       "where": dict(where) or None, "points_only": notes,
                       "series": drawn, "without_value": skipped, "categories": categories or None}, f, indent=1)
            f.write("\n")
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
