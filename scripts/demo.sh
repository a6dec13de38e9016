#!/usr/bin/env bash
# The main job on a fresh Debian 12 machine: install the dependencies, build
# (which regenerates generated/ from models/), check the generated code, and
# run a demo of the bundled models. Plots and trajectories go to build/demo/.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
./scripts/build.sh
./build/generator/tripodyn-gen --quiet --check generated/ models/*.yaml && echo "generated/ matches models/ (tripodyn-gen --check)"

T=./build/runtime/cli/tripodyn
out=build/demo
mkdir -p "$out"
say() { printf '\n== %s\n' "$*"; }

say "The compiled-in models"
$T list

say "leg3 at one state, thigh lengthened at run time (--param d2=0.45)"
$T eval leg3 --q -0.5,1.2,0 --qd 0.1,0,0 --qdd 0,0,0 --param d2=0.45

say "leg3 swinging passively for 5 s (Dormand-Prince 5(4)): energy is conserved"
$T simulate leg3 --q0 0.3,0.2,-0.5 --qd0 1,0,0 --t 5 --dt 1e-3 --integrator dopri5 --rtol 1e-12 --atol 1e-12 --out "$out/leg3.csv"
awk -F, 'NR==2{e0=$NF} END{printf "energy at t=0: %.12f J, at t=%s s: %.12f J, relative change %.2e\n", e0, $1, $NF, ($NF-e0)/e0}' "$out/leg3.csv"

say "pendulum2 (thesis eq. 3.17-3.18): the passive rod collapses to the singular d = 0"
if $T simulate pendulum2 --q0 1,0 --qd0 0,0 --t 1 --dt 5e-4 --integrator dopri5 --out "$out/pendulum2.csv"; then
  echo "(unexpected: no singularity)"
else
  echo "(stopped there, as it should: exit code 3; rows so far in $out/pendulum2.csv)"
fi

say "semisimple: the passive tilt phi0 about the A-B foot line, every coordinate passive"
# With leg C frozen at (yaw 0, pitch 0.3) the upright equilibrium is phi0 = -0.529 rad, a
# saddle with rate sqrt(m g l / I) = 3.56 1/s (tests/models/test_semisimple_pendulum.cpp; the
# dashed line is its stable direction). Here leg C swings too, which bends the trajectories.
rm -f "$out"/semisimple_*.csv
i=0
for start in "-0.629,0.356" "-0.629,0.1" "-0.629,0.6" "-0.429,-0.356" "-0.429,-0.1" "-0.429,-0.6" "-0.579,0.0" "-0.479,0.0"; do
  # leg C swings freely too; where its knee mass crosses its yaw axis D is singular and the run stops
  $T simulate semisimple --q0 "${start%,*},0,0.3" --qd0 "${start#*,},0,0" --t 0.3 --dt 2e-3 --out "$out/semisimple_$i.csv" \
    >/dev/null 2>&1 || true
  i=$((i + 1))
done
gnuplot <<GP
set terminal pngcairo size 800,600
set output "$out/semisimple_phase_portrait.png"
set datafile separator ","
set xlabel "phi0 (rad)"; set ylabel "phi0 rate (rad/s)"; set key off; set grid
set xrange [-0.9:-0.15]; set yrange [-1.5:1.5]
set title "semisimple from leg C at (0, 0.3), all passive: tilt phi0 about the A-B foot line"
plot for [f in system("ls $out/semisimple_*.csv")] f every ::1 using 2:5 with lines lw 2, \\
     -3.5615*(x + 0.5293) dt 2 lc "black" title "stable direction with leg C frozen"
GP
echo "plot: $out/semisimple_phase_portrait.png (equilibrium phi0 = -0.529 rad)"

say "tripod15 landing on all three feet at 0.5 m/s, restitution e = 0.3 (impact map, thesis eq. 2.22)"
$T impact tripod15 --q 0,0,0.35,0,0,0,0,0.6,0.9,0,0.6,0.9,0,0.6,0.9 \
  --qd 0,0,-0.5,0,0,0,0,0,0,0,0,0,0,0,0 --contacts foot_A,foot_B,foot_C --e 0.3
