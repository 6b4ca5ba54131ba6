#!/usr/bin/python3
"""Figure 7's threshold (Refinement Recursion (I), section 2.4): ruppert's outcome against
kappa on the recursion-1 input, plain and with S0's midpoint given -- the grid study's runs and
the bisection's probes, ok (o) or not (x) -- beside the thesis's arcsin(1/sqrt 73) = 6.72
degrees and the closed form of the triangle that decides termination on the generated input.

  /usr/bin/python3 plots/figure_07_threshold.py results/thesis/figures.json --out figure-07 [--summary-json J]
"""
import thesis_common as tc


def main():
    args = tc.arguments(__doc__)
    d = tc.load_figure(args.figures, "recursion-1-threshold")
    fig, ax = tc.plt.subplots(figsize=(7, 3))
    for row, s0 in enumerate((False, True)):
        pts = [(r["kappa_deg"], r["outcome"]) for r in d["runs"] if r["s0_midpoint"] == s0]
        for b in d.get("bisections", []):
            if b["s0_midpoint"] == s0:
                pts += [(p["value"], p["outcome"]) for p in b["probes"]]
                if b.get("closed_form_deg") is not None:
                    ax.plot([b["closed_form_deg"]] * 2, [row - 0.3, row + 0.3], "-", color="C0", lw=2,
                            label="closed form (%s)" % ("S0's midpoint" if s0 else "plain"))
        ok = sorted(k for k, o in pts if o == "ok")
        bad = sorted(k for k, o in pts if o != "ok")
        ax.scatter(ok, [row] * len(ok), marker="o", color="C2", label="ends ok" if row == 0 else None)
        ax.scatter(bad, [row] * len(bad), marker="x", color="C3", label="does not end ok" if row == 0 else None)
    ax.axvline(d["thesis_deg"], color="0.4", ls="--", label="thesis: arcsin(1/sqrt 73)")
    ax.set_yticks([0, 1])
    ax.set_yticklabels(["plain", "S0's midpoint given"])
    ax.set_ylim(-0.6, 1.6)
    ax.set_xscale("log")
    ax.set_xlabel("kappa (degrees)")
    ax.set_title("Figure 7: ruppert on Refinement Recursion (I)")
    ax.legend(fontsize=7, loc="upper left")
    tc.save(fig, args.out, args.summary_json)


if __name__ == "__main__":
    tc.run(main)
