#!/usr/bin/env bash
# Restart equality (docs/checkpoint.md): a run of N steps straight must equal, file by file and
# bit for bit, (a) a run stopped after N/2 steps and resumed to N, with 1 and with 2 threads, and
# (b) a run killed with SIGKILL after its first checkpoint and resumed. Compared: every output
# (final.csv positions and velocities, ruptures.csv, ph.csv or impact.csv, energy.csv,
# fragments.csv, the .pvd frame lists and every .vtp frame with bond states) and summary.json
# without wall times, thread counts, output paths and checkpoint counters.
# Usage: restart_equality.sh <scene exe> <work dir> <N> [scene options...]
set -u
exe=$1 work=$2 n=$3
shift 3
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
run --threads 1 --set run.output="$work/straight" --set run.steps="$n"
grep -q "\"steps\": $n," "$work/straight/summary.json" || fail "the straight run did not reach step $n (stopped early?)"
for t in 1 2; do
  run --threads $t --set run.output="$work/half$t" --set run.steps=$((n / 2))
  resume "$work/half$t" --threads $t --set run.steps="$n"
  grep -q "\"resumed_from_step\": $((n / 2))" "$work/half$t/summary.json" || fail "half$t was not resumed at step $((n / 2))"
  same "$work/straight" "$work/half$t"
done
# SIGKILL in the middle of a run, after its first checkpoint; then --resume completes it.
"$exe" "${opts[@]}" --threads 2 --set run.output="$work/killed" --set run.steps="$n" \
  --set run.checkpoint_interval=$((n / 4)) >/dev/null 2>&1 &
pid=$!
until [ -e "$work/killed/checkpoint.bin" ]; do
  kill -0 $pid 2>/dev/null || fail "the run ended before its first checkpoint"
  sleep 0.01
done
kill -9 $pid
wait $pid
rc=$?
[ $rc -eq 137 ] || fail "the run was not killed mid-run (exit $rc): make N larger"
[ ! -e "$work/killed/summary.json" ] || fail "a killed run left a summary.json"
resume "$work/killed" --threads 1
same "$work/straight" "$work/killed"
