#!/usr/bin/python3
"""Figures 27 and 28 (section 5.8): Corollary 5.7.3's optimality constant zeta(theta*) and the
naive zeta'(theta*) (left), and its factors zeta_m (Steiner midpoints) and zeta_t (Steiner
circumcenters) (right), against theta*, for Algorithm 4, the Feature Size Augmenter, at gamma = (5 + sqrt 13)/2
(Claim 4.2.3 states (3 + sqrt 13)/2, which is false: verify/hypotheses/constants.h)
and kappa-hat = arcsin 2^(-7/6); the thesis suite's measured upper bounds on |P'|/|P''|,
|P_m|/|P''| and |P_t|/|P''| (adaptive after Algorithms 2 and 4, P'' any mesh conforming to the
input with angles >= alpha) overlaid: filled where the corollary's hypotheses hold, hollow where
only the input-shape hypotheses fail and the ratio is measured without a verdict.

  /usr/bin/python3 plots/figure_27_28.py results/thesis/figures.json --out figure-27-28 [--summary-json J]
"""
import thesis_common as tc


def main():
    args = tc.arguments(__doc__)
    d = tc.load_figure(args.figures, "figures-27-28")
    fig, _ = tc.optimality_figure(
        d["curve"], d["runs"], "theta_star_deg", "theta* (degrees)",
        [("zeta", "zeta(theta*)", "-"), ("zeta_prime", "zeta'(theta*) (naive)", "--")],
        [("zeta_m", "zeta_m(theta*) (midpoints)", "-"), ("zeta_t", "zeta_t(theta*) (circumcenters)", "--")],
        ("Figure 27: optimality constant", "Figure 28: midpoints against circumcenters"))
    tc.save(fig, args.out, args.summary_json)


if __name__ == "__main__":
    tc.run(main)
