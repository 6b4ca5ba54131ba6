#!/usr/bin/env bash
# The main job: install what is missing, build, then mesh and verify inputs this repository
# contains or generates (examples/*.poly and a few generator families), writing JSON under
# results/main/, and the §2.4 claims table into results/failure-inputs/. Needs nothing outside
# the repository.
#
# For every input and every engine of the registry (`drlab engines --json`, at the κ its theorem
# is stated for): DIR/run.json (status, counts, timings, and the "guarantee" the engine's
# theorem gives under the input's θ*), DIR/mesh.*, DIR/events.jsonl (engines with an event
# log), DIR/mesh.png (ruppert, miller), DIR/verify.json (the exact verifier's report, in the
# verify mode of the engine's row, certifying the guarantee's angle bounds, with the theorem
# checks of --theorems output, and with an event log the per-event checks; results/main/theorems.md
# and results/main/events.md tabulate them); and for each Chapter IV
# augmenter AUG, cdt after it in DIR = results/main/INPUT/cdt+AUG (with DIR/augmented.poly,
# verified with --augmented and --augmenter for Theorems 4.1.2 / 4.2.2), and adaptive after
# bra-all and fsa-all with its event log (Lemmas 5.7.1 / 5.7.2 per event), and miller with
# --miller-split midpoint on cdt+bra-all's augmented PSLG (results/main/INPUT+bra-all/
# miller-midpoint, logged: Theorem 6.2.3 per event). results/main/
# summary.json lists them all. Exits non-zero when a run that ended `ok` fails verification.
#
#   bash scripts/main.sh [--superior PATH/superior.poly]
#
# --superior adds the thesis suite's Lake Superior studies on the thesis's own data (its
# superior-* studies, drlab suite --define SUPERIOR=PATH; ../shared/data/superior.poly where the
# shared data is); without it they are listed as skipped in results/thesis/summary.json.
# JOBS=N runs N of the runs above at a time and builds with N compile jobs (default: every core);
# it builds the drlab target only, not the tests and benchmarks (scripts/test.sh builds those).
set -euo pipefail
SUPERIOR=
while [ $# -gt 0 ]; do
  case "$1" in
    --superior) SUPERIOR=$(realpath "$2"); shift 2 ;;
    -h|--help) sed -n '2,27p' "$0"; exit 0 ;;
    *) echo "main.sh: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
done
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
# Only what the job runs (drlab; the tests and benchmarks are the test command's, issue 25).
TARGETS=drlab bash scripts/build.sh
DRLAB=build/drlab
# Debian's python3 (scripts/install-deps.sh), as for the plots: a python3 earlier in PATH may be
# a wrapper (pyenv's shim costs a second a call here, and the job makes about 300 calls).
PY=/usr/bin/python3
# The runs of the inputs below, JOBS at a time (default: every core); each run's mesh and verify
# stay in order, and summary.json lists the runs in the same order whatever finished first.
JOBS=${JOBS:-$(nproc)}
OUT=results/main
rm -rf "$OUT"
mkdir -p "$OUT/inputs"

