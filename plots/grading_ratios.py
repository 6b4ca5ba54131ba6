#!/usr/bin/python3
"""The observed worst grading ratio (left side / right side, at most 1 when the inequality
holds) of every per-event check of issue #12, per engine, on the thesis suite's logged runs:
how far from each theorem's constant the runs stay.

  /usr/bin/python3 plots/grading_ratios.py results/thesis/figures.json --out grading-ratios [--summary-json J]
"""
import thesis_common as tc


def main():
    args = tc.arguments(__doc__)
    rows = [r for r in tc.load_figure(args.figures, "grading-ratios")["rows"] if r.get("worst_ratio")]
    fig, ax = tc.plt.subplots(figsize=(7, 0.22 * len(rows) + 1.5))
    engines = sorted({r["engine"] for r in rows})
    for i, e in enumerate(engines):
        idx = [k for k, r in enumerate(rows) if r["engine"] == e]
        ax.scatter([rows[k]["worst_ratio"] for k in idx], idx, color="C%d" % i, label=e, s=16)
    ax.axvline(1, color="C3", lw=1, label="the theorem's bound")
    ax.set_yticks(range(len(rows)))
    ax.set_yticklabels(["%s: %s" % (r["engine"], r["check"]) for r in rows], fontsize=6)
    ax.set_xscale("log")
    ax.set_xlabel("worst observed ratio (left side / right side)")
    ax.set_title("Per-event grading checks: worst ratio against each constant")
    ax.legend(fontsize=7)
    tc.save(fig, args.out, args.summary_json)


if __name__ == "__main__":
    tc.run(main)
