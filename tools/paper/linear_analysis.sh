#!/bin/bash
# The paper's loops, linearised (docs/linear-analysis.md): Bode plots and margins of
# the classical PID loop and of both cascade loops for ML = 2.5, 5, 8 kg, with
# Table 1's and the tuned gains, at mid-stroke: x = x_ref = 0.25 m, at rest, chambers
# at their initial pressures, the valve held at U0 volts by the PID's integrator
# (at u = 0 exactly the valve's flow gain, and so every loop gain, is zero).
# Prints a markdown table of the margins and writes the CSVs and figures to OUT_DIR.
#
#   tools/paper/linear_analysis.sh [BLOCKSIM] [OUT_DIR] [U0]
#   (defaults: build/bin/blocksim, out/linear, 1 V)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
blocksim=$(realpath "${1:-$root/build/bin/blocksim}")
out=$(realpath -m "${2:-$root/out/linear}")
u0=${3:-1}
mkdir -p "$out"
cd "$root"

# loop name, diagram, opening signal, the PID integrator that holds the valve at u0
loops=("pid:closed_loop_pid:u:ctrl/pid.I" "cascade-outer:closed_loop_cascade:ctrl/position/pid.u:ctrl/position/pid.I"
       "cascade-inner:closed_loop_cascade:ctrl/velocity.y:ctrl/position/pid.I")
echo "| loop | gains | ML [kg] | PM [deg] | at [Hz] | GM [dB] | at [Hz] | Ms | closed-loop BW [Hz] | closed loop |"
echo "|---|---|---|---|---|---|---|---|---|---|"
for entry in "${loops[@]}"; do
  IFS=: read -r loop diagram opening integrator <<< "$entry"
  controller=${diagram#closed_loop_}
  printf '<?xml version="1.0"?>\n<parameters doc="mid-stroke, valve at %s V">\n  <state name="%s" value="%s"/>\n</parameters>\n' \
    "$u0" "$integrator" "$u0" > "$out/op_$loop.xml"
  for gains in paper tuned; do
    params=()
    [[ $gains == tuned ]] && params=(--params "diagrams/tuned_gains_$controller.xml")
    for ml in 2.5 5 8; do
      name="${loop}_${gains}_ML$ml"
      report=$("$blocksim" bode "diagrams/$diagram.xml" "${params[@]}" --set "ML=$ml" --set x_final=0.25 \
        --initial "$out/op_$loop.xml" --open "$opening" --f-min 0.001 --f-max 1000 --points 600 \
        --out "$out/$name.csv" --json "$out/$name.json")
      pick() { sed -nE "$1" <<< "$report" | head -1; }
      num='([-+0-9.e]+)'
      pm=$(pick "s/.*phase margin $num deg at $num Hz.*/\\1 | \\2/p"); pm=${pm:-none | -}
      gm=$(pick "s/.*gain margin $num dB at $num Hz.*/\\1 | \\2/p"); gm=${gm:-inf | -}
      ms=$(pick "s/.*sensitivity peak Ms $num .*/\\1/p")
      bw=$(pick "s/.*closed-loop bandwidth $num Hz.*/\\1/p"); bw=${bw:--}
      stable=$(pick 's/.*closed loop (stable|marginally stable|UNSTABLE).*/\1/p')
      echo "| $loop | $gains | $ml | $pm | $gm | $ms | $bw | $stable |"
    done
  done
done

# One figure per loop: magnitude and phase of L for the three masses and both gains.
for entry in "${loops[@]}"; do
  IFS=: read -r loop diagram opening integrator <<< "$entry"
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
set xrange [0.001:1000]
set grid
set multiplot layout 2,1 title 'Loop transfer L at mid-stroke, valve at $u0 V: $loop loop (opened at $opening)'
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
