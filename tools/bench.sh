#!/usr/bin/env bash
# Builds spall_bench (Release) if needed, runs it, runs LAMMPS on a block of the same construction
# when `lmp` is installed (bench/lammps/), and prints the figures and the ratios measured in the
# same run (spall / LAMMPS per bond-step, 2-thread speedup, breaking/intact, RK4/Verlet, the
# 1M-particle scaling row, peak memory per particle). The machine may be shared and noisy: trust
# the ratios more than the absolute figures, and check the load printed at the top.
#
#   tools/bench.sh [results.json] [extra spall_bench / Google Benchmark flags...]
#
# The merged JSON (Google Benchmark results, each process's peak RSS, the LAMMPS loop times) goes
# to the first argument (default bench/results.json). The build directory is $SPALL_BENCH_BUILD
# (default build-bench/ in the source tree). To only reprint the table of an earlier run:
# SPALL_BENCH_REPORT_ONLY=1 tools/bench.sh old.json. Each benchmark runs 3 repetitions; the table
# shows their median (SPALL_BENCH_STAT=min for the fastest repetition). SPALL_BENCH_NO_MILLION=1
# skips the 1M-particle block (about 1 min and 1.5 GB), SPALL_BENCH_NO_LAMMPS=1 skips LAMMPS,
# SPALL_BENCH_LAMMPS_STEPS sets its step count (default 50). SPALL_BENCH_BASE=COMMIT also builds
# that commit's spall_bench (git archive into the build directory) and runs its 49^3 force and
# step benchmarks in the same run, for before/after ratios (SPALL_BENCH_BASE=/path/spall_bench: an
# executable built already; it links libspall dynamically, so keep a copy of its libspall.so.0 and
# pass a wrapper script that runs it with LD_LIBRARY_PATH pointing there).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
out=${1:-$root/bench/results.json}
[ $# -gt 0 ] && shift
build=${SPALL_BENCH_BUILD:-$root/build-bench}

if [ -z "${SPALL_BENCH_REPORT_ONLY:-}" ]; then
  # Configure every time (cheap when nothing changed): new OPTIONAL cmake fragments get picked up.
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=OFF >/dev/null
  cmake --build "$build" -j"$(nproc)" --target spall_bench >/dev/null
  if [ -x "${SPALL_BENCH_BASE:-}" ]; then
    baseExe=$SPALL_BENCH_BASE
  elif [ -n "${SPALL_BENCH_BASE:-}" ]; then
    base=$build/base-$SPALL_BENCH_BASE
    baseExe=$base/build/bench/spall_bench
    if [ ! -d "$base/src" ]; then
      mkdir -p "$base/src"
      git -C "$root" archive "$SPALL_BENCH_BASE" | tar -x -C "$base/src"
    fi
    cmake -S "$base/src" -B "$base/build" -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=OFF >/dev/null
    cmake --build "$base/build" -j"$(nproc)" --target spall_bench >/dev/null
  fi
  mkdir -p "$(dirname "$out")"
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
  echo "load before: $(cut -d' ' -f1-3 /proc/loadavg) on $(nproc) cores"
  # run NAME CMD...: CMD under /usr/bin/time (peak RSS in kB to $work/NAME.rss); its log on error.
  run() {
    local name=$1
    shift
    if ! /usr/bin/time -f %M -o "$work/$name.rss" "$@" >"$work/$name.log" 2>&1; then
      cat "$work/$name.log" >&2
      exit 1
    fi
  }
  bench() {
    run "$1" "${exe:-$build/bench/spall_bench}" --benchmark_out="$work/$1.json" \
      --benchmark_out_format=json --benchmark_filter="$2" "${@:3}"
  }
  # Memory: each size in a fresh process, so the peak RSS is that scene's alone.
  sizes="23|49"
  bench mem49 '^BM_Memory/sites:49/'
  if [ -z "${SPALL_BENCH_NO_MILLION:-}" ]; then
    bench mem106 '^BM_Memory/sites:106/'
    sizes="23|49|106"
  fi
  bench main "^BM_(BondForce|HertzLaw|Rk4Step|VerletStep|Rk4StepBreak|Rk4BreakOverIntact)/sites:($sizes)/" "$@"
  if [ -n "${SPALL_BENCH_BASE:-}" ]; then
    exe=$baseExe bench base "^BM_(BondForce|HertzLaw|Rk4Step|VerletStep|Rk4StepBreak)/sites:49/"
    echo "$SPALL_BENCH_BASE" >"$work/base.commit"
  fi
  # LAMMPS: the 49^3 block (generated once per build directory), 1 and 2 MPI ranks.
  if command -v lmp >/dev/null && [ -z "${SPALL_BENCH_NO_LAMMPS:-}" ]; then
    lw=$build/lammps
    mkdir -p "$lw"
    [ -s "$lw/block49.vars" ] || python3 "$root/bench/lammps/make_block.py" 49 0 "$lw/block49" >/dev/null
    lmpargs=(-var prefix "$lw/block49" -var nsteps "${SPALL_BENCH_LAMMPS_STEPS:-50}"
      -in "$root/bench/lammps/in.block" -screen none)
    run lammps1 lmp "${lmpargs[@]}" -log "$work/lammps1.lmp"
    run lammps2 mpirun --allow-run-as-root --oversubscribe -np 2 lmp "${lmpargs[@]}" \
      -log "$work/lammps2.lmp"
  fi
  echo "load after:  $(cut -d' ' -f1-3 /proc/loadavg)"
  /usr/bin/python3 "$root/tools/bench_report.py" --merge "$work" "$out"
fi
SPALL_BENCH_STAT=${SPALL_BENCH_STAT:-median} /usr/bin/python3 "$root/tools/bench_report.py" "$out"
