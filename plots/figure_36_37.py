#!/usr/bin/python3
"""Figures 36 and 37 (section 7.4): Ruppert's algorithm on non-acute input, the improved
optimality constant zeta(alpha) against the naive zeta'(alpha) (left), and its factors zeta_m
and zeta_t (right, with the 1000 the thesis remarks on), against the output angle alpha =
kappa; the thesis suite's measured upper bounds on |P'|/|P''|, |P_m|/|P''|, |P_t|/|P''| of
ruppert at kappa = alpha overlaid.

  /usr/bin/python3 plots/figure_36_37.py results/thesis/figures.json --out figure-36-37 [--summary-json J]
"""
import thesis_common as tc


def main():
    args = tc.arguments(__doc__)
    d = tc.load_figure(args.figures, "figures-36-37")
    fig, axes = tc.optimality_figure(
        d["curve"], d["runs"], "alpha_deg", "alpha = kappa (degrees)",
        [("zeta", "zeta(alpha)", "-"), ("zeta_prime", "zeta'(alpha) (Mitchell only)", "--")],
        [("zeta_t", "zeta_t(alpha) (circumcenters)", "-"), ("zeta_m", "zeta_m(alpha) (midpoints)", "--")],
        ("Figure 36: Ruppert's optimality constant", "Figure 37: circumcenters and midpoints"))
    axes[1].axhline(1000, color="0.6", lw=0.8, label="1000")
    axes[1].legend(fontsize=7)
    tc.save(fig, args.out, args.summary_json)


if __name__ == "__main__":
    tc.run(main)
