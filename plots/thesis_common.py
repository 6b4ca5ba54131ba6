"""Shared by the thesis figure scripts (plots/figure_*.py): reading results/thesis/figures.json
(schema drlab.thesis-figures/1; an unknown schema is refused with exit 2, unknown fields are
ignored), writing PNG and PDF, and the --summary-json record of what was drawn, read back from
the figure's artists (schema drlab.thesis-plot/1) so that tests check the picture's content."""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402,F401

SCHEMA = "drlab.thesis-figures/1"


_loaded = []  # (path, key) of the figures a script read: where a malformed field is reported


def load_figure(path, key):
    try:
        with open(path) as f:
            j = json.load(f)
    except (OSError, ValueError, RecursionError) as e:
        fail("%s: %s" % (path, e))
    if not isinstance(j, dict):
        fail("%s: not a JSON object" % path)
    if j.get("schema") != SCHEMA:
        fail("%s: schema %r, expected %r" % (path, j.get("schema"), SCHEMA))
    figs = j.get("figures", {})
    if not isinstance(figs, dict):
        fail("%s: \"figures\" is not an object" % path)
    if key not in figs:
        fail("%s: no figure %r (have %s)" % (path, key, ", ".join(sorted(figs))))
    if not isinstance(figs[key], dict):
        fail("%s: figure %r is not an object" % (path, key))
    _loaded.append((path, key))
    return figs[key]


def run(main):
    """Runs a figure script's main: a figure whose fields are missing or of the wrong type ends
    with exit 2 naming the file, the figure and what was wrong, never a Python traceback (issue 26).
    The scripts read nothing but figures.json, so such an error is the file's."""
    try:
        main()
    except (KeyError, TypeError, ValueError, IndexError, AttributeError, ZeroDivisionError, OverflowError) as e:
        where = ", ".join("%s: figure %r" % pk for pk in _loaded) or "figures.json"
        what = "missing field %s" % e if isinstance(e, KeyError) else "%s: %s" % (type(e).__name__, e)
        fail("%s: malformed figure data (%s)" % (where, what))


def fail(msg):
    print(msg, file=sys.stderr)
    sys.exit(2)


def drawn(fig):
    """Every axes' labels, scales and line/scatter series (label and data) of `fig`."""
    axes = []
    for ax in fig.axes:
        series = []
        for line in ax.get_lines():
            x, y = line.get_xdata(), line.get_ydata()
            series.append({"label": line.get_label(), "kind": "line", "x": [float(v) for v in x],
                           "y": [float(v) for v in y]})
        for coll in ax.collections:
            offs = coll.get_offsets()
            if len(offs):
                series.append({"label": coll.get_label(), "kind": "scatter", "x": [float(p[0]) for p in offs],
                               "y": [float(p[1]) for p in offs]})
        axes.append({"title": ax.get_title(), "xlabel": ax.get_xlabel(), "ylabel": ax.get_ylabel(),
                     "xscale": ax.get_xscale(), "yscale": ax.get_yscale(), "series": series})
    return {"schema": "drlab.thesis-plot/1", "axes": axes}


def save(fig, out, summary_json=None):
    fig.savefig(out + ".png", dpi=110, bbox_inches="tight")
    fig.savefig(out + ".pdf", bbox_inches="tight")
    if summary_json:
        with open(summary_json, "w") as f:
            json.dump(drawn(fig), f, indent=1)


def arguments(doc):
    import argparse
    ap = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("figures", help="results/thesis/figures.json (experiments/thesis.py)")
    ap.add_argument("--out", required=True, help="output prefix: writes OUT.png and OUT.pdf")
    ap.add_argument("--summary-json", help="also write what was drawn (schema drlab.thesis-plot/1)")
    return ap.parse_args()


def optimality_figure(curve, runs, x, xlabel, left, right, titles):
    """Figures 27-28 and 36-37: an optimality constant and its naive form (left), its factors
    zeta_m and zeta_t (right), against x, each on a log scale, with the runs' measured upper bounds
    on |P'|/|P''| (left) and |P_m|/|P''|, |P_t|/|P''| (right) overlaid -- filled where the theorem's
    hypotheses hold, hollow where the ratio was measured without them. `left` and `right` are
    [(curve field, label, style)]."""
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    xs = [p[x] for p in curve]
    for ax, lines, fields in ((axes[0], left, [("ratio_upper", "|P'|/|P''|", "o")]),
                              (axes[1], right, [("on_segments_upper", "|P_m|/|P''|", "^"),
                                                ("circumcenters_upper", "|P_t|/|P''|", "s")])):
        for field, label, style in lines:
            ax.plot(xs, [p[field] for p in curve], style, label=label)
        for field, what, marker in fields:
            for applicable, how in ((True, "certified"), (False, "hypothesis not met")):
                rs = [r for r in runs if r.get("applicable", True) == applicable and r.get(field) is not None]
                if rs:
                    colour = "C2" if marker == "o" else "C3"
                    ax.scatter([r[x] for r in rs], [r[field] for r in rs], s=14, marker=marker,
                               facecolors=colour if applicable else "none", edgecolors=colour,
                               label="measured %s (%s)" % (what, how))
        ax.set_yscale("log")
        ax.set_xlabel(xlabel)
        ax.legend(fontsize=7)
    axes[0].set_ylabel("|P'| / |P''| bound")
    axes[1].set_ylabel("factor of zeta")
    axes[0].set_title(titles[0])
    axes[1].set_title(titles[1])
    return fig, axes
