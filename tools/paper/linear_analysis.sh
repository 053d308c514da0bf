#!/bin/bash
# The paper's loops, linearised (docs/linear-analysis.md): Bode plots and margins of
# the classical PID loop and of both cascade loops for ML = 2.5, 5, 8 kg, with
# Table 1's and the tuned gains, at mid-stroke while the piston moves through it
# (a snapshot of the E3 0.5 Hz tracking run at t = 4 s, where x_ref = 0.25 m rising).
# Prints a markdown table of the margins and writes the CSVs and figures to OUT_DIR.
#
#   tools/paper/linear_analysis.sh [BLOCKSIM] [OUT_DIR]   (defaults: build/bin/blocksim, out/linear)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
blocksim=$(realpath "${1:-$root/build/bin/blocksim}")
out=$(realpath -m "${2:-$root/out/linear}")
mkdir -p "$out"
cd "$root"
at=4

# loop name, diagram, opening signal
loops=("pid:tracking_pid:u" "cascade-outer:tracking_cascade:ctrl/position/pid.u"
       "cascade-inner:tracking_cascade:ctrl/velocity.y")
echo "| loop | gains | ML [kg] | PM [deg] | at [Hz] | GM [dB] | at [Hz] | Ms | closed-loop BW [Hz] | stable |"
echo "|---|---|---|---|---|---|---|---|---|---|"
for entry in "${loops[@]}"; do
  IFS=: read -r loop diagram opening <<< "$entry"
  controller=${diagram#tracking_}
  for gains in paper tuned; do
    params=()
    [[ $gains == tuned ]] && params=(--params "diagrams/tuned_gains_$controller.xml")
    for ml in 2.5 5 8; do
      name="${loop}_${gains}_ML$ml"
      "$blocksim" bode "diagrams/$diagram.xml" "${params[@]}" --set "ML=$ml" --set f=0.5 --at-time $at \
        --open "$opening" --f-min 0.01 --f-max 1000 --points 500 --out "$out/$name.csv" \
        --json "$out/$name.json" --quiet
      python3 - "$out/$name.json" "$loop" "$gains" "$ml" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
m = next(iter(j["frequency_response"].values()))
def c(x, key):
    return ("%.1f" % x[key]["margin"], "%.3g" % x[key]["frequency_hz"]) if x[key] else ("inf", "-")
pm, gm = c(m, "phase_margin_deg"), c(m, "gain_margin_db")
bw = "%.3g" % m["closed_loop_bandwidth_hz"] if m["closed_loop_bandwidth_hz"] else "-"
print("| %s | %s | %s | %s | %s | %s | %s | %.2f | %s | %s |" % (sys.argv[2], sys.argv[3], sys.argv[4], pm[0], pm[1],
      gm[0], gm[1], m["sensitivity_peak"], bw, "yes" if m["closed_loop_stable"] else "no"))
PY
    done
  done
done

# One figure per loop: magnitude and phase of L for the three masses and both gains.
for entry in "${loops[@]}"; do
  IFS=: read -r loop diagram opening <<< "$entry"
  plots_mag="" plots_phase=""
  for gains in paper tuned; do
    dash=$([[ $gains == paper ]] && echo 1 || echo 2)
    colour=0
    for ml in 2.5 5 8; do
      colour=$((colour + 1))
      f="$out/${loop}_${gains}_ML$ml.csv"
      plots_mag+="'$f' using 1:2 with lines lw 1.5 dt $dash lc $colour title '$gains, ML = $ml kg', "
      plots_phase+="'$f' using 1:3 with lines lw 1.5 dt $dash lc $colour notitle, "
    done
  done
  gnuplot <<GP
set terminal pngcairo noenhanced size 1000,700
set output '$out/bode_$loop.png'
set datafile separator comma
set datafile columnheaders
set logscale x
set grid
set multiplot layout 2,1 title 'Loop transfer L at mid-stroke, $loop loop (opened at $opening)'
set ylabel 'magnitude [dB]'
set yrange [-60:60]
plot ${plots_mag%, }, 0 with lines lc 'black' notitle
set ylabel 'phase [deg]'
set xlabel 'frequency [Hz]'
set yrange [*:*]
plot ${plots_phase%, }, -180 with lines lc 'black' notitle
unset multiplot
GP
done
echo "figures: $out/bode_*.png"
