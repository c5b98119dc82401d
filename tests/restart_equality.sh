#!/usr/bin/env bash
# Restart equality (docs/checkpoint.md): a straight run must equal, file by file and bit for bit,
# (a) a run stopped half-way (KEY = HALF) and resumed to the end (KEY = FULL), with 1 and with 2
# threads, and (b) a run killed with SIGKILL after its first checkpoint (every EVERY steps) and
# resumed. KEY is run.steps or run.duration. Compared: every output
# (final.csv positions and velocities, ruptures.csv, ph.csv or impact.csv, energy.csv,
# fragments.csv, the .pvd frame lists and every .vtp frame with bond states) and summary.json
# without wall times, thread counts, output paths and checkpoint counters.
# Usage: restart_equality.sh <scene exe> <work dir> KEY FULL HALF EVERY [scene options...]
set -u
exe=$1 work=$2 key=$3 full=$4 half=$5 every=$6
shift 6
opts=("$@" --no-progress)
rm -rf "$work" && mkdir -p "$work" || exit 1
fail() { echo "FAIL: $*"; exit 1; }
run() { "$exe" "${opts[@]}" "$@" >"$work/out.txt" 2>"$work/err.txt" || fail "$exe $*: $(cat "$work/err.txt")"; }
resume() { "$exe" --no-progress --resume "$@" >"$work/out.txt" 2>"$work/err.txt" || fail "--resume $*: $(cat "$work/err.txt")"; }
volatile='"(wall_time_s|checkpoints|checkpoint_bytes|checkpoint_write_s|resumed_from_step|run\.output|run\.threads|run\.checkpoint_interval|threads)"'
same() { # reference dir, other dir
  local a=$1 b=$2 files
  files=$(cd "$a" && find . -type f ! -name summary.json ! -name checkpoint.bin | sort)
  [ "$files" = "$(cd "$b" && find . -type f ! -name summary.json ! -name checkpoint.bin | sort)" ] ||
    fail "$b has other files than $a: $(diff <(cd "$a" && find . -type f | sort) <(cd "$b" && find . -type f | sort) | tr '\n' ' ')"
  for f in $files; do cmp -s "$a/$f" "$b/$f" || fail "$b/$f differs from $a/$f"; done
  cmp -s <(grep -vE "$volatile" "$a/summary.json") <(grep -vE "$volatile" "$b/summary.json") ||
    fail "summary.json differs: $(diff <(grep -vE "$volatile" "$a/summary.json") <(grep -vE "$volatile" "$b/summary.json") | tr '\n' ' ')"
  echo "ok   $b equals $a ($(echo "$files" | wc -l) files)"
}
run --threads 1 --set run.output="$work/straight" --set "$key=$full"
grep -q '"stop_reason": "completed"' "$work/straight/summary.json" || fail "the straight run stopped early"
for t in 1 2; do
  run --threads $t --set run.output="$work/half$t" --set "$key=$half"
  resume "$work/half$t" --threads $t --set "$key=$full"
  grep -q '"resumed_from_step": [1-9]' "$work/half$t/summary.json" || fail "half$t was not resumed"
  same "$work/straight" "$work/half$t"
done
# SIGKILL in the middle of a run, after its first checkpoint; then --resume completes it.
"$exe" "${opts[@]}" --threads 2 --set run.output="$work/killed" --set "$key=$full" \
  --set run.checkpoint_interval="$every" >/dev/null 2>&1 &
pid=$!
until [ -e "$work/killed/checkpoint.bin" ]; do
  kill -0 $pid 2>/dev/null || fail "the run ended before its first checkpoint"
  sleep 0.01
done
kill -9 $pid
wait $pid 2>/dev/null
rc=$?
[ $rc -eq 137 ] || fail "the run was not killed mid-run (exit $rc): make it longer"
[ ! -e "$work/killed/summary.json" ] || fail "a killed run left a summary.json"
resume "$work/killed" --threads 1
same "$work/straight" "$work/killed"
