#!/usr/bin/python3
"""The kappa sweep (issue #13's empirical tables): per input, each engine's Steiner points
against kappa, ok runs joined by lines and runs that did not end ok marked x; the last panel,
the bisection's bracket [terminating, failing] of the largest kappa at which each engine ends
ok on each input (within the study's Steiner-point budget).

  /usr/bin/python3 plots/kappa_sweep.py results/thesis/figures.json --out kappa-sweep [--summary-json J]
"""
import math

import thesis_common as tc


def main():
    args = tc.arguments(__doc__)
    d = tc.load_figure(args.figures, "kappa-sweep")
    runs = d["runs"]
    inputs = sorted({r["input"] for r in runs})
    engines = sorted({r["engine"] for r in runs})
    colour = {e: "C%d" % i for i, e in enumerate(engines)}
    try:
        bisect = tc.load_figure(args.figures, "kappa-bisect")["rows"]
    except SystemExit:
        bisect = []
    panels = len(inputs) + (1 if bisect else 0)
    cols = min(4, panels)
    rows = math.ceil(panels / cols)
    fig, axes = tc.plt.subplots(rows, cols, figsize=(3.6 * cols, 3.1 * rows), squeeze=False)
    flat = [a for row in axes for a in row]
    for ax, inp in zip(flat, inputs):
        for e in engines:
            rs = sorted((r for r in runs if r["input"] == inp and r["engine"] == e), key=lambda r: r["kappa_deg"])
            ok = [r for r in rs if r["outcome"] == "ok" and r["steiner_points"] is not None]
            bad = [r for r in rs if r["outcome"] != "ok" and r["steiner_points"] is not None]
            if ok:
                ax.plot([r["kappa_deg"] for r in ok], [max(r["steiner_points"], 1) for r in ok], "o-", ms=3,
                        color=colour[e], label=e)
            if bad:
                ax.scatter([r["kappa_deg"] for r in bad], [max(r["steiner_points"], 1) for r in bad], marker="x",
                           color=colour[e], label=e + " (not ok)")
        ax.set_yscale("log")
        ax.set_title(inp, fontsize=9)
        ax.set_xlabel("kappa (degrees)")
        ax.set_ylabel("Steiner points")
    flat[0].legend(fontsize=6)
    if bisect:
        ax = flat[len(inputs)]
        labels = []
        for i, r in enumerate(b for b in bisect if b["terminating_deg"] is not None and b["failing_deg"] is not None):
            ax.plot([r["terminating_deg"], r["failing_deg"]], [i, i], "-", lw=3, color=colour.get(r["engine"], "k"))
            labels.append("%s / %s" % (r["input"], r["engine"]))
        ax.set_yticks(range(len(labels)))
        ax.set_yticklabels(labels, fontsize=5)
        ax.set_xlabel("largest terminating kappa (bisection bracket, degrees)")
        ax.set_title("largest kappa that ends ok", fontsize=9)
    for ax in flat[panels:]:
        ax.axis("off")
    fig.suptitle("Steiner points against kappa per engine")
    fig.tight_layout()
    tc.save(fig, args.out, args.summary_json)


if __name__ == "__main__":
    tc.run(main)
