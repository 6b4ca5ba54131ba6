#!/usr/bin/python3
"""The tightness study's figure (issue 23, requirement 3): per check, the worst ratio (left side
over right side; 1 is the thesis's constant) of the thesis suite's corpus and of a drlab search's
best input, on a log scale, with the constant drawn at 1.

  /usr/bin/python3 plots/tightness.py results/thesis/tightness/tightness.json --out tightness [--summary-json J]
"""
import argparse
import json
import sys

import thesis_common as tc


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("tightness", help="tightness.json (experiments/tightness.py)")
    ap.add_argument("--out", required=True, help="output prefix: writes OUT.png and OUT.pdf")
    ap.add_argument("--summary-json", help="also write what was drawn (schema drlab.thesis-plot/1)")
    args = ap.parse_args()
    try:
        with open(args.tightness) as f:
            d = json.load(f)
    except (OSError, ValueError) as e:
        tc.fail("%s: %s" % (args.tightness, e))
    if not isinstance(d, dict) or d.get("schema") != "drlab.tightness/1":
        tc.fail("%s: schema %r, expected 'drlab.tightness/1'" % (args.tightness, d.get("schema") if isinstance(d, dict) else None))
    rows = d.get("rows", [])
    fig, ax = tc.plt.subplots(figsize=(max(6, 0.6 * len(rows) + 2), 4.2))
    xs = list(range(len(rows)))
    for field, label, marker in (("corpus_worst", "thesis suite's worst (corpus)", "o"),
                                 ("search_best", "drlab search's best", "^")):
        pts = [(i, r[field]) for i, r in zip(xs, rows) if isinstance(r.get(field), (int, float)) and r[field] > 0]
        ax.scatter([p[0] for p in pts], [p[1] for p in pts], marker=marker, s=36, label=label)
    ax.plot([-0.5, len(rows) - 0.5], [1, 1], "k--", label="the thesis's constant (ratio 1)")
    ax.set_yscale("log")
    ax.set_xticks(xs)
    ax.set_xticklabels([r["check"] for r in rows], rotation=60, ha="right", fontsize=8)
    ax.set_ylabel("worst ratio (left side / right side)")
    ax.set_xlabel("check")
    ax.set_title("How tight is each constant: corpus against search")
    ax.legend(fontsize=7)
    tc.save(fig, args.out, args.summary_json)


if __name__ == "__main__":
    try:
        main()
    except (KeyError, TypeError, ValueError) as e:
        print("malformed tightness.json: %s" % e, file=sys.stderr)
        sys.exit(2)
