#!/usr/bin/env bash
# A drlab suite across a Slurm cluster: one array task per shard, then one merge job.
#
#   CONFIG=experiments/thesis.json OUT=/shared/results/thesis SHARDS=16 \
#     bash experiments/suite.sbatch submit
#
# submits `sbatch --array=0-(SHARDS-1)` of this script (each task runs
# `drlab suite CONFIG --out OUT --shard $SLURM_ARRAY_TASK_ID/SHARDS --jobs $SLURM_CPUS_PER_TASK`)
# and a merge job that starts after every task ended (`--dependency=afterany`), which runs
# `drlab suite CONFIG --out OUT --merge` into OUT/summary.json. OUT must be on a file system
# every node sees; the suite's state is that directory, so resubmitting the same command
# reruns only the cases that did not finish (a node that died, a task that hit its time limit).
# DRLAB (default build/drlab) must run on the nodes. Extra sbatch options: SBATCH_ARGS.
#
# COMMAND=search runs a worst-case search (docs/search.md) the same way: each task is
# `drlab search CONFIG --out OUT --shard $SLURM_ARRAY_TASK_ID/SHARDS`, and no merge job is
# submitted (shard 0 writes the results). A search's shards wait for each other's cases batch
# by batch, so every task of the array must run at the same time: give the array the nodes for
# all SHARDS tasks at once (or use drlab-suite-mpi --search under one allocation).
#SBATCH --job-name=drlab-suite
#SBATCH --cpus-per-task=4
#SBATCH --time=02:00:00
#SBATCH --output=drlab-suite-%A_%a.out
set -euo pipefail
: "${CONFIG:?set CONFIG to the suite configuration}"
: "${OUT:?set OUT to the suite directory (shared by every node)}"
SHARDS=${SHARDS:-8}
DRLAB=${DRLAB:-build/drlab}
COMMAND=${COMMAND:-suite}
case "$COMMAND" in suite|search) ;; *) echo "COMMAND must be suite or search, not $COMMAND" >&2; exit 2 ;; esac

case "${1:-task}" in
  submit)
    array=$(sbatch --parsable ${SBATCH_ARGS:-} --array="0-$((SHARDS - 1))" \
      --export=ALL,CONFIG="$CONFIG",OUT="$OUT",SHARDS="$SHARDS",DRLAB="$DRLAB",COMMAND="$COMMAND" "$0" task)
    [ "$COMMAND" = search ] && exit 0
    sbatch --parsable ${SBATCH_ARGS:-} --dependency="afterany:$array" --cpus-per-task=1 \
      --export=ALL,CONFIG="$CONFIG",OUT="$OUT",SHARDS="$SHARDS",DRLAB="$DRLAB" "$0" merge
    ;;
  task)
    "$DRLAB" "$COMMAND" "$CONFIG" --out "$OUT" --shard "${SLURM_ARRAY_TASK_ID:?not in a Slurm array}/$SHARDS" \
      --jobs "${SLURM_CPUS_PER_TASK:-1}" --quiet
    ;;
  merge)
    "$DRLAB" suite "$CONFIG" --out "$OUT" --merge
    ;;
  *)
    echo "usage: CONFIG=... OUT=... [SHARDS=N] bash $0 submit" >&2
    exit 2
    ;;
esac
