#!/usr/bin/env bash
# One thesis figure, reproduced: its studies of experiments/thesis.json (drlab suite --study),
# its data (experiments/thesis.py: figures.json) and its plot (plots/), into results/figures/.
#
#   bash scripts/figure.sh NAME [--quick] [--define NAME=VALUE]...
#   bash scripts/figure.sh --list
#
# The suite directory results/figures/ is shared by every figure: a case that another figure
# (or an earlier run) finished is not run again. --quick runs the studies' smaller grids;
# --define is passed to drlab suite (--define SUPERIOR=../shared/data/superior.poly adds Lake
# Superior's own Figures 1 and 30). Needs the build (bash scripts/build.sh); DRLAB overrides
# the binary (default build/drlab). Plots: results/figures/plots/NAME*.png.
set -euo pipefail
cd "$(dirname "$0")/.."
DRLAB=${DRLAB:-build/drlab}
OUT=results/figures

# figure name | studies (shell patterns) | plot script, or "mesh" for the meshes of its runs
FIGURES="figure-1|figure-1-* superior-figure-1-*|mesh
figure-5-8|figures-5-8-*|figure_05_08
figure-7|recursion-1-threshold recursion-1-bisect|figure_07_threshold
figure-22|figure-22-fan|figure_22
figure-26|figure-26-corpus figure-26-corpus-shells|figure_26
figure-27-28|figures-27-28-optimality|figure_27_28
figure-29|figure-29-sliver-pair|figure_29
figure-30|figure-30-* superior-figure-30-*|mesh
figure-33||figure_33
figure-35|figure-35-spiral-mesh|figure_35
figure-36-37|figures-36-37-ruppert-optimality|figure_36_37
kappa-sweep|kappa-sweep kappa-bisect|kappa_sweep
grading-ratios|grading-ratios grading-ratios-adaptive|grading_ratios"

usage() { sed -n '2,12p' "$0"; }
if [ $# -eq 0 ]; then usage >&2; exit 2; fi
case "$1" in
  -h|--help) usage; exit 0 ;;
  --list) echo "$FIGURES" | cut -d'|' -f1; exit 0 ;;
esac
name=$1; shift
line=$(echo "$FIGURES" | awk -F'|' -v n="$name" '$1 == n')
if [ -z "$line" ]; then
  echo "figure.sh: no figure '$name' (bash scripts/figure.sh --list names them)" >&2
  exit 2
fi
studies=$(echo "$line" | cut -d'|' -f2)
plot=$(echo "$line" | cut -d'|' -f3)
extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) extra+=(--quick); shift ;;
    --define) extra+=(--define "$2"); shift 2 ;;
    *) echo "figure.sh: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
done
if [ ! -x "$DRLAB" ]; then echo "figure.sh: no $DRLAB: build first (bash scripts/build.sh)" >&2; exit 2; fi

dir=$OUT
if [ -n "$studies" ]; then
  args=()
  set -f  # the patterns are drlab's, not the shell's
  for s in $studies; do args+=(--study "$s"); done
  set +f
  # Lake Superior's studies need --define SUPERIOR; without it the suite lists them as skipped.
  "$DRLAB" suite experiments/thesis.json --out "$dir" "${args[@]}" "${extra[@]}"
else
  # Figure 33 is a curve of the thesis's constants alone (drlab constants --alpha): no runs.
  dir=$OUT/constants-only
  mkdir -p "$dir"
  printf '{"schema": "drlab.suite-summary/1", "suite": {"name": "constants-only"}, "cases": []}\n' > "$dir/summary.json"
fi
/usr/bin/python3 experiments/thesis.py "$dir" --drlab "$DRLAB" > /dev/null
mkdir -p "$OUT/plots"
if [ "$plot" = mesh ]; then
  # Each run of the figure, coloured by its triangles' smallest angles, the thesis's 14° outlined.
  key=${name}
  python3 - "$dir/figures.json" "$key" <<'PY' | while read -r label case; do
import json, sys
f = json.load(open(sys.argv[1]))["figures"]
for r in f.get(sys.argv[2], {}).get("runs", []):
    aug = r.get("augment")
    print("%s-%s%s %s" % (sys.argv[2], r["engine"], "+" + aug if aug not in (None, "none") else "", r["case"]))
for r in f.get("lake-superior", {}).get("runs", []):
    if r["study"].startswith("superior-" + sys.argv[2]) and r["outcome"] == "ok":
        print("superior-%s-%s%s-box%s %s" % (sys.argv[2], r["engine"], "+" + r["augment"] if r["augment"] != "none" else "",
                                             r["box"], r["case"]))
PY
    /usr/bin/python3 plots/mesh.py "$dir/cases/$case/mesh/mesh" --colour-by-angle --min-angle 14 \
      --out "$OUT/plots/$label.png"
  done
else
  /usr/bin/python3 "plots/$plot.py" "$dir/figures.json" --out "$OUT/plots/$name"
fi
echo "figure.sh: $name -> $OUT/plots/"