# Inputs: the repository's examples and the thesis's figures from the generators.
inputs=(examples/*.poly)
# pythagorean-fans: an input on which Assumptions 2.2.1 (Omega the hull) and 5.4.1 hold exactly
# (docs/exact-inputs.md), so that the grading theorems decide on the front door's own runs.
for family in ping-pong spiral recursion-1 recursion-2 lake pythagorean-fans; do
  "$DRLAB" generate "$family" --out "$OUT/inputs/$family.poly" >/dev/null
  inputs+=("$OUT/inputs/$family.poly")
done

# The engines: one line "name kappa event_log" per registry row.
mapfile -t engines < <("$DRLAB" engines --json | $PY -c '
import json, sys
for e in json.load(sys.stdin)["engines"]:
    print(e["name"], e["natural_min_angle_deg"], int(e["event_log"]))')

# The verify arguments a run's guarantee (run.json) asks for: its verify mode and the angle
# bounds its theorem gives under θ*, with no slack. Where the bounds are numbers of degrees (κ,
# Chew's 30 and 120) the angles check compares with them exactly; the adaptive engines' bounds
# (α = min{κ̂, arctan(sin θ*/(2 − cos θ*))}, 180 − 2 arcsin((√3 − 1)/2)) are closed forms whose
# double is a rounding, so they are left to the theorem checks corollary-5.5.4 and
# corollary-5.6.1-angles, which decide the closed forms themselves exactly.
verify_args() {  # run.json
  $PY - "$1" <<'PY'
import json, os, sys
run = json.load(open(sys.argv[1]))
g = run["guarantee"]
args = ["--constrained"] if g["verify_mode"] == "constrained" else ["--disc", run["parameters"]["disc"]]
if g["theorem"] != "adaptive" and g["min_angle_deg"] is not None:
    args += ["--min-angle", repr(g["min_angle_deg"])]
if g["theorem"] != "adaptive" and g["max_angle_deg"] is not None:
    args += ["--max-angle", repr(g["max_angle_deg"])]
# The theorem checks of verify/theorems/theorems.h (README, "Theorem checks"); with an event log, the
# per-event checks of verify/events/event_checks.h too (README, "Per-event checks"; engine, kappa and
# disc read from run.json beside the log; results/main/events.md tabulates them).
events = os.path.join(os.path.dirname(sys.argv[1]), "events.jsonl")
if os.path.exists(events):
    args += ["--theorems", "all", "--events", events]
else:
    args += ["--theorems", "output"]
# The count checks' ratios refined to a 100 % gap (upper <= 2 x lower) even where the verdict
# is decided sooner: the table reports how far the counts are from the bounds.
args += ["--integral-to-gap", "--integral-gap", "1"]
if g["theorem"] == "adaptive":  # Lemma 5.5.3 is about an adaptive engine's output at its kappa-hat
    args += ["--kappa-hat", repr(run["parameters"]["min_angle_deg"])]
# Corollary 2.5.7 is about the Delaunay Refinement Algorithm itself (midpoint splitting, no
# augmenter) at its kappa.
if run["engine"] == "ruppert" and run["parameters"]["augment"] in (None, "none"):
    args += ["--kappa", repr(run["parameters"]["min_angle_deg"])]
if run["files"].get("augmented"):  # Theorems 4.1.2 / 4.2.2 read the augmented PSLG it meshed
    args += ["--augmented", os.path.join(os.path.dirname(sys.argv[1]), run["files"]["augmented"]),
             "--augmenter", run["parameters"]["augment"]]
print(" ".join(args))
PY
}

# Each run is a background job of its own (spawn): its output is printed when it ends, its
# summary row is a file of $JOBS_DIR named by the run's place in the summary, and a job that
# exits non-zero (a drlab mesh that failed, say) adds its name to $JOBS_DIR/failed, after which
# no job starts and the job fails, as the sequential loop stopped at the first error.
JOBS_DIR=$(mktemp -d)
trap 'rm -rf "$JOBS_DIR"' EXIT
spawn() {  # seq command...: runs command in the background once fewer than JOBS jobs run
  local seq=$1; shift
  while [ "$(jobs -rp | wc -l)" -ge "$JOBS" ]; do wait -n || true; done
  if [ -e "$JOBS_DIR/failed" ]; then return 0; fi
  ( set +e; (set -e; "$@") >"$JOBS_DIR/$seq.log" 2>&1; rc=$?
    if [ "$rc" -ne 0 ]; then echo "$seq" >>"$JOBS_DIR/failed"; fi
    cat "$JOBS_DIR/$seq.log"; exit "$rc" ) &
}

