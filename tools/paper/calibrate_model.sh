#!/bin/bash
# Calibrates the parameters the paper does not give (docs/paper.md "The calibrated
# model") against what it does publish: Table 2 (rise time, settling time, overshoot
# and steady-state error of both controllers for ML = 2.5, 5 and 8 kg, with Table 1's
# gains fixed) and Fig. 6a's open-loop timing (the +2 V stroke in under 1 s, the
# return in about 2 s), as one weighted least-squares problem of `blocksim fit`:
# DIRECT-L over the bounds below, BOBYQA from its best point (the metrics jump where
# a response starts or stops settling, so difference quotients are mostly noise), then
# Levenberg-Marquardt with bounds.
#
#   tools/paper/calibrate_model.sh [BLOCKSIM] [OUT_DIR]     (defaults: build/bin/blocksim, diagrams)
#
# Table 1 is read two ways, each calibrated with the same budget (the two fits run at
# once, CALIBRATE_JOBS threads each, default 1):
#   parallel  its Ki, Kd are the parallel PID gains (MODEL.md)
#   T         its "Ki" is eq. 19's T, so the integral gain is Kp/T = 126.82/99.24 = 1.2779 V/(m s)
# (the full eq. 19 reading, Kd = Kp*Td = 2153, drives both loops into the end stop).
# Each fit goes to OUT_DIR/calibration/READING.{xml,json}; the reading with the lower
# sum of squares becomes OUT_DIR/calibrated_model.xml (with its Ki when it is T), which
# `reproduce-paper --model calibrated|both` reads. Deterministic: DIRECT-L, BOBYQA and
# Levenberg-Marquardt are, and the runs of one step do not depend on the threads.
#
# Bounds, for the paper's 15 mm bore, 500 mm stroke cylinder at 5 bar (stall force
# 4e5 Pa * 1.77e-4 m^2 = 71 N) and 2.5-8 kg loads:
#   Fc      0.5-20 N       seal friction of small cylinders is 3-15 % of the stall force
#   Fs      0.5-30 N       static friction, up to 1.5 times the largest Coulomb force
#   sigma0  1e3-1e6 N/m    bristle deflection of 5 um to 5 mm at Fc
#   sigma1  0-3000 N s/m   up to twice the critical damping of sigma0 with the 8 kg load
#   B       0-60 N s/m     at most 30 N at 0.5 m/s
#   vs      1e-3-0.1 m/s   Stribeck velocity of elastomer seals
#   Cf      0.5-1.0        a discharge coefficient: 0.6-0.8 sharp-edged, never above 1
#   V0A,V0B 1e-6-3e-5 m^3  end cap and port (about 1 cm^3) plus 0-2 m of 4 mm tube (12.6 cm^3/m)
#   Mp      0.1-0.4 kg     a 6 mm steel rod of 0.55 m is 0.12 kg, plus piston and nut
#   drod    4-8 mm         ISO 6432 rods for 12-16 mm bores are 6 mm
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
blocksim=$(realpath "${1:-$root/build/bin/blocksim}")
out=$(realpath "${2:-$root/diagrams}")
jobs=${CALIBRATE_JOBS:-1}
cd "$root"
mkdir -p "$out/calibration"

# Table 2 (the paper's, with Table 1's gains), as targets with the scale each is
# judged by: 0.02 s of rise time, 15 % of the settling time, 1 % of overshoot, and
# the steady-state error within 0.03 mm (cascade) or 1 mm (PID).
step_targets() {  # tr ts ts_scale os ess ess_scale (SI units)
  echo "target:rise_time_s=$1:0.02; target:settling_time_s=$2:$3; target:overshoot_percent=$4:1; target:steady_state_error=$5:$6"
}

# One reading's fit; GAINS are overrides put before every closed loop's own.
fit_reading() {  # READING GAINS
  local pid="diagram:diagrams/closed_loop_pid.xml" gains=$2
  local experiments=(
    --experiment "${gains}ML=2.5; $(step_targets 0.280 1.270 0.19 7.801 2.9e-5 3e-5)"
    --experiment "${gains}ML=5; $(step_targets 0.290 1.302 0.195 8.670 3.3e-5 3e-5)"
    --experiment "${gains}ML=8; $(step_targets 0.290 1.204 0.18 7.806 3.9e-5 3e-5)"
    --experiment "${gains}ML=2.5; $pid; $(step_targets 0.230 12.120 1.8 35.501 5.002e-3 1e-3)"
    --experiment "${gains}ML=5; $pid; $(step_targets 0.210 9.350 1.4 35.301 5.030e-3 1e-3)"
    --experiment "${gains}ML=8; $pid; $(step_targets 0.191 5.610 0.84 35.404 8.210e-3 1e-3)"
    # Fig. 6a: E1a's +2 V stroke from mid-stroke to the end in under 1 s (0.8 +- 0.2 s),
    # the -2 V return over the whole stroke in about 2 s (+- 0.3 s); run to 5 s so that it can.
    --experiment "ML=2.5; diagram:diagrams/open_loop_step.xml; t-end:5; target:extend_time_s=0.8:0.2; target:retract_time_s=2.0:0.3"
  )
  # From the issue's hand-moved friction (Fc 9.1 N, Fs 22 N, sigma1 1680 N s/m, B 1 N s/m,
  # Cf 0.86) and MODEL.md's other values.
  local vary=(
    --vary plant/Fc=0.5:20:9.1 --vary plant/Fs=0.5:30:22 --vary plant/sigma0=1e3:1e6:1e5
    --vary plant/sigma1=0:3000:1680 --vary plant/B=0:60:1 --vary plant/vs=1e-3:0.1:0.01
    --vary plant/Cf=0.5:1:0.86 --vary plant/V0A=1e-6:3e-5:5e-6 --vary plant/V0B=1e-6:3e-5:5e-6
    --vary plant/Mp=0.1:0.4:0.15 --vary plant/drod=0.004:0.008:0.006
  )
  "$blocksim" fit diagrams/closed_loop_cascade.xml "${vary[@]}" "${experiments[@]}" \
    --global direct --global-evals "${CALIBRATE_GLOBAL_EVALS:-350}" --local-evals "${CALIBRATE_LOCAL_EVALS:-200}" \
    --max-iterations "${CALIBRATE_ITERATIONS:-3}" --jobs "$jobs" -q \
    --out "$out/calibration/$1.xml" --json "$out/calibration/$1.json" > "$out/calibration/$1.txt"
}

fit_reading parallel "" &
parallel_fit=$!
fit_reading T "Ki=1.2779; " &
T_fit=$!
wait "$parallel_fit"
wait "$T_fit"

cost() { sed -n 's/^  "cost": \([^,]*\),$/\1/p' "$out/calibration/$1.json"; }
if awk -v a="$(cost parallel)" -v b="$(cost T)" 'BEGIN { exit !(b < a) }'; then
  # The T reading: its integral gain goes into the file, before the plant's parameters.
  sed 's|^\(<parameters [^>]*>\)$|\1\n    <param name="Ki" value="1.2779" unit="V/(m s)" doc="Table 1 read as eq. 19: Ki = Kp/T = 126.82/99.24"/>|' \
    "$out/calibration/T.xml" > "$out/calibrated_model.xml"
  echo "calibrate_model.sh: Table 1 read as eq. 19's T fits better (S = $(cost T) against $(cost parallel))"
else
  cp "$out/calibration/parallel.xml" "$out/calibrated_model.xml"
  echo "calibrate_model.sh: Table 1 read as parallel gains fits better (S = $(cost parallel) against $(cost T))"
fi
