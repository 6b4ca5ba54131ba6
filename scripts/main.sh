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

failed=0
rows=()
run_one() {  # input engine extra-args...
  local poly=$1 engine=$2; shift 2
  local name; name=$(basename "$poly" .poly)
  local dir="$OUT/$name/$engine"
  mkdir -p "$dir"
  local log=(--events)
  case "$engine" in cdt|cgal) log=() ;; esac
  "$DRLAB" mesh "$poly" --engine "$engine" "${log[@]}" --time-limit 10 --out "$dir" "$@"
  local status; status=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['status'])" "$dir/run.json")
  local mode=()
  case "$engine" in cdt|miller|cgal) mode=(--constrained) ;; esac
  local rc=0
  "$DRLAB" verify "$poly" "$dir/mesh" "${mode[@]}" --out "$dir/verify.json" >"$dir/verify.txt" || rc=$?
  if [ "$status" = ok ] && [ "$rc" -ne 0 ]; then failed=1; echo "   verify FAILED on an ok run: $dir"; fi
  rows+=("{\"input\": \"$poly\", \"engine\": \"$engine\", \"status\": \"$status\", \"verify_exit\": $rc, \"dir\": \"$dir\"}")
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
  run_one "$poly" cdt
  run_one "$poly" ruppert --min-angle 20.7
  run_one "$poly" adaptive-shells --min-angle 26.45
  run_one "$poly" miller --min-angle 26.45
  run_one "$poly" cgal --min-angle 20.7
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
