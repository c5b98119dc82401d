#!/usr/bin/env bash
# libFuzzer runs of the fuzz targets (tests/fuzz) with clang, ASan and UBSan:
#   tools/fuzz.sh [seconds per target, default 60]
# Builds build/fuzz (clang, -fsanitize=fuzzer-no-link,address,undefined), copies the seed corpus
# of each target to build/fuzz/corpus/<target> (new inputs accumulate there, the repository's
# corpus is not touched) and runs each target for the given time. Exit code 1 if any target
# found a crash, hang (> 10 s), leak or sanitizer report; the input is in build/fuzz/findings.
set -euo pipefail
cd "$(dirname "$0")/.."
secs=${1:-60}
cmake -S . -B build/fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DSPALL_LIBFUZZER=ON -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link,address,undefined" >/dev/null
targets=(scene_file set particles_csv ph_csv)
cmake --build build/fuzz -j2 --target "${targets[@]/#/fuzz_}"
mkdir -p build/fuzz/findings
status=0
for t in "${targets[@]}"; do
  mkdir -p "build/fuzz/corpus/$t"
  cp -n "tests/fuzz/corpus/$t/"* "build/fuzz/corpus/$t/"
  echo "== fuzz_$t: $secs s"
  if ! ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1 \
      "build/fuzz/tests/fuzz_$t" -max_total_time="$secs" -timeout=10 -rss_limit_mb=2048 \
      -artifact_prefix="build/fuzz/findings/$t-" "build/fuzz/corpus/$t" 2>"build/fuzz/$t.log"; then
    status=1
    echo "fuzz_$t found a failure: $(ls build/fuzz/findings | grep "^$t-" | head -1)"
  fi
  grep -E "^#[0-9]+.*DONE|Done [0-9]+ runs" "build/fuzz/$t.log" | tail -1 || true
done
exit $status
