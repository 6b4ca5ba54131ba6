#!/usr/bin/env bash
# The main job: install what is missing, build, then mesh and verify inputs this repository
# contains or generates (examples/*.poly and a few generator families), writing JSON under
# results/main/, and the §2.4 claims table into results/failure-inputs/. Needs nothing outside
# the repository.
#
# For every (input, engine) pair: DIR/run.json (status, counts, timings), DIR/mesh.*,
# DIR/events.jsonl (refinement engines), DIR/mesh.png (ruppert, miller), DIR/verify.json (the exact verifier's report;
# constrained mode for cdt, miller and cgal, conforming mode for the Delaunay engines). results/main/summary.json lists
# them all. Exits non-zero when a run that ended `ok` fails verification.
#
# verify also certifies the angle bounds each engine guarantees under the input's θ* (drlab info's
# min_input_angle; none when no two segments meet, which constrains nothing), and only those:
#   ruppert at κ = 20.7: no angle below 20.7° when θ* >= 60° (Ruppert's theorem);
#   cgal at κ = 20.7: the same, when θ* >= 60° (CGAL's MeshingCriteria_2: termination for bounds up to
#     20.7°, but "in the presence of input angles smaller than 60 degrees, some bad shaped triangles can
#     appear ... in the neighboring of small angles");
#   adaptive-shells and miller at κ̂ = 26.45: no angle below min(κ̂, arctan(sin θ*/(2 − cos θ*))) and
#     none above 137.06° (Lemma 5.5.3 and Corollary 5.6.1; §6.2 for miller). Lemma 5.5.3's small
#     angles occur only at input angles below 60°, so for θ* >= 60° the bound is κ̂;
#   cdt: no angle bound.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
DRLAB=build/drlab
OUT=results/main
rm -rf "$OUT"
mkdir -p "$OUT/inputs"

# Inputs: the repository's examples and the thesis's figures from the generators.
inputs=(examples/*.poly)
for family in ping-pong spiral recursion-2 lake; do
  "$DRLAB" generate "$family" --out "$OUT/inputs/$family.poly" >/dev/null
  inputs+=("$OUT/inputs/$family.poly")
done

# The verify options bounding the angles ENGINE at KAPPA guarantees on the input of INFO.json (see above).
angle_bounds() {  # info.json engine kappa
  python3 - "$@" <<'PY'
import json, math, sys
info, engine, kappa = sys.argv[1], sys.argv[2], float(sys.argv[3])
m = json.load(open(info))["min_input_angle"]
theta = None if m is None else m["degrees"]  # None: no two segments meet
wide = theta is None or theta >= 60
if engine in ("ruppert", "cgal") and kappa == 20.7 and wide:
    print("--min-angle 20.7")
elif engine in ("adaptive-shells", "miller") and kappa == 26.45:
    if wide:
        lo = kappa
    else:
        t = math.radians(theta)
        lo = min(kappa, math.degrees(math.atan(math.sin(t) / (2 - math.cos(t)))))
    # 1e-9 below: the double bound's own rounding; the verifier's comparison with it is exact.
    print(f"--min-angle {lo - 1e-9!r} --max-angle 137.06")
PY
}

failed=0
rows=()
run_one() {  # input kappa engine extra-args...
  local poly=$1 kappa=$2 engine=$3; shift 3
  local name; name=$(basename "$poly" .poly)
  local dir="$OUT/$name/$engine"
  mkdir -p "$dir"
  local log=(--events)
  case "$engine" in cdt|cgal) log=() ;; esac
  local kappa_arg=()
  [ "$kappa" = - ] || kappa_arg=(--min-angle "$kappa")
  "$DRLAB" mesh "$poly" --engine "$engine" "${log[@]}" "${kappa_arg[@]}" --time-limit 10 --out "$dir" "$@"
  local status; status=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['status'])" "$dir/run.json")
  local mode=()
  case "$engine" in cdt|miller|cgal) mode=(--constrained) ;; esac
  local bounds=()
  [ "$kappa" = - ] || read -r -a bounds <<<"$(angle_bounds "$OUT/$name/info.json" "$engine" "$kappa")"
  local rc=0
  "$DRLAB" verify "$poly" "$dir/mesh" "${mode[@]}" "${bounds[@]}" --out "$dir/verify.json" >"$dir/verify.txt" || rc=$?
  if [ "$status" = ok ] && [ "$rc" -ne 0 ]; then failed=1; echo "   verify FAILED on an ok run: $dir ${bounds[*]}"; fi
  local bounds_json; bounds_json=$(printf '"%s",' "${bounds[@]}"); bounds_json="[${bounds_json%,}]"
  if [ ${#bounds[@]} -eq 0 ]; then bounds_json="[]"; fi
  rows+=("{\"input\": \"$poly\", \"engine\": \"$engine\", \"status\": \"$status\", \"verify_args\": $bounds_json, \"verify_exit\": $rc, \"dir\": \"$dir\"}")
  case "$engine" in
    ruppert|miller)  # a picture of the mesh, vertices coloured by kind (plots/mesh.py)
      /usr/bin/python3 plots/mesh.py "$dir/mesh" --events "$dir/events.jsonl" --out "$dir/mesh.png" >/dev/null ;;
  esac
}

for poly in "${inputs[@]}"; do
  name=$(basename "$poly" .poly)
  mkdir -p "$OUT/$name"
  "$DRLAB" info "$poly" --out "$OUT/$name/info.json" >/dev/null
  echo "== $name"
  run_one "$poly" - cdt
  run_one "$poly" 20.7 ruppert
  run_one "$poly" 26.45 adaptive-shells
  run_one "$poly" 26.45 miller
  run_one "$poly" 20.7 cgal
done

# The summary carries the context (engine/core/envelope.h) of the drlab that made the runs,
# taken from one of their run.json files.
context=$(python3 -c "import json,sys; print(json.dumps(json.load(open(sys.argv[1]))['context']))" \
  "$(python3 -c "import json,sys; print(json.loads(sys.argv[1])['dir'])" "${rows[0]}")/run.json")
{
  echo "{\"schema\": \"drlab.main-summary/1\", \"context\": $context, \"runs\": ["
  for i in "${!rows[@]}"; do
    [ "$i" -gt 0 ] && echo ","
    printf '  %s' "${rows[$i]}"
  done
  echo ""
  echo "]}"
} > "$OUT/summary.json.tmp"
mv "$OUT/summary.json.tmp" "$OUT/summary.json"
echo "results under $OUT (summary: $OUT/summary.json)"

# The section 2.4 claims table (README, "The engines against the thesis's claims").
mkdir -p results/failure-inputs
python3 experiments/failure_inputs.py --drlab "$DRLAB" --out results/failure-inputs > results/failure-inputs/table.md
echo "failure-input claims: results/failure-inputs/table.md"
exit $failed
