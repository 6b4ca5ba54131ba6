#!/usr/bin/python3
"""Figure 29 (section 5.8): the sliver pair after Algorithm 2 under adaptive, output triangles
against 1/theta* (theta* in radians): the thesis's Omega(1/theta*).

  /usr/bin/python3 plots/figure_29.py results/thesis/figures.json --out figure-29 [--summary-json J]
"""
import math

import thesis_common as tc


def main():
    args = tc.arguments(__doc__)
    d = tc.load_figure(args.figures, "figure-29")
    runs = [r for r in d["runs"] if r.get("outcome") == "ok" and r.get("triangles")]
    x = [1 / math.radians(r["theta_star_deg"]) for r in runs]
    y = [r["triangles"] for r in runs]
    fig, ax = tc.plt.subplots(figsize=(5.5, 4))
    ax.plot(x, y, "o-", label="measured triangles (adaptive + bra-all)")
    ax.set_xlabel("1 / theta* (theta* in radians)")
    ax.set_ylabel("output triangles")
    ax.set_title("Figure 29: Omega(1/theta*) triangles")
    ax.legend(fontsize=8)
    tc.save(fig, args.out, args.summary_json)


if __name__ == "__main__":
    tc.run(main)
