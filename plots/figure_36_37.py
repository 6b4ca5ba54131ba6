#!/usr/bin/python3
"""Figures 36 and 37 (section 7.4): Ruppert's algorithm on non-acute input, the improved
optimality constant zeta(alpha) against the naive zeta'(alpha) (left), and its factors zeta_m
and zeta_t (right), against the output angle alpha = kappa; the thesis suite's measured upper
bounds on |P'|/|P''|, |P_m|/|P''|, |P_t|/|P''| of ruppert at kappa = alpha overlaid.

  /usr/bin/python3 plots/figure_36_37.py results/thesis/figures.json --out figure-36-37 [--summary-json J]
"""
import thesis_common as tc


def main():
    args = tc.arguments(__doc__)
    d = tc.load_figure(args.figures, "figures-36-37")
    curve, runs = d["curve"], d["runs"]
    a = [p["alpha_deg"] for p in curve]
    fig, (a36, a37) = tc.plt.subplots(1, 2, figsize=(11, 4.2))
    a36.plot(a, [p["zeta"] for p in curve], "-", label="zeta(alpha)")
    a36.plot(a, [p["zeta_prime"] for p in curve], "--", label="zeta'(alpha) (Mitchell only)")
    a37.plot(a, [p["zeta_t"] for p in curve], "-", label="zeta_t(alpha) (circumcenters)")
    a37.plot(a, [p["zeta_m"] for p in curve], "--", label="zeta_m(alpha) (midpoints)")
    a37.axhline(1000, color="0.6", lw=0.8, label="1000")
    for ax, fields in ((a36, [("ratio_upper", "|P'|/|P''|", "o")]),
                       (a37, [("on_segments_upper", "|P_m|/|P''|", "^"), ("circumcenters_upper", "|P_t|/|P''|", "s")])):
        for field, what, marker in fields:
            rs = [r for r in runs if r.get(field) is not None]
            if rs:
                ax.scatter([r["alpha_deg"] for r in rs], [r[field] for r in rs], s=14, marker=marker,
                           label="measured %s (ruppert)" % what)
        ax.set_yscale("log")
        ax.set_xlabel("alpha = kappa (degrees)")
        ax.legend(fontsize=7)
    a36.set_ylabel("|P'| / |P''| bound")
    a36.set_title("Figure 36: Ruppert's optimality constant")
    a37.set_ylabel("factor of zeta")
    a37.set_title("Figure 37: circumcenters and midpoints")
    tc.save(fig, args.out, args.summary_json)


if __name__ == "__main__":
    main()
