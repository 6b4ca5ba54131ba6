#!/usr/bin/python3
"""Figure 22 (section 5.4.1): the fan of n spokes under adaptive, the worst lfs(m)/r over
committed midpoints against n, with the least-squares line over the larger n. The thesis
derives lfs(m) = Omega(r/theta), theta = pi/n: linear growth in n.

  /usr/bin/python3 plots/figure_22.py results/thesis/figures.json --out figure-22 [--summary-json J]
"""
import thesis_common as tc


def main():
    args = tc.arguments(__doc__)
    fig_data = tc.load_figure(args.figures, "figure-22")
    runs = [r for r in fig_data["runs"] if r.get("worst_lfs_over_r")]
    n = [r["n"] for r in runs]
    w = [r["worst_lfs_over_r"] for r in runs]
    fig, ax = tc.plt.subplots(figsize=(5.5, 4))
    ax.plot(n, w, "o-", label="measured worst lfs(m)/r (adaptive)")
    tail = list(zip(n, w))[len(n) // 2 - 1:] if len(n) >= 4 else list(zip(n, w))
    if len(tail) >= 2:
        xs, ys = [p[0] for p in tail], [p[1] for p in tail]
        mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
        b = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)
        a = my - b * mx
        ax.plot(xs, [a + b * x for x in xs], "--", label="least squares over the larger n: %.3g + %.3g n" % (a, b))
    ax.set_xscale("log", base=2)
    ax.set_yscale("log", base=2)
    ax.set_xlabel("n (spokes; theta = pi/n)")
    ax.set_ylabel("worst lfs(m) / r over committed midpoints")
    ax.set_title("Figure 22: lfs(m) = Omega(r / theta)")
    ax.legend(fontsize=8)
    tc.save(fig, args.out, args.summary_json)


if __name__ == "__main__":
    tc.run(main)
