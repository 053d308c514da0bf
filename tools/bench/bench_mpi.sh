#!/usr/bin/env bash
# Sweep throughput with 1 and 2 MPI ranks (--jobs 1 each) on this machine, then rank
# 0's capacity as a coordinator (bench_mpi). Short: some seconds per line. Other work
# on the machine lowers the speed-up: check `uptime` first.
#   tools/bench/bench_mpi.sh [build dir]
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$root/build}
mpi=(mpirun --oversubscribe)
[ "$(id -u)" -eq 0 ] && mpi+=(--allow-run-as-root)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
sweep=(sweep "$root/diagrams/closed_loop_cascade.xml" --monte-carlo 24 --dist "ML=uniform(2,8)" --jobs 1)
echo "load: $(uptime | sed 's/.*load average/load average/')"
for n in 1 2; do
  # The sweep's own rate: from its first run to its last, MPI's start left out.
  "${mpi[@]}" -n "$n" "$build/bin/blocksim" "${sweep[@]}" --out "$out/r$n.csv" | head -1
done
cmp "$out/r1.csv" "$out/r2.csv" && echo "same CSV for 1 and 2 ranks"
"${mpi[@]}" -n 3 "$build/bin/bench_mpi" --items 200000
