#!/bin/sh
# Evaluations per second against the number of MPI ranks K in the physics world.
# K=1 is the plain single-process run (--threads 1); K>=2 is rank 0 running the GA and K-1
# worker ranks evaluating. Every run uses the same seed and must end with the same best cost.
# Usage: bench/mpi/bench_mpi.sh [BTFORGE] [extra evolve flags...]   (from the repository root)
set -eu
BTFORGE=${1:-build/cli/btforge}
[ $# -gt 0 ] && shift
MPIRUN=${MPIRUN:-mpirun --allow-run-as-root --oversubscribe}
ARGS="evolve domains/tower3.yaml --world physics --population 16 --generations 4 --seed 3 --threads 1 --json $*"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

field() { sed -n "s/^  \"$2\": \\([^,]*\\),\\{0,1\\}\$/\\1/p" "$1"; }

printf '%-22s %11s %8s %9s %8s  %s\n' "run" "evaluations" "episodes" "wall s" "eval/s" "best_cost"
report() {
  e=$(field "$2" evaluations); ep=$(field "$2" episodes); w=$(field "$2" wall_seconds); c=$(field "$2" best_cost)
  printf '%-22s %11s %8s %9.2f %8.2f  %s\n' "$1" "$e" "$ep" "$w" "$(echo "$e / $w" | bc -l)" "$c"
}
$BTFORGE $ARGS >"$out/k1.json"
report "K=1 (one process)" "$out/k1.json"
for k in 2 3; do
  $MPIRUN -np $k $BTFORGE $ARGS --mpi >"$out/k$k.json"
  report "K=$k (mpirun --mpi)" "$out/k$k.json"
  if [ "$(grep -E '"(best_cost|best_genome|evaluations)"' "$out/k1.json")" != \
       "$(grep -E '"(best_cost|best_genome|evaluations)"' "$out/k$k.json")" ]; then
    echo "K=$k: result differs from the single-process run" >&2
    exit 1
  fi
done
