#!/usr/bin/env python3
"""docs/constants.md's "Constants" table: each value the thesis states beside what `drlab constants`
computes (verify/hypotheses/constants.h). Usage: python3 experiments/constants_table.py [path/to/drlab]

Every number in the drlab column comes from the drlab binary's JSON; the thesis column is the
text the thesis prints (its line in /work/shared/thesis/delaunay-refinement-algorithms.md)."""
import json
import subprocess
import sys

DRLAB = sys.argv[1] if len(sys.argv) > 1 else "build/drlab"
KHAT = 26.452092211938968  # arcsin 2^(-7/6) in degrees, itself checked in the first row


def constants(theta, kappa):
    out = subprocess.run([DRLAB, "constants", "--theta-star", repr(theta), "--kappa", repr(kappa)],
                         check=True, capture_output=True, text=True).stdout
    return {c["name"]: c for c in json.loads(out)["constants"]}


def v(theta, kappa, name):
    c = constants(theta, kappa)[name]
    if c["value"] is None:
        raise SystemExit(f"{name} at theta*={theta}, kappa={kappa} is null: {c.get('why_not')}")
    return c["value"]


def g(x, digits=4):
    return f"{x:.{digits}g}" if abs(x) >= 1e5 or abs(x) < 1e-3 else f"{x:.{digits}f}".rstrip("0").rstrip(".")


rows = []
def row(stated, where, what, computed):
    rows.append(f"| {stated} | {where} | {what} | {computed} |")


row("26.45°", "l. 143, 1485", "`kappa_hat_max` (= `kappa_hat_max_solved`)", g(v(30, 20, "kappa_hat_max"), 6) + "°")
row("137.1°", "l. 143, 1485, 1523", "`max_output_angle_bound`", g(v(30, 20, "max_output_angle_bound"), 6) + "°")
row("21.47°", "l. 1523", "`max_angle_crossover_solved` (bisection)", g(v(30, 20, "max_angle_crossover_solved"), 6) + "°")
row("36.53°", "l. 143, 1077", f"`theta_star_adaptive_unnecessary` at κ̂ = {KHAT:.4f}°",
    g(v(30, KHAT, "theta_star_adaptive_unnecessary"), 6) + "°")
row("14.07° (Lake Superior, θ* ≈ 15.02°)", "l. 1758", "`min_output_angle` at θ* = 15.02°, κ̂ = 26.45°",
    g(v(15.02, 26.45, "min_output_angle"), 6) + "°")
row("6.72°", "l. 274, 665", "`kappa_figure7`", g(v(30, 20, "kappa_figure7"), 6) + "°")
row("ρ ≤ 8, κ < 2.53°", "l. 665", "`rho_cosines`, `kappa_max_cosines` at θ* = 45° (d = 7)",
    g(v(45, 1, "rho_cosines"), 6) + ", " + g(v(45, 1, "kappa_max_cosines"), 6) + "°")
row("20.7°", "l. 93", "`kappa_max_ruppert`", g(v(30, 20, "kappa_max_ruppert"), 6) + "°")
row("η < 14", "l. 1379", "`eta_at_kappa_hat_max`", g(v(30, 20, "eta_at_kappa_hat_max"), 6))
row("μ ≥ 4(1+√2)(1+2/√3) > 20", "l. 1555", "`mu_lower_bound`", g(v(30, 20, "mu_lower_bound"), 6))
row("σ = sin θ*/9 (γ = 5)", "l. 874", "`sigma_bounded_reduction` × 9 / sin 30° at θ* = 30°",
    g(v(30, 20, "sigma_bounded_reduction") * 9 / 0.5, 6))
