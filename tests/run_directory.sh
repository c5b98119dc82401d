#!/usr/bin/env bash
# Interrupted and repeated runs (core/RunDirectory):
#  1. kill -9 during a run, then a rerun: no stale temporary files, and every file equals an
#     uninterrupted run's;
#  2. kill -9 during a rerun (--overwrite) over a finished run: no summary.json, and
#     spall-analyze reports the directory incomplete;
#  3. a full disk (a small tmpfs, where this test may mount one): one error line, exit 1, no
#     summary.json, and every file under a final name complete;
#  4. a rerun (--overwrite) over a finished run that is refused at setup: one error line, and the
#     finished run's files as they were.
# Usage: run_directory.sh <spall-run> <spall-nanoindent> <spall-analyze> <work dir>
set -u
run=$1 nano=$2 analyze=$3 work=$4
if mountpoint -q "$work/tmpfs" 2>/dev/null; then umount "$work/tmpfs"; fi
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail=0
bad() { echo "FAIL $*"; fail=1; }
scene() { # output directory, steps
  cat <<INI
[run]
output = $1
steps = $2
[lattice]
size = 1.74e-6 1.74e-6 0.928e-6
radius = 58e-9
porosity = 0.1
[engines]
list = boundary_conditions collider bond_force hertz_law local_damper rk4 energy_tracker vtk_recorder
[boundary_conditions]
fix = bottom
[vtk_recorder]
interval = 100
[energy_tracker]
interval = 10
INI
}
# Starts a run in the background and kills it with SIGKILL once its temporary files exist.
kill_midway() { # pattern of a temporary file, command...
  local pattern=$1; shift
  "$@" >/dev/null 2>&1 &
  local pid=$! waited=0
  until compgen -G "$pattern" >/dev/null; do
    sleep 0.05; waited=$((waited + 1))
    if ! kill -0 $pid 2>/dev/null || [ $waited -gt 1200 ]; then
      bad "the run ended before it could be killed"; return 1
    fi
  done
  sleep 0.3
  kill -9 $pid; wait $pid 2>/dev/null
  return 0
}
digest() { (cd "$1" && find . -type f ! -name summary.json -print0 | sort -z | xargs -0 sha256sum); }

# 1. kill -9 during a run, then a rerun.
# 3000 steps, about 2 s on one idle core: long enough that the kill 0.3 s after the run's first
# temporary file lands mid-run (300 steps took 0.2 s once the bond pass was vectorised).
scene "$work/whole" 3000 > whole.ini
scene "$work/killed" 3000 > killed.ini
"$run" whole.ini --threads 1 --no-progress >/dev/null 2>&1 || bad "the uninterrupted run failed"
if kill_midway "$work/killed/energy.csv.tmp*" "$run" killed.ini --threads 1 --no-progress; then
  [ -f killed/summary.json ] && bad "a killed run has summary.json"
  compgen -G "killed/*.tmp*" >/dev/null || bad "no temporary file left by the kill (test is void)"
  "$run" killed.ini --threads 1 --no-progress >/dev/null 2>&1 || bad "the rerun after kill -9 failed"
  if [ -n "$(find killed -name '*.tmp*')" ]; then bad "stale temporaries: $(find killed -name '*.tmp*')"; fi
  [ "$(digest whole)" == "$(digest killed)" ] || bad "the rerun differs from an uninterrupted run"
  echo "ok   kill -9 then rerun: $(digest killed | wc -l) files equal an uninterrupted run, no temporaries"
fi

# 2. kill -9 during a rerun over a finished run.
# A ramp of 40 ns (about 2.5 s on one idle core): the smoke preset's own schedule ended within
# the 0.3 s the kill waits once the bond pass was fast (0.26 s, so the rerun finished unkilled).
smoke=(--preset smoke --no-progress --threads 1 --set run.output="$work/nano" --set indenter_load.p_max=2e-4
  --set indenter_load.ramp_time=4e-8)
"$nano" "${smoke[@]}" >/dev/null 2>&1 || bad "the nanoindentation run failed"
"$analyze" nano/ph.csv >/dev/null || bad "spall-analyze refuses a finished run"
if kill_midway "$work/nano/ph.csv.tmp*" "$nano" "${smoke[@]}" --overwrite; then
  [ -f nano/summary.json ] && bad "a killed rerun left summary.json: it looks finished"
  # ph.csv is either the old run's, a new one's, or gone: never analysed as a finished result.
  "$analyze" nano/ph.csv >/dev/null 2>err.txt && bad "spall-analyze accepts an interrupted run"
  grep -q "not part of a finished run\|cannot read" err.txt || bad "spall-analyze: $(cat err.txt)"
  echo "ok   kill -9 during a rerun over a finished run: no summary.json; $(cat err.txt)"
fi

# 4. An overwrite refused at setup (a bond law the doubles cannot carry) keeps the finished run.
cp whole/summary.json whole.summary
before=$(digest whole)
"$run" whole.ini --threads 1 --no-progress --overwrite --set material.0.E=1e308 >/dev/null 2>err.txt
rc=$?
[ "$rc" -eq 1 ] && [ "$(wc -l < err.txt)" -eq 1 ] || bad "refused overwrite: exit $rc, $(cat err.txt)"
cmp -s whole/summary.json whole.summary || bad "refused overwrite: summary.json changed or gone"
[ "$(digest whole)" == "$before" ] || bad "refused overwrite: the finished run's files changed"
[ -z "$(find whole -name '.replaced*')" ] || bad "refused overwrite: left $(find whole -name '.replaced*')"
echo "ok   overwrite refused at setup: the finished run kept ($(digest whole | wc -l) files); $(cat err.txt)"

# 3. A full disk: at a VTK frame (100k) and at a CSV (400k).
mkdir -p tmpfs
for size in 100k 400k; do
  if ! mount -t tmpfs -o size=$size tmpfs "$work/tmpfs" 2>/dev/null; then
    echo "skipped: disk-full test (cannot mount a tmpfs here; needs root)"; break
  fi
  scene "$work/tmpfs/run" 300 > full.ini
  "$run" full.ini --threads 1 --no-progress >/dev/null 2>err.txt; rc=$?
  [ "$rc" -eq 1 ] || bad "disk full ($size): exit code $rc"
  [ "$(wc -l < err.txt)" -eq 1 ] || bad "disk full ($size): $(wc -l < err.txt) error lines: $(cat err.txt)"
  [ -f tmpfs/run/summary.json ] && bad "disk full ($size): summary.json written"
  for f in $(find tmpfs/run -type f); do
    case $f in
      *.tmp*) bad "disk full ($size): temporary left: $f" ;;
      *.vtp) [ "$(tail -c 11 "$f")" == "</VTKFile>" ] || bad "disk full ($size): truncated $f" ;;
      *.pvd) tail -n 1 "$f" | grep -q "</VTKFile>" || bad "disk full ($size): truncated $f" ;;
      *.csv) [ -z "$(tail -c 1 "$f")" ] || bad "disk full ($size): truncated $f" ;;
    esac
  done
  echo "ok   disk full ($size): exit $rc, $(cat err.txt)"
  umount "$work/tmpfs"
done
exit $fail
