#!/bin/bash
# The paper's tuning procedure (docs/studies.md "Tuning"): the position PID gains Kp, Ki, Kd
# of the cascade and of the classical PID loop, each minimising over ML = 2.5, 5, 8 kg
#   ITAE of the E2 step error over 10 s + 10 s^2 * RMSE of the E3 0.5 Hz tracking error,
# from Table 1, with Sbplx (150 evaluations). Writes diagrams/tuned_gains_{cascade,pid}.xml,
# which `blocksim reproduce-paper --gains tuned|both` reads.
#
#   tools/paper/tune_paper_gains.sh [BLOCKSIM] [OUT_DIR]     (defaults: build/bin/blocksim, diagrams)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
blocksim=$(realpath "${1:-$root/build/bin/blocksim}")
out=$(realpath "${2:-$root/diagrams}")
cd "$root"  # the experiments name their diagrams relative to it
for c in cascade pid; do
  experiments=()
  for ml in 2.5 5 8; do experiments+=(--experiment "ML=$ml"); done
  for ml in 2.5 5 8; do
    experiments+=(--experiment "ML=$ml; f=0.5; diagram:diagrams/tracking_$c.xml; objective:rmse; weight:10")
  done
  "$blocksim" tune "diagrams/closed_loop_$c.xml" \
    --vary Kp=10:400 --vary Ki=0:400 --vary Kd=0:40 \
    --objective itae --t-end 10 "${experiments[@]}" \
    --local sbplx --max-evals 150 --out "$out/tuned_gains_$c.xml"
done
