#!/usr/bin/python3
"""Figures 5-8 (section 2.4): the shortest subsegment against step on the failure inputs. The
Delaunay Refinement Algorithm's runs on Figures 5-7 halve it every cycle until the precision
floor; shells, adaptive-shells and miller terminate (their curves stop early).

  /usr/bin/python3 plots/figure_05_08.py results/thesis/figures.json --out figures-5-8 [--summary-json J]
"""
import thesis_common as tc


def main():
    args = tc.arguments(__doc__)
    d = tc.load_figure(args.figures, "figures-5-8")
    by_input = {}
    for r in d["runs"]:
        by_input.setdefault(r["input"], []).append(r)
    inputs = sorted(by_input)
    fig, axes = tc.plt.subplots(1, len(inputs), figsize=(4 * len(inputs), 3.6), squeeze=False)
    for ax, inp in zip(axes[0], inputs):
        for r in sorted(by_input[inp], key=lambda r: r["engine"]):
            pts = [(s["step"], s["length"]) for s in r["shortest_subsegment"] if s.get("length")]
            if pts:
                ax.plot([p[0] for p in pts], [p[1] for p in pts], ".-", label="%s (%s)" % (r["engine"], r["outcome"]))
        ax.set_yscale("log")
        ax.set_xlabel("step")
        ax.set_ylabel("shortest subsegment")
        ax.set_title("%s: %s" % (by_input[inp][0].get("figure") or "", inp))
        ax.legend(fontsize=6)
    tc.save(fig, args.out, args.summary_json)


if __name__ == "__main__":
    tc.run(main)
