#!/usr/bin/env bash
# The instability guard (core/Stability.hpp): a run past its stability limit ends with one line
# (step, time, body, stable dt estimate, last good checkpoint), exit code 1, no result that looks
# complete (no summary.json, final.csv or time series), and its last checkpoint intact (resuming
# it up to its own step succeeds), for a forced dt past the limit of a drag plugin and of a bonded
# block. A velocity-dependent force enters the critical time step.
# Usage: instability_guard.sh <spall-run> <libspall_drag.so> <work dir>
set -u
exe=$1 drag=$2 work=$3
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail=0
bad() { echo "FAIL $*"; fail=1; }
# name, expected text, args...: exit 1 with exactly one line on stderr containing text.
expect_error() {
  local name=$1 text=$2; shift 2
  "$exe" --no-progress "$@" >/dev/null 2>err.txt; local rc=$?
  if [ $rc -ne 1 ] || [ "$(wc -l < err.txt)" -ne 1 ] || ! grep -q -- "$text" err.txt; then
    bad "$name: rc=$rc: $(cat err.txt)"
  else
    echo "ok   $name: $(cat err.txt)"
  fi
}
# The run stopped by the guard committed no result (and left no temporary file).
nothing_committed() {
  local name=$1 dir=$2
  for f in summary.json final.csv energy.csv; do
    [ ! -e "$dir/$f" ] || bad "$name: left $f behind"
  done
  [ -z "$(find "$dir" -name '*.tmp*')" ] || bad "$name: left temporary files"
}
# ...but its checkpoint, which resumes to its step.
stopped_cleanly() {
  local name=$1 dir=$2
  nothing_committed "$name" "$dir"
  local step
  step=$(sed -n 's/.*last good checkpoint: .*checkpoint.bin (step \([0-9]*\)).*/\1/p' err.txt)
  [ -n "$step" ] || { bad "$name: no checkpoint named"; return; }
  if "$exe" --no-progress --resume "$dir" --plugin "$drag" --set run.steps="$step" >/dev/null 2>err2.txt &&
    grep -q "\"steps\": $step," "$dir/summary.json"; then
    echo "ok   $name: checkpoint of step $step intact (resumed)"
  else
    bad "$name: checkpoint of step $step does not resume: $(cat err2.txt)"
  fi
}
scene=$here/data/drag_scene.ini
# rate dt = 1: stable.
"$exe" --no-progress "$scene" --plugin "$drag" --set run.output="$work/stable" >/dev/null 2>err.txt ||
  bad "stable drag run: $(cat err.txt)"
# The plugin's dissipated energy has its own energy.csv column, and the columns add up to total
# (stored and dissipated columns added, external ones subtracted).
awk -F, 'NR == 1 { for (k = 1; k <= NF; ++k) hdr[k] = $k; if ($0 !~ /,drag,/) { print "no drag column: " $0; exit 1 }; next }
  { s = 0; for (k = 3; k < NF; ++k) s += (index(hdr[k], "external") == 1 ? -$k : $k)
    if ((s - $NF) ^ 2 > 1e-24 * ($NF ^ 2) + 1e-60) { print "row " NR ": columns sum to " s ", total " $NF; exit 1 } }' \
  "$work/stable/energy.csv" || bad "energy.csv columns of the drag run"
# rate dt = 3: the critical step includes the drag (2 / rate), so dt is refused at setup...
expect_error "drag past its stable rate" "above the critical time step estimate 6.66" \
  "$scene" --plugin "$drag" --set drag.rate=3e6 --set run.output="$work/refused"
# ...and forced, the velocity doubles every step: the energy balance rises at once...
expect_error "forced drag run" "unstable run stopped at step 10 .*energy created: .*stable dt estimate 6.66.*e-07 s at setup" \
  "$scene" --plugin "$drag" --set drag.rate=3e6 --set velocity_verlet.force_dt=true \
  --set run.output="$work/forced"
nothing_committed "forced drag run" "$work/forced"
# ...and without the energy check the kinetic energy's runaway growth stops the run.
expect_error "forced drag run, kinetic runaway" "unstable run stopped at step .*kinetic energy grew.*body 0.*stable dt estimate 6.66.*e-07 s at setup.*; last good checkpoint: .*checkpoint.bin" \
  "$scene" --plugin "$drag" --set drag.rate=3e6 --set velocity_verlet.force_dt=true \
  --set run.energy_guard=false --set run.output="$work/forced_kinetic"
stopped_cleanly "forced drag run, kinetic runaway" "$work/forced_kinetic"
# A forced dt above the limit without any velocity-dependent force: a dense bonded block at 3.1x
# its 6.47 ps critical step, touched by a particle at 0.1 mm/s; the disturbance grows
# geometrically until the guard stops the run.
printf '[run]\nsteps = 400\ncheckpoint_interval = 10\n[lattice]\nsize = 464e-9 464e-9 464e-9\nradius = 58e-9\n[sphere.touch]\ngroup = particle\nradius = 58e-9\nposition = 232e-9 232e-9 1e-6\nvelocity = 0 0 -1e-4\ntouch = true\n[engines]\nlist = collider bond_force hertz_law rk4 energy_tracker\n[rk4]\ndt = 2e-11\nforce_dt = true\n' > block.ini
expect_error "forced dt above the limit" "unstable run stopped at step .*stable dt estimate 6.47.*e-12 s at setup.*; last good checkpoint: .*checkpoint.bin" \
  block.ini --set run.output="$work/forced_dt"
stopped_cleanly "forced dt above the limit" "$work/forced_dt"
# At 10x, every bond breaks within a few steps and the state stays bounded (no runaway growth):
# the energy balance rose 5e17-fold above the energy the run was given. Caught at the first
# check, before the first checkpoint, so none is named.
expect_error "forced dt 10x the limit" "unstable run stopped at step 10 .*energy created: .*run.energy_guard = false.*stable dt estimate 6.47.*e-12 s at setup.*; last good checkpoint: none" \
  block.ini --set rk4.dt=6.5e-11 --set run.output="$work/forced_dt10"
nothing_committed "forced dt 10x the limit" "$work/forced_dt10"
# The same run with the energy guard off finishes (the check is the energy guard's alone).
"$exe" block.ini --set rk4.dt=6.5e-11 --set run.energy_guard=false --set run.output="$work/unguarded" \
  --no-progress >/dev/null 2>&1 || { echo "FAIL: 10x run with run.energy_guard = false did not finish"; fail=1; }
exit $fail
