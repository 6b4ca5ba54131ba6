#!/usr/bin/python3
"""Figures 27 and 28 (section 5.8): Corollary 5.7.3's optimality constant zeta(theta*) and the
naive zeta'(theta*) (left), and its factors zeta_m (Steiner midpoints) and zeta_t (Steiner
circumcenters) (right), against theta*, for the gamma = (3 + sqrt 13)/2 Feature Size Augmenter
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
    curve, runs = d["curve"], d["runs"]
    t = [p["theta_star_deg"] for p in curve]
    fig, (a27, a28) = tc.plt.subplots(1, 2, figsize=(11, 4.2))
    a27.plot(t, [p["zeta"] for p in curve], "-", label="zeta(theta*)")
    a27.plot(t, [p["zeta_prime"] for p in curve], "--", label="zeta'(theta*) (naive)")
    a28.plot(t, [p["zeta_m"] for p in curve], "-", label="zeta_m(theta*) (midpoints)")
    a28.plot(t, [p["zeta_t"] for p in curve], "--", label="zeta_t(theta*) (circumcenters)")
    for ax, fields in ((a27, [("ratio_upper", "|P'|/|P''|", "o")]),
                       (a28, [("on_segments_upper", "|P_m|/|P''|", "^"), ("circumcenters_upper", "|P_t|/|P''|", "s")])):
        for field, what, marker in fields:
            for applicable, how in ((True, "certified"), (False, "hypothesis not met")):
                rs = [r for r in runs if r["applicable"] == applicable and r.get(field) is not None]
                if rs:
                    ax.scatter([r["theta_star_deg"] for r in rs], [r[field] for r in rs], s=14, marker=marker,
                               facecolors="C2" if applicable else "none", edgecolors="C2" if marker == "o" else "C3",
                               label="measured %s (%s)" % (what, how))
        ax.set_yscale("log")
        ax.set_xlabel("theta* (degrees)")
        ax.legend(fontsize=7)
    a27.set_ylabel("|P'| / |P''| bound")
    a27.set_title("Figure 27: optimality constant")
    a28.set_ylabel("factor of zeta")
    a28.set_title("Figure 28: midpoints against circumcenters")
    tc.save(fig, args.out, args.summary_json)


if __name__ == "__main__":
    main()
