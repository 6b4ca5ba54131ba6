#!/usr/bin/python3
"""The grading ratios (left side / right side over the theorem's constant, at most 1 when the
inequality holds) of every per-event check, per engine, on the thesis suite's logged runs: left,
the worst observed ratio of each check beside the bound; right, the distribution of the ratios
over all the decided events (issue 22, requirement 7), one bubble per occupied bin of the verifier's
histogram (4 bins a decade), its area the bin's share of the check's events, with the number of
events on each row.

  /usr/bin/python3 plots/grading_ratios.py results/thesis/figures.json --out grading-ratios [--summary-json J]
"""
import math

import thesis_common as tc


def bin_center(edges, i):
    """The geometric centre of bin i ([edges[i], edges[i+1]); the first from 0, the last to infinity)."""
    if i == 0:
        return edges[1] / 2
    if i + 1 >= len(edges):
        return edges[-1] * 2
    return math.sqrt(edges[i] * edges[i + 1])


def main():
    args = tc.arguments(__doc__)
    rows = [r for r in tc.load_figure(args.figures, "grading-ratios")["rows"] if r.get("worst_ratio")]
    fig, (ax, dist) = tc.plt.subplots(1, 2, figsize=(12, 0.22 * len(rows) + 1.5), sharey=True,
                                      gridspec_kw={"width_ratios": [1, 1.4]})
    engines = sorted({r["engine"] for r in rows})
    for i, e in enumerate(engines):
        idx = [k for k, r in enumerate(rows) if r["engine"] == e]
        ax.scatter([rows[k]["worst_ratio"] for k in idx], idx, color="C%d" % i, label=e, s=16)
    ax.axvline(1, color="C3", lw=1, label="the theorem's bound")
    ax.set_yticks(range(len(rows)))
    ax.set_yticklabels(["%s: %s (%s events)" % (r["engine"], r["check"], r.get("events", "?")) for r in rows],
                       fontsize=6)
    ax.set_xscale("log")
    ax.set_xlabel("worst observed ratio (left side / right side)")
    ax.set_title("Per-event grading checks: worst ratio against each constant")
    ax.legend(fontsize=7)
    for i, e in enumerate(engines):
        xs, ys, sizes = [], [], []
        for k, r in enumerate(rows):
            h = r.get("histogram")
            if r["engine"] != e or not h or not sum(h["counts"]):
                continue
            total = sum(h["counts"])
            for b, n in enumerate(h["counts"]):
                if n:
                    xs.append(bin_center(h["edges"], b))
                    ys.append(k)
                    sizes.append(4 + 120 * n / total)
        if xs:
            dist.scatter(xs, ys, s=sizes, color="C%d" % i, alpha=0.6, label=e)
    dist.axvline(1, color="C3", lw=1)
    dist.set_xscale("log")
    dist.set_xlabel("ratio / constant, every decided event (bubble area: share of the row's events)")
    dist.set_title("Distribution over the decided events")
    tc.save(fig, args.out, args.summary_json)


if __name__ == "__main__":
    tc.run(main)
