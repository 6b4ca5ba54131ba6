#!/usr/bin/env bash
# The main job: install what is missing, build, then mesh and verify the small example
# inputs this repository contains (examples/*.poly), writing JSON under results/.
# Needs nothing outside the repository.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
DRLAB=build/drlab
OUT=results/main
mkdir -p "$OUT"
status=0
summary="$OUT/summary.json"
echo "[" > "$summary.tmp"
first=1
for poly in examples/*.poly; do
  name=$(basename "$poly" .poly)
  for engine in cdt; do
    dir="$OUT/$name/$engine"
    echo "== $name ($engine)"
    mkdir -p "$OUT/$name"
    "$DRLAB" info "$poly" --out "$OUT/$name/info.json" >/dev/null
    "$DRLAB" mesh "$poly" --engine "$engine" --out "$dir"
    rc=0
    "$DRLAB" verify "$poly" "$dir/mesh" --constrained --out "$dir/verify.json" || rc=$?
    [ "$rc" -eq 0 ] || status=1
    [ $first -eq 1 ] || echo "," >> "$summary.tmp"
    first=0
    printf '  {"input": "%s", "engine": "%s", "run": "%s", "verify": "%s", "verify_exit": %d}' \
      "$poly" "$engine" "$dir/run.json" "$dir/verify.json" "$rc" >> "$summary.tmp"
  done
done
printf '\n]\n' >> "$summary.tmp"
mv "$summary.tmp" "$summary"
echo "results written under $OUT (summary: $summary)"
exit $status