# Algorithm 3's σ rests on Claim 4.2.3's γ = (3 + √13)/2, which is false: drlab's is Theorem 4.2.2's
# at the corrected γ = (5 + √13)/2 (verify/hypotheses/constants.h), sin θ*/(8 + √13).
row("σ = sin θ*/(6 + √13) (from Claim 4.2.3, false; ours sin θ*/(8 + √13))", "l. 965",
    "`sigma_feature_size` × (8 + √13) / sin 30° at θ* = 30°; `gamma_claim_4_2_3`, `gamma_feature_size_algorithm`",
    g(v(30, 20, "sigma_feature_size") * (8 + 13 ** 0.5) / 0.5, 6) + "; γ " + g(v(30, 20, "gamma_claim_4_2_3"), 6) +
    " → " + g(v(30, 20, "gamma_feature_size_algorithm"), 6))
c = constants(30, KHAT)
row("packing factor < 1.02(μ + 1)", "l. 1571", "`midpoint_cardinality_exact` / (`mu` + 1) at θ* = 30°",
    g(c["midpoint_cardinality_exact"]["value"] / (c["mu"]["value"] + 1), 6))
row("ζ′(π/9) ≈ 1.1 × 10⁶ (Ruppert)", "l. 105", "`ruppert_zeta_prime` at κ = 20°, θ* = 90°",
    g(v(90, 20, "ruppert_zeta_prime"), 4))
zm = [(k / 2, v(90, k / 2, "ruppert_zeta_m")) for k in range(16, 33)]
row("ζ_m < 1000 for α in 8°–16° (Ruppert)", "l. 2443", "max of `ruppert_zeta_m`, α = 8°, 8.5°, …, 16°",
    g(max(x for _, x in zm), 6) + f" (min {g(min(x for _, x in zm), 5)})")
z58 = [v(t, KHAT, "zeta") for t in range(1, 61)]
zm58 = [v(t, KHAT, "zeta_m") for t in range(1, 61)]
row("ζ(θ*) > 1 × 10⁷", "l. 1706", "min of `zeta`, θ* = 1°, 2°, …, 60°, κ̂ = 26.45°", g(min(z58), 4))
row("ζ_m(θ*) ≥ 1 × 10⁴", "l. 1715", "min of `zeta_m`, same grid", g(min(zm58), 4))
r30 = constants(30, KHAT)
row("ζ′/ζ about one order of magnitude for modest θ*", "l. 1706", "`zeta_prime` / `zeta` at θ* = 30°",
    g(r30["zeta_prime"]["value"] / r30["zeta"]["value"], 4))
rr = [v(90, a, "ruppert_zeta_prime") / v(90, a, "ruppert_zeta") for a in range(1, 21)]
row("ζ′/ζ ≤ one order of magnitude (Ruppert)", "l. 2439–2441", "`ruppert_zeta_prime` / `ruppert_zeta`, α = 1°, …, 20°",
    f"{g(min(rr), 3)}–{g(max(rr), 3)}")
row("37.59°", "l. 2243", "`whirl_tradeoff_alpha` (bisection)", g(v(30, 20, "whirl_tradeoff_alpha"), 6) + "°")
row("min √3/2 at α = π/3 (Figure 33)", "l. 2208", "`figure33_min`, `figure33_argmin`",
    g(v(30, 20, "figure33_min"), 8) + " at " + g(v(30, 20, "figure33_argmin"), 6) + "°")
row("max j_α(π/2) = 2/(πe) < 1/4", "l. 2179", "`j_alpha_half_pi_max` (golden section)", g(v(30, 20, "j_alpha_half_pi_max"), 6))
row("h_α > 1 on (0, π/6]; h_(π/10) ≥ 2", "l. 2312, 2370", "`h_alpha_at_pi_over_6`, `h_alpha_at_pi_over_10`",
    g(v(30, 20, "h_alpha_at_pi_over_6"), 5) + ", " + g(v(30, 20, "h_alpha_at_pi_over_10"), 5))
row("N > 46 for all ε < 1", "l. 2401", "`spiral_mesh_N_bound` (10π/ln 2)", g(v(30, 20, "spiral_mesh_N_bound"), 6))

print("| the thesis states | where | drlab constant | drlab computes |")
print("| --- | --- | --- | --- |")
print("\n".join(rows))
