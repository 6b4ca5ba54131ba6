#!/usr/bin/python3
"""Figure 26 (section 5.6): the guaranteed minimum output angle of the adaptive algorithm,
min(arcsin 2^(-7/6), arctan(sin theta* / (2 - cos theta*))), and the previous bound
arcsin(sin(theta*/2) / sqrt 2), against theta*; the minimum angles measured over the thesis
suite's random inputs (adaptive after Algorithm 2, and adaptive-shells) overlaid.

  /usr/bin/python3 plots/figure_26.py results/thesis/figures.json --out figure-26 [--summary-json J]
"""
import thesis_common as tc


def main():
    args = tc.arguments(__doc__)
    d = tc.load_figure(args.figures, "figure-26")
    fig, ax = tc.plt.subplots(figsize=(5.5, 4))
    t = [p["theta_star_deg"] for p in d["curve"]]
    ax.plot(t, [p["alpha_deg"] for p in d["curve"]], "-", label="guaranteed (Corollary 5.6.1)")
    ax.plot(t, [p["previous_bound_deg"] for p in d["curve"]], ":", label="previous bound")
    groups = {}
    for r in d["runs"]:
        if r.get("outcome") == "ok" and r.get("theta_star_deg") is not None:
            label = r.get("engine", "?") + ("+" + r["augment"] if r.get("augment") not in (None, "none") else "")
            groups.setdefault(label, []).append(r)
    for label, rs in sorted(groups.items()):
        ax.scatter([r["theta_star_deg"] for r in rs], [r["min_angle_deg"] for r in rs], s=12,
                   label="measured: " + label)
    ax.set_xlabel("theta* (degrees)")
    ax.set_ylabel("minimum output angle (degrees)")
    ax.set_xlim(0, 90)
    ax.set_title("Figure 26: minimum output angle against theta*")
    ax.legend(fontsize=8)
    tc.save(fig, args.out, args.summary_json)


if __name__ == "__main__":
    tc.run(main)
