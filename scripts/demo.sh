#!/usr/bin/env bash
# The main job on a fresh Debian 12 machine: install the dependencies, build
# the two programs (which regenerates generated/ from models/), check the
# generated code, and run a demo of the bundled models. Plots and
# trajectories go to build/demo/. scripts/test.sh builds the rest.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
./scripts/build.sh tripodyn-gen tripodyn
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

say "semisimple two-leg stance, leg C frozen (thesis Fig. 3.12): the tilt phi0 about the A-B foot line is a saddle"
# Leg C frozen at theta1c = 0, theta2c = pi/6 (the stance legs' posture): the reduced equation
# alpha phi0'' + beta phi0'^2 + gamma = 0 of the generated model; the saddle (red) sits where the
# centre of mass is above the foot line, its four separatrices drawn by dopri5.
$T phase-portrait semisimple --frozen 0,0.5235987755982988 --out-dir "$out" --prefix semisimple_phase_portrait
echo "plot: $out/semisimple_phase_portrait.png"

say "a linear virtual constraint theta2c = pi/6 + k1 (phi0 - phi0*): the gains that make the equilibrium a centre"
$T phase-portrait semisimple --constraint linear --coordinate theta2c --through-equilibrium --centre-gains

say "pendulum2 pushed toward upright for 0.5 s (thesis Fig. 4.9-4.10): the critical push, Euler vs dopri5"
$T push pendulum2 --d 0.9 --phi0 0.7853981633974483 --duration 0.5 --critical --out-dir "$out"

say "tripod15 landing on all three feet at 0.5 m/s, restitution e = 0.3 (impact map, thesis eq. 2.22)"
$T impact tripod15 --q 0,0,0.35,0,0,0,0,0.6,0.9,0,0.6,0.9,0,0.6,0.9 \
  --qd 0,0,-0.5,0,0,0,0,0,0,0,0,0,0,0,0 --contacts foot_A,foot_B,foot_C --e 0.3

say "every reproduced thesis figure (docs/results.md), CSV + PNG"
$T reproduce --out "$out/figures"
