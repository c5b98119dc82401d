#!/usr/bin/env bash
# A scene executable is a preset of the runner: `spall-run scene.ini preset.ini` must give the
# same results, to the last bit, as `<exe> --preset NAME` did in <exe dir> (E_r and H, final.csv,
# every time series).
# Usage: scene_equivalence.sh <spall-run> <scene.ini> <preset.ini> <exe dir> <work dir> <keys...>
set -u
run=$1 scene=$2 presetFile=$3 exeDir=$4 work=$5
shift 5
rm -rf "$work" || exit 1
"$run" "$scene" "$presetFile" --no-progress --set run.output="$work" > /dev/null || exit 1
fail=0
for key in "$@"; do
  a=$(grep -o "\"$key\": *[^,}]*" "$exeDir/summary.json")
  b=$(grep -o "\"$key\": *[^,}]*" "$work/summary.json")
  if [ -z "$a" ] || [ "$a" != "$b" ]; then echo "FAIL $key: '$a' vs '$b'"; fail=1; else echo "ok   $a"; fi
done
for f in "$exeDir"/*.csv; do
  if cmp -s "$f" "$work/$(basename "$f")"; then echo "ok   $(basename "$f") identical"
  else echo "FAIL $(basename "$f") differs"; fail=1; fi
done
exit $fail
