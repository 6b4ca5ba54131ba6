#!/usr/bin/env bash
# Issue 25 requirement 3: what checking costs against meshing, on the 50,000-vertex coastline
# (README "Performance", docs/performance.md). Whole processes, the fastest of 3 each:
# `drlab mesh` (ruppert, kappa 20.7, Triangle's queue) with and without --events, then
# `drlab verify` of its mesh, with --theorems output, the replay (--events) and the replay with
# the per-event checks (--theorems events). Prints the times and their ratios to meshing.
# Run it on a quiet machine: the figures are wall clock.
#
#   experiments/checking_ratios.sh [INPUT.poly]     default: the issue's coastline, generated
#   DRLAB=path/to/drlab (default build/drlab)  WORK=dir (default: a temporary directory)
set -euo pipefail
case "${1:-}" in -h|--help) sed -n '2,10p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;; esac
P=${1:-}
if [ -n "$P" ]; then P=$(realpath "$P"); fi  # before the cd below: a path relative to the caller
cd "$(dirname "$0")/.."
D=${DRLAB:-build/drlab}
W=${WORK:-$(mktemp -d)}
mkdir -p "$W"
if [ -z "$P" ]; then
  P=$W/lake50k.poly
  "$D" generate lake --set vertices=50000 --set theta=60 --set corners=0 --seed 3 --out "$P" >/dev/null
fi
best() {  # the fastest of 3 runs of the command, in seconds
  local b=""
  for _ in 1 2 3; do
    if ! /usr/bin/time -f "%e" -o "$W/time" "$@" >"$W/out" 2>&1; then
      echo "checking_ratios.sh: failed: $* (output in $W/out)" >&2
      exit 1
    fi
    local t; t=$(tail -1 "$W/time")
    if [ -z "$b" ] || python3 -c "import sys; sys.exit(0 if $t < $b else 1)"; then b=$t; fi
  done
  echo "$b"
}
m=$(best "$D" mesh "$P" --engine ruppert --min-angle 20.7 --order shortest-edge --out "$W/m" --quiet)
me=$(best "$D" mesh "$P" --engine ruppert --min-angle 20.7 --order shortest-edge --events --out "$W/me" --quiet)
v=$(best "$D" verify "$P" "$W/m/mesh" --out "$W/v.json")
vt=$(best "$D" verify "$P" "$W/m/mesh" --theorems output --out "$W/vt.json")
vr=$(best "$D" verify "$P" "$W/me/mesh" --events "$W/me/events.jsonl" --out "$W/vr.json")
vre=$(best "$D" verify "$P" "$W/me/mesh" --events "$W/me/events.jsonl" --theorems events --out "$W/vre.json")
python3 - "$m" "$me" "$v" "$vt" "$vr" "$vre" <<'PY'
import sys
m, me, v, vt, vr, vre = map(float, sys.argv[1:])
print(f"meshing {m:.2f} s, with --events {me:.2f} s")
print(f"drlab verify                       {v:.2f} s  {v / m:.2f}x  (issue 25: 0.5x)")
print(f"drlab verify --theorems output     {vt:.2f} s  {vt / m:.2f}x  (2x)")
print(f"drlab verify --events              {vr:.2f} s  {vr / me:.2f}x of meshing with the log")
print(f"drlab verify --events --theorems events {vre:.2f} s  {vre / me:.2f}x  (5x)")
PY
uptime
