#!/usr/bin/python3
"""Figure 35 / Theorem 7.3.2: on the spiral mesh on n (alpha = pi/n), the smallest certified
integral of 1/lfs_T over the spokes (p, q_i), i <= n/2, against (1/alpha) ln(1/alpha), with
ln 2 (1/alpha) ln(1/alpha) (the theorem's limit) and ln 2 / 2 (Corollary 7.3.3's eps = 1/2).

  /usr/bin/python3 plots/figure_35.py results/thesis/figures.json --out figure-35 [--summary-json J]
"""
import math

import thesis_common as tc


def main():
    args = tc.arguments(__doc__)
    runs = tc.load_figure(args.figures, "figure-35")["runs"]
    x = [r["inv_alpha_ln_inv_alpha"] for r in runs]
    fig, ax = tc.plt.subplots(figsize=(5.5, 4))
    ax.plot(x, [r["integral_lo"] for r in runs], "o-", label="measured: smallest spoke integral (lower end)")
    ax.plot(x, [math.log(2) * v for v in x], "--", label="ln 2 (1/alpha) ln(1/alpha)")
    ax.plot(x, [math.log(2) / 2 * v for v in x], ":", label="(ln 2 / 2) (1/alpha) ln(1/alpha)")
    for r, xv in zip(runs, x):
        ax.annotate("n=%d" % r["n"], (xv, r["integral_lo"]), fontsize=7, xytext=(3, -9), textcoords="offset points")
    ax.set_xlabel("(1/alpha) ln(1/alpha), alpha = pi/n")
    ax.set_ylabel("integral of 1/lfs_T along a spoke")
    ax.set_title("Figure 35: spiral meshes, Theorem 7.3.2")
    ax.legend(fontsize=7)
    tc.save(fig, args.out, args.summary_json)


if __name__ == "__main__":
    tc.run(main)
