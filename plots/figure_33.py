#!/usr/bin/python3
"""Figure 33 (Lemma 7.2.1): sqrt(h_alpha^2 + 1) tan(alpha)/2 g_alpha(-arctan(1/h_alpha)) against
alpha, from `drlab constants --alpha` (figure33_value); the thesis: least, sqrt 3/2, at
alpha = pi/3.

  /usr/bin/python3 plots/figure_33.py results/thesis/figures.json --out figure-33 [--summary-json J]
"""
import math

import thesis_common as tc


def main():
    args = tc.arguments(__doc__)
    d = tc.load_figure(args.figures, "figure-33")
    fig, ax = tc.plt.subplots(figsize=(5.5, 4))
    ax.plot([p["alpha_deg"] for p in d["curve"]], [p["value"] for p in d["curve"]], "-",
            label="sqrt(h^2+1) tan(alpha)/2 g(-arctan(1/h))")
    ax.axhline(math.sqrt(3) / 2, color="0.5", ls=":", label="sqrt 3 / 2")
    ax.set_yscale("log")
    ax.set_xlabel("alpha (degrees)")
    ax.set_ylabel("Lemma 7.2.1's lower bound on k_psi")
    ax.set_title("Figure 33: least sqrt 3/2 at alpha = 60 degrees")
    ax.legend(fontsize=8)
    tc.save(fig, args.out, args.summary_json)


if __name__ == "__main__":
    tc.run(main)