run_one() {  # seq input engine kappa event_log [augmenter [extra mesh options [label]]]
  local seq=$1; shift
  local poly=$1 engine=$2 kappa=$3 event_log=$4 augment=${5:-} extra=${6:-} label=${7:-}
  local name; name=$(basename "$poly" .poly)
  local aug=()
  if [ -z "$label" ]; then label=$engine; if [ -n "$augment" ]; then label="$engine+$augment"; fi; fi
  if [ -n "$augment" ]; then aug=(--augment "$augment"); fi
  local dir="$OUT/$name/$label"
  mkdir -p "$dir"
  local log=()
  if [ "$event_log" = 1 ]; then log=(--events); fi
  local more=()
  if [ -n "$extra" ]; then read -r -a more <<<"$extra"; fi
  "$DRLAB" mesh "$poly" --engine "$engine" "${aug[@]}" "${log[@]}" "${more[@]}" --min-angle "$kappa" --time-limit 10 \
    --out "$dir"
  local status; status=$($PY -c "import json,sys; print(json.load(open(sys.argv[1]))['status'])" "$dir/run.json")
  local args=()
  read -r -a args <<<"$(verify_args "$dir/run.json")"
  local rc=0
  # Verified against DIR/domain.poly, the PSLG the engine meshed (the input, unless --box or
  # --domain hull changed it).
  "$DRLAB" verify "$dir/domain.poly" "$dir/mesh" "${args[@]}" --out "$dir/verify.json" >"$dir/verify.txt" || rc=$?
  if [ "$status" = ok ] && [ "$rc" -ne 0 ]; then touch "$JOBS_DIR/verify-failed"; echo "   verify FAILED on an ok run: $dir ${args[*]}"; fi
  local args_json="[]"
  if [ ${#args[@]} -gt 0 ]; then args_json=$(printf '"%s",' "${args[@]}"); args_json="[${args_json%,}]"; fi
  echo "{\"input\": \"$poly\", \"engine\": \"$label\", \"status\": \"$status\", \"verify_args\": $args_json, \"verify_exit\": $rc, \"dir\": \"$dir\"}" \
    >"$JOBS_DIR/$seq.row"
  case "$engine" in
    ruppert|miller)  # a picture of the mesh, vertices coloured by kind (plots/mesh.py)
      /usr/bin/python3 plots/mesh.py "$dir/mesh" --events "$dir/events.jsonl" --out "$dir/mesh.png" >/dev/null ;;
  esac
}

for line in "${engines[@]}"; do
  read -r engine kappa event_log <<<"$line"
  if [ "$engine" = cdt ]; then cdt_kappa=$kappa; fi
  if [ "$engine" = adaptive ]; then adaptive_kappa=$kappa; fi
done
# Section 6.2.1's preprocessor route: miller splitting at midpoints as (CONFORMALITY') is
# stated (--miller-split midpoint), on Algorithm 2's augmented PSLG (cdt+bra-all writes it),
# logged: Theorem 6.2.3 per event (its hypotheses read from that PSLG, the run's input). One
# job, cdt+bra-all then miller, since the second reads what the first wrote.
bra_all_then_miller() {  # seq_cdt seq_miller input name
  run_one "$1" "$3" cdt "$cdt_kappa" 0 bra-all
  cp "$OUT/$4/cdt+bra-all/augmented.poly" "$OUT/inputs/$4+bra-all.poly"
  run_one "$2" "$OUT/inputs/$4+bra-all.poly" miller "$adaptive_kappa" 1 "" "--miller-split midpoint" miller-midpoint
}
info_one() {  # input name
  "$DRLAB" info "$1" --out "$OUT/$2/info.json" >/dev/null
}

# The inputs' runs are started largest first, so that the last to end is a short one: the
# generated inputs, last family first (verifying the precision-floor runs of ruppert,
# ruppert-shells and adaptive on pythagorean-fans, recursion-1 and spiral takes one to three
# minutes each, two thirds of all the verify time), then the examples (seconds in all). The
# order affects only when a run starts; every run and its place in the summary are the same.
order=()
for ((i = ${#inputs[@]} - 1; i >= 0; i--)); do case "${inputs[$i]}" in examples/*) ;; *) order+=("$i") ;; esac; done
for i in "${!inputs[@]}"; do case "${inputs[$i]}" in examples/*) order+=("$i") ;; esac; done
for i in "${order[@]}"; do
  poly=${inputs[$i]}
  name=$(basename "$poly" .poly)
  mkdir -p "$OUT/$name"
  echo "== $name"
  in=$(printf '%02d' "$i")
  spawn "$in-00" info_one "$poly" "$name"
  j=1
  for line in "${engines[@]}"; do
    read -r engine kappa event_log <<<"$line"
    spawn "$in-$(printf '%02d' $j)" run_one "$in-$(printf '%02d' $j)" "$poly" "$engine" "$kappa" "$event_log"
    j=$((j + 1))
  done
  # Section 5.7: the adaptive engine after Algorithms 2 and 4 (the augmenters meant to make
  # the input meet Assumption 5.4.1), logged: Lemmas 5.7.1 / 5.7.2 per event.
  for augment in bra-all fsa-all; do
    spawn "$in-$(printf '%02d' $j)" run_one "$in-$(printf '%02d' $j)" "$poly" adaptive "$adaptive_kappa" 1 "$augment"
    j=$((j + 1))
  done
  # Chapter IV: each augmenter in front of cdt (the cheapest mesh the verifier accepts; the
  # checks theorem-4.1.2 and theorem-4.2.2 read DIR/augmented.poly, not the mesh); cdt+bra-all
  # with the miller run on its output (bra_all_then_miller), which comes last in the summary.
  for augment in bra bra-all fsa fsa-all; do
    if [ "$augment" = bra-all ]; then
      bra_seq=$(printf '%02d' $j)
    else
      spawn "$in-$(printf '%02d' $j)" run_one "$in-$(printf '%02d' $j)" "$poly" cdt "$cdt_kappa" 0 "$augment"
    fi
    j=$((j + 1))
  done
  spawn "$in-$bra_seq" bra_all_then_miller "$in-$bra_seq" "$in-$(printf '%02d' $j)" "$poly" "$name"
done
wait
if [ -e "$JOBS_DIR/failed" ]; then
  echo "main.sh: failed (output above): $(tr '\n' ' ' <"$JOBS_DIR/failed")" >&2
  exit 1
fi
rows=()
for f in "$JOBS_DIR"/*.row; do rows+=("$(cat "$f")"); done
failed=0
if [ -e "$JOBS_DIR/verify-failed" ]; then failed=1; fi

# The summary carries the context (engine/core/envelope.h) of the drlab that made the runs,
# taken from one of their run.json files.
context=$($PY -c "import json,sys; print(json.dumps(json.load(open(sys.argv[1]))['context']))" \
  "$($PY -c "import json,sys; print(json.loads(sys.argv[1])['dir'])" "${rows[0]}")/run.json")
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

# The theorem checks' table (README, "Theorem checks"), from the verify.json files.
$PY experiments/theorems_table.py "$OUT/summary.json" > "$OUT/theorems.md"
echo "theorem checks: $OUT/theorems.md"

# The per-event checks' table per engine (issue #12; README, "Per-event checks").
$PY experiments/events_table.py "$OUT/summary.json" --json "$OUT/events.json" > "$OUT/events.md"
echo "per-event checks: $OUT/events.md (and events.json)"

# The thesis suite (README, "The thesis suite"): every study of experiments/thesis.json through
# drlab suite into results/thesis/, then the figure data and the claims table (claims.md).
rm -rf results/thesis
defines=()
if [ -n "$SUPERIOR" ]; then defines=(--define "SUPERIOR=$SUPERIOR"); fi
"$DRLAB" suite experiments/thesis.json --out results/thesis "${defines[@]}"
# The tightness study (issue 23, docs/search.md): a drlab search per check of a fixed budget
# against the suite's worst (results/thesis/tightness.md and its figure); thesis.py then adds its
# findings to the claims table.
/usr/bin/python3 experiments/tightness.py results/thesis --drlab "$DRLAB"
mkdir -p results/thesis/plots
/usr/bin/python3 plots/tightness.py results/thesis/tightness/tightness.json --out results/thesis/plots/tightness
echo "tightness: results/thesis/tightness.md (plots/tightness.png)"
/usr/bin/python3 experiments/thesis.py results/thesis --drlab "$DRLAB" > /dev/null
echo "thesis claims: results/thesis/claims.md (figures.json, claims.json)"
# Coverage of the theorem checks (issue 22): check x engine -> runs decided, n/a by reason,
# measured, events decided, worst ratio, over the main job's and the thesis suite's reports.
$PY experiments/coverage.py --main "$OUT/summary.json" --suite results/thesis --json "$OUT/coverage.json" \
  > "$OUT/coverage.md"
echo "coverage: $OUT/coverage.md (and coverage.json)"
# The thesis's figures (plots/README.md), and Figures 1 and 30's meshes coloured by each
# triangle's smallest angle, the thesis's reference angle (14 degrees) outlined.
mkdir -p results/thesis/plots
for f in figure_05_08 figure_07_threshold figure_22 figure_26 figure_27_28 figure_29 figure_33 figure_35 figure_36_37 \
         kappa_sweep grading_ratios; do
  /usr/bin/python3 plots/$f.py results/thesis/figures.json --out "results/thesis/plots/${f//_/-}"
done
$PY - <<'PY' | while read -r name case; do
import json
f = json.load(open("results/thesis/figures.json"))["figures"]
for key in ("figure-1", "figure-30"):
    for r in f[key]["runs"]:
        print("%s-%s%s %s" % (key, r["engine"], "+" + r["augment"] if r.get("augment") not in (None, "none") else "", r["case"]))
# Lake Superior itself (--superior): Figure 30's two meshes, lake only and in Omega at M = 0.02.
for r in f.get("lake-superior", {}).get("runs", []):
    if r["study"].startswith("superior-figure-30") and r["outcome"] == "ok" and r["box"] in (None, 0.02):
        print("superior-%s%s-%s %s" % (r["engine"], "+" + r["augment"] if r["augment"] != "none" else "",
                                       "omega" if r["box"] else "lake", r["case"]))
PY
  /usr/bin/python3 plots/mesh.py "results/thesis/cases/$case/mesh/mesh" --colour-by-angle --min-angle 14 \
    --title "$name" --out "results/thesis/plots/$name.png" >/dev/null
done
echo "thesis figures: results/thesis/plots/"

# The section 2.4 claims table (README, "The engines against the thesis's claims").
mkdir -p results/failure-inputs
$PY experiments/failure_inputs.py --drlab "$DRLAB" --out results/failure-inputs > results/failure-inputs/table.md
echo "failure-input claims: results/failure-inputs/table.md"
exit $failed
